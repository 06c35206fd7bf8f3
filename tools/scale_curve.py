#!/usr/bin/env python3
"""The scale curve of a `svogi bench scale` run: per resolution the octree's and the dense
volume's bytes, bytes per occupied voxel, static build, relight and trace, the image error
against the path-traced reference when tools/error_vs_time.py has compared the run, and where
each volume stopped and why (bench/README.md, "The scale curve").

  .venv/bin/python tools/scale_curve.py BENCH_DIR [--error BENCH_DIR/error/error.csv]

Reads BENCH_DIR/scale.json (svogi-bench-scale/1) and the cell records it names. The dense
volume's bytes are its own textures: measured where it ran (the record's memory_bytes
dense_volume), computed (scale.json) at every resolution, so also where it cannot run; the
octree's are its voxel structure (the bench's definition: the octree with its injected
radiance). Writes BENCH_DIR/scale.md, scale.csv and scale.png; exits 2 when the folder has no
scale.json or no cell ran.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from pathlib import Path

VOLUMES = ("octree", "dense")
TIMES = ("static_build_ms", "relight_ms", "trace_ms")
TERMS = ("gi", "indirect")


def read_errors(path: Path | None) -> dict[int, dict]:
    """error.csv's rows by cell index (empty without the file)."""
    if path is None or not path.exists():
        return {}
    with open(path, newline="") as f:
        return {int(row["index"]): row for row in csv.DictReader(f)}


def rows_of(bench: Path, index: dict, errors: dict[int, dict]) -> list[dict]:
    """One row per resolution: both volumes' figures side by side, None where a volume did not
    run, with the refusal's reason."""
    key = index["filtering"]
    rows = []
    for point in index["points"]:
        n = point["resolution"]
        row = {"resolution": n, "dense_bytes_computed": point["dense_bytes_computed"][key]}
        for volume in VOLUMES:
            for name in ("bytes", "bytes_per_voxel", "occupied_voxels", *TIMES,
                         *(f"{t}_flip" for t in TERMS), "refused"):
                row[f"{volume}_{name}"] = None
        for cell in point["cells"]:
            v = cell["volume"]
            if cell["status"] != "ran":
                row[f"{v}_refused"] = cell["reason"]
                continue
            record = json.loads((bench / cell["record"]).read_text())
            if record.get("schema") != "svogi-bench-cell/1":
                sys.exit(f"scale_curve: {bench / cell['record']} is not a svogi-bench-cell/1 record")
            row[f"{v}_bytes"] = (record["voxel_structure_bytes"] if v == "octree"
                                 else record["memory_bytes"]["dense_volume"])
            row[f"{v}_bytes_per_voxel"] = record["bytes_per_occupied_voxel"]
            row[f"{v}_occupied_voxels"] = record["occupancy"]["occupied_voxels"]
            for name in TIMES:
                row[f"{v}_{name}"] = record[name]["median"]
            error = errors.get(cell["index"])
            if error is not None:
                for t in TERMS:
                    row[f"{v}_{t}_flip"] = float(error[f"{t}_flip_ldr"])
        octree = row["octree_bytes"]
        row["octree_over_dense"] = octree / row["dense_bytes_computed"] if octree else None
        rows.append(row)
    return rows


def fmt(value, spec: str, none: str = "-") -> str:
    return none if value is None else format(value, spec)


def mib(value) -> str:
    return fmt(None if value is None else value / 1048576.0, ",.1f")


def table(rows: list[dict], index: dict, command: str) -> str:
    md = [f"# Scale curve: {Path(index['scene']).stem}, {index['filtering']}, "
          f"{index['brick_format']} bricks", "",
          f"`{command}` over the records of commit {index['commit']} on "
          f"{index['device'].get('renderer', '?')}, {index['width']}x{index['height']}. Bytes: "
          "the octree's voxel structure (with its injected radiance), the dense volume's own "
          "textures (measured where it ran, computed at every resolution); times: medians of "
          "the frame's stages in ms; FLIP: LDR-FLIP of the full image (gi) and the indirect "
          "term against the path-traced reference (tools/error_vs_time.py), - where not "
          "compared.", "",
          "| res | octree MiB | B / voxel | occupied | dense MiB (computed) | octree / dense "
          "| static build octree / dense | relight | trace | FLIP gi octree / dense "
          "| FLIP indirect |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        pair = lambda name, spec: (f"{fmt(r['octree_' + name], spec)} / "
                                   f"{fmt(r['dense_' + name], spec)}")
        dense = (f"{mib(r['dense_bytes'])} ({mib(r['dense_bytes_computed'])})"
                 if r["dense_bytes"] is not None else f"({mib(r['dense_bytes_computed'])})")
        md.append(f"| {r['resolution']} | {mib(r['octree_bytes'])} | "
                  f"{fmt(r['octree_bytes_per_voxel'], '.0f')} | "
                  f"{fmt(r['octree_occupied_voxels'], ',')} | {dense} | "
                  f"{fmt(r['octree_over_dense'], '.3f')} | {pair('static_build_ms', ',.0f')} | "
                  f"{pair('relight_ms', ',.0f')} | {pair('trace_ms', ',.0f')} | "
                  f"{pair('gi_flip', '.4f')} | {pair('indirect_flip', '.4f')} |")
    refusals = [(r["resolution"], v, r[f"{v}_refused"]) for r in rows for v in VOLUMES
                if r[f"{v}_refused"]]
    if refusals:
        md += ["", "Refused (where each volume stops):", ""]
        md += [f"- {n}^3, {v}: {reason}" for n, v, reason in refusals]
    md += ["", "![Bytes, bytes per occupied voxel, times and error per resolution](scale.png)"]
    return "\n".join(md) + "\n"


