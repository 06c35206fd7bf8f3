#!/usr/bin/env python3
"""Plots of a `svogi bench` folder (its cell_*.json records), written to DIR/plots/:

- time_<scene>.png: static build, relight, trace and frame (median, with the p25-p75 range as
  error bars) against the voxel resolution, one line per volume and filtering;
- memory.png: voxel-structure memory against the resolution, per scene, volume and filtering;
- ratio_<scene>.png: octree over dense, same filtering (isotropic, anisotropic), per figure and
  resolution.

Only the default-setting cells are plotted; the quality variations are in summary.md.
Usage: tools/bench_plots.py DIR   (matplotlib; scripts/bench.sh runs it from .venv)
"""
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FIGURES = [("static_build_ms", "static build"), ("relight_ms", "relight (inject + filter)"),
           ("trace_ms", "trace (G-buffer + cones)"), ("frame_ms", "frame")]


def load(folder):
    records = []
    for path in sorted(folder.glob("cell_*.json")):
        record = json.loads(path.read_text())
        if record.get("schema") != "svogi-bench-cell/1":
            sys.exit(f"bench_plots: {path} is not a svogi-bench-cell/1 record")
        records.append(record)
    if not records:
        sys.exit(f"bench_plots: no cell records in {folder}")
    return [r for r in records if r["cell"]["setting"] == "default"]


def series_key(record):
    cell = record["cell"]
    bricks = cell.get("brick_format", "rgba16f")  # records before step 14 have none
    return f'{cell["volume"]} {cell["filtering"]}' + ("" if bricks == "rgba16f" else f" {bricks}")


def grouped(records, scene):
    series = {}
    for r in records:
        if r["cell"]["scene"] == scene:
            series.setdefault(series_key(r), []).append(r)
    for rs in series.values():
        rs.sort(key=lambda r: r["cell"]["resolution"])
    return series


def title_suffix(records):
    r = records[0]
    return f'{r["device"]["renderer"]}, {r["cell"]["width"]}x{r["cell"]["height"]}'


def plot_times(records, scene, out):
    series = grouped(records, scene)
    fig, axes = plt.subplots(1, len(FIGURES), figsize=(4 * len(FIGURES), 3.6))
    for ax, (key, name) in zip(axes, FIGURES):
        for label, rs in sorted(series.items()):
            res = [r["cell"]["resolution"] for r in rs]
            med = [r[key]["median"] for r in rs]
            lo = [r[key]["median"] - r[key]["p25"] for r in rs]
            hi = [r[key]["p75"] - r[key]["median"] for r in rs]
            ax.errorbar(res, med, yerr=[lo, hi], marker="o", capsize=3, label=label)
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xlabel("voxels per side")
        ax.set_ylabel("ms (median)")
        ax.set_title(name)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"{scene}: time per stage ({title_suffix(records)})")
    fig.tight_layout()
    fig.savefig(out / f"time_{scene}.png", dpi=110)
    plt.close(fig)


def plot_memory(records, scenes, out):
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for scene in scenes:
        for label, rs in sorted(grouped(records, scene).items()):
            ax.plot([r["cell"]["resolution"] for r in rs],
                    [r["voxel_structure_bytes"] / 2**20 for r in rs], marker="o",
                    label=f"{scene}: {label}")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("voxels per side")
    ax.set_ylabel("voxel structures (MiB)")
    ax.set_title(f"memory ({title_suffix(records)})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "memory.png", dpi=110)
    plt.close(fig)


def plot_ratios(records, scene, out):
    series = grouped(records, scene)
    if not any(k.startswith("octree") for k in series):
        return
    keys = FIGURES + [("voxel_structure_bytes", "voxel memory")]
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), sharey=True)
    for ax, filtering in zip(axes, ["isotropic", "anisotropic"]):
        octree = {r["cell"]["resolution"]: r for r in series.get(f"octree {filtering}", [])}
        dense = {r["cell"]["resolution"]: r for r in series.get(f"dense {filtering}", [])}
        resolutions = sorted(set(octree) & set(dense))
        width = 0.8 / max(len(resolutions), 1)
        for i, n in enumerate(resolutions):
            values = []
            for key, _ in keys:
                o, d = octree[n][key], dense[n][key]
                o, d = (o["median"], d["median"]) if isinstance(o, dict) else (o, d)
                values.append(o / d if d > 0 else float("nan"))
            ax.bar([k + i * width for k in range(len(keys))], values, width, label=f"{n}^3")
        ax.axhline(1.0, color="black", linewidth=0.8)
        ax.set_xticks([k + 0.4 - width / 2 for k in range(len(keys))])
        ax.set_xticklabels([name.split(" (")[0] for _, name in keys], rotation=20, fontsize=8)
        ax.set_yscale("log")
        ax.set_title(f"octree / dense, {filtering}")
        ax.grid(True, axis="y", which="both", alpha=0.3)
    axes[0].set_ylabel("ratio (below 1: octree cheaper)")
    axes[0].legend(fontsize=8)
    fig.suptitle(f"{scene}: octree / dense ({title_suffix(records)})")
    fig.tight_layout()
    fig.savefig(out / f"ratio_{scene}.png", dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = pathlib.Path(sys.argv[1])
    records = load(folder)
    out = folder / "plots"
    out.mkdir(exist_ok=True)
    scenes = sorted({r["cell"]["scene"] for r in records})
    for scene in scenes:
        plot_times(records, scene, out)
        plot_ratios(records, scene, out)
    plot_memory(records, scenes, out)
    print(f"wrote {len(list(out.glob('*.png')))} plots to {out}")


if __name__ == "__main__":
    main()
