#!/usr/bin/env python3
"""What a brick format costs and saves: every octree cell of a `svogi bench matrix
--brick-formats rgba16f,FORMAT --save-images` run against the rgba16f cell of the same scene,
resolution, filtering and setting (docs/octree.md, "Brick formats").

  .venv/bin/python tools/brick_format_error.py BENCH_DIR [--max-flip 0.005]

Per pair and term (gi, direct, indirect): LDR-FLIP and relMSE of the format's image against the
rgba16f image (tools/svogi_reference/image_error.py, exposed with the rgba16f image's k), and the
ratios of the voxel structure's bytes, bytes per occupied voxel, static build, relight and trace
times (medians of the same run). Writes BENCH_DIR/brick_formats.md, .csv and .png (per pair,
the bytes per occupied voxel of both formats and the FLIP of each term against the bound);
exits 1 when a pair's FLIP of any term exceeds --max-flip (issue 29's bound), 2 when the run
has no pair.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from svogi_reference import image_error, mitsuba_render  # noqa: E402

TERMS = ("gi", "direct", "indirect")
BASE = "rgba16f"


def load(bench: Path) -> list[dict]:
    records = []
    for path in sorted(bench.glob("cell_*.json")):
        record = json.loads(path.read_text())
        if record.get("schema") != "svogi-bench-cell/1":
            sys.exit(f"brick_format_error: {path} is not a svogi-bench-cell/1 record")
        if record["cell"]["volume"] == "octree":
            records.append(record)
    return records


def key(record: dict) -> tuple:
    c = record["cell"]
    return (c["scene"], c["resolution"], c["filtering"], c["setting"])


def median(record: dict, name: str) -> float:
    return float(record[name]["median"])


def compare(bench: Path, base: dict, test: dict) -> dict:
    c = test["cell"]
    row = {"scene": Path(c["scene"]).stem, "resolution": c["resolution"],
           "filtering": c["filtering"], "setting": c["setting"],
           "brick_format": c["brick_format"], "base_cell": base["cell"]["index"],
           "cell": c["index"]}
    for term in TERMS:
        if "images" not in base or "images" not in test:
            sys.exit(f"brick_format_error: cells {base['cell']['index']} and {c['index']} have no "
                     "images (run the bench with --save-images)")
        reference = mitsuba_render.read_exr(bench / base["images"][term])
        image = mitsuba_render.read_exr(bench / test["images"][term])
        e = image_error.errors(image, reference)
        row[f"{term}_flip_ldr"] = e["flip_ldr"]
        row[f"{term}_rel_mse"] = e["rel_mse"]
    row["bytes_ratio"] = test["voxel_structure_bytes"] / max(base["voxel_structure_bytes"], 1)
    row["bytes_per_voxel"] = test["bytes_per_occupied_voxel"]
    row["base_bytes_per_voxel"] = base["bytes_per_occupied_voxel"]
    for name in ("static_build_ms", "relight_ms", "trace_ms"):
        b = median(base, name)
        row[name.replace("_ms", "_ratio")] = median(test, name) / b if b > 0 else float("nan")
    return row


def plot(rows: list[dict], bound: float, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    labels = [f"{r['scene']} {r['resolution']} {r['filtering'][:5]}." for r in rows]
    x = np.arange(len(rows))
    fig, (left, right) = plt.subplots(1, 2, figsize=(max(10, 0.8 * len(rows)), 5.0))
    left.bar(x - 0.2, [r["base_bytes_per_voxel"] for r in rows], 0.4, label=BASE)
    left.bar(x + 0.2, [r["bytes_per_voxel"] for r in rows], 0.4,
             label=", ".join(sorted({r["brick_format"] for r in rows})))
    left.set_ylabel("bytes per occupied voxel")
    left.set_title("memory (octree and its injected radiance)")
    for k, term in enumerate(TERMS):
        right.bar(x + (k - 1) * 0.27, [r[term + "_flip_ldr"] for r in rows], 0.27, label=term)
    right.axhline(bound, color="grey", lw=0.8, ls=":", label=f"bound {bound}")
    right.set_ylabel("LDR-FLIP against rgba16f")
    right.set_title("image change")
    for ax in (left, right):
        ax.set_xticks(x, labels, fontsize=7, rotation=60, ha="right")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("bench", type=Path, help="the bench run's folder (--out)")
    parser.add_argument("--max-flip", type=float, default=0.005,
                        help="largest LDR-FLIP of any term against rgba16f (default 0.005)")
    args = parser.parse_args()
    records = load(args.bench)
    base = {key(r): r for r in records if r["cell"].get("brick_format", BASE) == BASE}
    rows = []
    for r in records:
        if r["cell"].get("brick_format", BASE) == BASE:
            continue
        if key(r) not in base:
            sys.exit(f"brick_format_error: cell {r['cell']['index']} has no rgba16f cell of the "
                     "same scene, resolution, filtering and setting")
        rows.append(compare(args.bench, base[key(r)], r))
        last = rows[-1]
        print(f"  cell {last['cell']} against {last['base_cell']}: {last['scene']} "
              f"{last['resolution']}^3 {last['filtering']} {last['brick_format']}: FLIP "
              + ", ".join(f"{t} {last[t + '_flip_ldr']:.4f}" for t in TERMS)
              + f"; bytes {last['bytes_ratio']:.2f}, trace {last['trace_ratio']:.2f}", flush=True)
    if not rows:
        print(f"brick_format_error: {args.bench} has no octree cell of a format other than "
              "rgba16f beside an rgba16f one", file=sys.stderr)
        return 2

    with open(args.bench / "brick_formats.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    md = ["# Brick formats against rgba16f", "",
          f"`{Path(sys.argv[0]).name} {args.bench}`: each octree cell of another brick format "
          "against the rgba16f cell of the same scene, resolution, filtering and setting, same "
          "run. FLIP: LDR-FLIP of the format's image against the rgba16f image (lower is "
          "closer; the bound is " f"{args.max_flip}); ratios: the format's over rgba16f's "
          "(medians).", "",
          "| scene | res | filtering | format | FLIP gi | FLIP direct | FLIP indirect | relMSE gi "
          "| bytes | B / voxel | static build | relight | trace |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['scene']} | {r['resolution']} | {r['filtering']} | {r['brick_format']} | "
                  f"{r['gi_flip_ldr']:.4f} | {r['direct_flip_ldr']:.4f} | "
                  f"{r['indirect_flip_ldr']:.4f} | {r['gi_rel_mse']:.2e} | {r['bytes_ratio']:.2f} "
                  f"| {r['bytes_per_voxel']:.0f} (from {r['base_bytes_per_voxel']:.0f}) | "
                  f"{r['static_build_ratio']:.2f} | {r['relight_ratio']:.2f} | "
                  f"{r['trace_ratio']:.2f} |")
    md += ["", "![Bytes per occupied voxel and FLIP against rgba16f per pair](brick_formats.png)"]
    (args.bench / "brick_formats.md").write_text("\n".join(md) + "\n")
    plot(rows, args.max_flip, args.bench / "brick_formats.png")
    worst = max(max(r[t + "_flip_ldr"] for t in TERMS) for r in rows)
    print(f"wrote {args.bench / 'brick_formats.md'}, .csv and .png ({len(rows)} pairs); largest FLIP "
          f"{worst:.4f} (bound {args.max_flip})")
    return 1 if worst > args.max_flip else 0


if __name__ == "__main__":
    sys.exit(main())