def plot(rows: list[dict], index: dict, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    res = [r["resolution"] for r in rows]
    colours = {"octree": "tab:blue", "dense": "tab:orange"}

    def series(name: str) -> tuple[list, list]:
        pts = [(r["resolution"], r[name]) for r in rows if r[name] is not None]
        return [p[0] for p in pts], [p[1] for p in pts]

    def draw(ax, x, y, style, colour, label):
        if x:  # a volume left out of the sweep draws nothing, nor a legend entry
            ax.plot(x, y, style, color=colour, label=label)

    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    ax = axes[0][0]
    x, y = series("octree_bytes")
    draw(ax, x, [v / 2**20 for v in y], "o-", colours["octree"], "octree")
    x, y = series("dense_bytes")
    draw(ax, x, [v / 2**20 for v in y], "s-", colours["dense"], "dense (ran)")
    ax.plot(res, [r["dense_bytes_computed"] / 2**20 for r in rows], ":", color=colours["dense"],
            label="dense (computed)")
    for r in rows:
        for k, v in enumerate(VOLUMES):
            if r[f"{v}_refused"]:
                ax.axvline(r["resolution"], color=colours[v], lw=0.6, ls="--", alpha=0.6)
                # The octree's label right of the line, the dense volume's left of it.
                ax.annotate(f" {v} refused ", (r["resolution"], 0.97), rotation=90,
                            xycoords=("data", "axes fraction"), ha="left" if k == 0 else "right",
                            va="top", fontsize=7, color=colours[v])
    ax.set_ylabel("MiB")
    ax.set_title("bytes (dashed line: a volume refused that resolution)")

    ax = axes[0][1]
    for v in VOLUMES:
        x, y = series(f"{v}_bytes_per_voxel")
        draw(ax, x, y, "o-", colours[v],
             v if v == "octree" else "dense (with the voxelizer's sums)")
    ax.set_ylabel("bytes per occupied voxel")
    ax.set_title("bytes per occupied voxel (the bench's voxel structure)")

    ax = axes[1][0]
    for v in VOLUMES:
        for name, style in zip(TIMES, ("o-", "^--", "s:")):
            x, y = series(f"{v}_{name}")
            draw(ax, x, y, style, colours[v], f"{v} {name.replace('_ms', '')}")
    ax.set_ylabel("ms (median)")
    ax.set_title("static build, relight, trace")

    ax = axes[1][1]
    drawn = False
    for v in VOLUMES:
        for t, style in zip(TERMS, ("o-", "^--")):
            x, y = series(f"{v}_{t}_flip")
            draw(ax, x, y, style, colours[v], f"{v} {t}")
            drawn = drawn or bool(x)
    if not drawn:
        ax.set_xlim(res[0] / 1.5, res[-1] * 1.5)
    ax.set_ylabel("LDR-FLIP against the reference")
    ax.set_title("image error" if drawn else "image error (not compared: tools/error_vs_time.py)")

    for ax in axes.flat:
        ax.set_xscale("log", base=2)
        ax.set_xticks(res, [str(n) for n in res])
        ax.set_xlabel("voxels per side")
        if ax is axes[0][0] or ax is axes[1][0]:  # bytes and times span decades
            ax.set_yscale("log")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    fig.suptitle(f"{Path(index['scene']).stem}: scale curve ({index['filtering']}, "
                 f"{index['device'].get('renderer', '?')})")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("bench", type=Path, help="the bench scale run's folder (--out)")
    parser.add_argument("--error", type=Path,
                        help="tools/error_vs_time.py's error.csv (default BENCH/error/error.csv)")
    args = parser.parse_args(argv)
    path = args.bench / "scale.json"
    if not path.exists():
        print(f"scale_curve: {path} does not exist (run svogi bench scale --out {args.bench})",
              file=sys.stderr)
        return 2
    index = json.loads(path.read_text())
    if index.get("schema") != "svogi-bench-scale/1":
        print(f"scale_curve: {path} is not a svogi-bench-scale/1 index", file=sys.stderr)
        return 2
    if args.error is not None and not args.error.exists():
        print(f"scale_curve: --error {args.error} does not exist", file=sys.stderr)
        return 2
    errors = read_errors(args.error or args.bench / "error" / "error.csv")
    rows = rows_of(args.bench, index, errors)
    if not any(r[f"{v}_bytes"] is not None for r in rows for v in VOLUMES):
        print(f"scale_curve: no cell of {path} ran", file=sys.stderr)
        return 2
    with open(args.bench / "scale.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    command = f"tools/scale_curve.py {args.bench}"
    (args.bench / "scale.md").write_text(table(rows, index, command))
    plot(rows, index, args.bench / "scale.png")
    print(f"wrote {args.bench / 'scale.md'}, scale.csv and scale.png ({len(rows)} resolutions, "
          f"{len(errors)} cells with errors)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
