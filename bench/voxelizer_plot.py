#!/usr/bin/env python3
"""The plot of bench/README.md "Step 10: the compute voxelizer": compute over raster time per
scene and resolution, for the dense stage and the fragment list, thin and conservative, from the
voxelizers.json that `svogi bench voxelizers` writes. Usage:
  .venv/bin/python bench/voxelizer_plot.py DIR   (writes DIR/voxelizers.png)"""
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    folder = pathlib.Path(sys.argv[1])
    data = json.loads((folder / "voxelizers.json").read_text())
    assert data["schema"] == "svogi-bench-voxelizers/1", data["schema"]
    rows = {(r["scene"], r["resolution"], r["mode"], r["method"]): r for r in data["rows"]}
    scenes = list(dict.fromkeys(r["scene"] for r in data["rows"]))
    resolutions = sorted({r["resolution"] for r in data["rows"]})
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6), sharey=True)
    for ax, mode in zip(axes, ("conservative", "thin")):
        width = 0.8 / (2 * len(scenes))
        for s, scene in enumerate(scenes):
            for k, stage in enumerate(("dense_ms", "fragments_ms")):
                ratios = [rows[(scene, n, mode, "compute")][stage] / rows[(scene, n, mode, "raster")][stage]
                          for n in resolutions]
                offset = (2 * s + k - len(scenes) + 0.5) * width
                ax.bar([i + offset for i in range(len(resolutions))], ratios, width,
                       label=f"{scene}, {'dense stage' if k == 0 else 'fragment list'}",
                       hatch="" if k == 0 else "//", color=f"C{s}", edgecolor="black", linewidth=0.4)
        ax.axhline(1.0, color="black", linewidth=0.8)
        ax.set_xticks(range(len(resolutions)), [f"{n}^3" for n in resolutions])
        ax.set_yscale("log")
        ax.set_title(f"{mode}: compute / raster time (below 1: compute is faster)")
        ax.grid(axis="y", which="both", alpha=0.3)
    axes[0].set_ylabel("time ratio (log)")
    handles, labels = axes[1].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=3)
    fig.suptitle(f"svogi bench voxelizers (mean of {data['repeats']} runs, llvmpipe, wall clock)", fontsize=10)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    out = folder / "voxelizers.png"
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
