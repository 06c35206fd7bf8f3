#!/usr/bin/env python3
"""The plot of bench/README.md "Step 10: dynamic objects": per moved frame, the voxel stages'
time and the whole frame's, partial update against full rebuild, per scene, resolution and
volume, from the dynamic.json that `svogi bench dynamic` writes. Usage:
  .venv/bin/python bench/dynamic_plot.py DIR   (writes DIR/dynamic.png)"""
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    folder = pathlib.Path(sys.argv[1])
    data = json.loads((folder / "dynamic.json").read_text())
    assert data["schema"] == "svogi-bench-dynamic/1", data["schema"]
    if not data["rows"]:  # --motion-only: no cost rows to plot
        print(f"{folder / 'dynamic.json'} has no cost rows: no plot")
        return 0
    rows = {(r["scene"], r["resolution"], r["volume"], r["update"]): r for r in data["rows"]}
    cases = list(dict.fromkeys((r["scene"], r["resolution"], r["volume"]) for r in data["rows"]))
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    for ax, (key, title) in zip(axes, (("voxel_ms", "voxel stages"), ("frame_ms", "whole frame"))):
        for i, case in enumerate(cases):
            for k, update in enumerate(("full", "partial")):
                value = rows[case + (update,)][key]
                ax.bar(i + (k - 0.5) * 0.38, value, 0.38, color=f"C{k}", edgecolor="black",
                       linewidth=0.4, label=update if i == 0 else None)
        ax.set_xticks(range(len(cases)), [f"{s}\n{n}^3\n{v}" for s, n, v in cases], fontsize=7)
        ax.set_ylabel("ms per moved frame")
        ax.set_title(f"{title}: full rebuild against partial update")
        ax.grid(axis="y", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"svogi bench dynamic ({data['frames']} moved frames, llvmpipe, wall clock: "
                 "compare bars of one case only)", fontsize=10)
    fig.tight_layout()
    out = folder / "dynamic.png"
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
