#!/usr/bin/env python3
"""Error against run time: every cell of a `svogi bench matrix --save-images` run against the
path-traced reference of its scene, per term, with plots and a Pareto front.

  .venv/bin/python tools/error_vs_time.py BENCH_DIR --spp cornell_bunny=4096 --spp sponza=1024

For each scene of the run (BENCH_DIR/mitsuba/NAME, written by the bench) two references are
rendered or taken from the cache (tools/svogi_reference/mitsuba_render.py): max_depth 2
(emission and direct light) and 3 (plus one bounce). Each cell's images are compared term by
term: direct against max_depth 2, indirect diffuse against (3 minus 2), the full image against
3 (tools/svogi_reference/image_error.py lists the metrics). The reference's own noise is the
same comparison of its half-sample-count render against it. Writes BENCH_DIR/error/:
error.csv, error.md (one table per scene), error_vs_time_NAME.png (FLIP of the full image
against the median frame time, one marker per volume kind and filtering, the Pareto front
joined) and comparison_NAME.png (the reference's terms beside each volume kind's).

Smoothness (issue 26): the scene's albedo, normal and position AOVs (rendered or cached beside
the references) give its flat one-material regions (image_error.flat_regions, radius
3 x the largest Gaussian); on them each cell's indirect term gets hf at 1, 2 and 3 px
(image_error.smoothness), beside the reference's own hf and its noise-free estimate t from the
reference and both halves of its passes, and hf / t at 1 px.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from svogi_reference import image_error, mitsuba_render  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
TERMS = ("gi", "direct", "indirect")
SIGMAS = (1, 2, 3)  # the smoothness metric's Gaussians, in pixels
SMOOTHNESS_COLUMNS = ([f"indirect_hf{s}" for s in SIGMAS] + [f"reference_hf{s}" for s in SIGMAS]
                      + [f"reference_hf_free{s}" for s in SIGMAS] + ["hf_ratio1", "flat_share"])


def load_cells(bench: Path) -> list[dict]:
    cells = []
    for path in sorted(bench.glob("cell_*.json")):
        record = json.loads(path.read_text())
        if record.get("schema") != "svogi-bench-cell/1":
            raise SystemExit(f"{path}: not a svogi-bench-cell/1 record")
        if not record.get("images"):
            raise SystemExit(f"{path}: no images; run svogi bench with --save-images")
        cells.append(record)
    if not cells:
        raise SystemExit(f"{bench}: no cell records (run svogi bench matrix --save-images --out {bench})")
    return cells


def reference_terms(folder: Path, spp: int, caches: list[Path]) -> tuple[dict, dict, dict]:
    """The reference of each term, its half-sample-count version, and the render info."""
    log = mitsuba_render.progress
    d2 = mitsuba_render.render_reference(folder, mitsuba_render.RenderSettings(spp=spp, max_depth=2), caches, log)
    d3 = mitsuba_render.render_reference(folder, mitsuba_render.RenderSettings(spp=spp, max_depth=3), caches, log)
    full = {"direct": d2.image, "indirect": d3.image - d2.image, "gi": d3.image}
    half = {"direct": d2.half, "indirect": d3.half - d2.half, "gi": d3.half}
    return full, half, {"direct": d2.info, "gi": d3.info}


def reference_smoothness(folder: Path, ref: dict, half: dict, info: dict, caches: list[Path]) -> dict:
    """The scene's flat regions (from its AOVs) and the reference indirect term's hf on them:
    of the full render, of each half of its passes, and the noise-free estimate t.

    The half render is the mean of the first passes; the other passes, (N full - N_h half) /
    (N - N_h), are a second render at about N/2 spp with other seeds. t from either half alone
    is a small difference of two large squares (at 4096 spp the Cornell box's hf at 1 px is
    about 6 times t, and the two halves' t differ by a third), so t^2 is the mean of the two
    halves' t^2 (with N_h = N/2: 2 hf_full^2 - (hf_first^2 + hf_second^2) / 2)."""
    aov = mitsuba_render.render_aov(folder, caches, log=mitsuba_render.progress)
    mask = image_error.flat_regions(aov.albedo, aov.normal, image_error.smoothness_radius(SIGMAS),
                                    aov.position)
    if mask.shape != ref["indirect"].shape[:2]:
        raise SystemExit(f"{folder}: AOVs {mask.shape} and reference {ref['indirect'].shape[:2]} "
                         "differ in size")
    # The reference's indirect term (max_depth 3 minus 2) is not clamped: its noise has both signs.
    full = image_error.smoothness(image_error.luminance(ref["indirect"]), mask, SIGMAS)
    halved = image_error.smoothness(image_error.luminance(half["indirect"]), mask, SIGMAS)
    n, n_half = info["spp"], info["half_spp"]
    second_image = (n * ref["indirect"].astype(np.float64) - n_half * half["indirect"]) / (n - n_half)
    second = image_error.smoothness(image_error.luminance(second_image), mask, SIGMAS)
    r_first, r_second = n / n_half, n / (n - n_half)  # 2 and 2 unless the passes split unevenly

    def t_squared(hf_other: dict, r: float, s: int) -> float:  # unclamped, to be averaged
        return (r * full[s] ** 2 - hf_other[s] ** 2) / (r - 1.0)

    free = {s: float(np.sqrt(max(0.0, 0.5 * (t_squared(halved, r_first, s) + t_squared(second, r_second, s)))))
            if full[s] == full[s] else float("nan") for s in SIGMAS}
    return {"mask": mask, "flat_share": float(mask.mean()), "radius": image_error.smoothness_radius(SIGMAS),
            "full": full, "half": halved, "second_half": second, "free": free,
            "free_first": image_error.noise_free_smoothness(full, halved, r_first),
            "free_second": image_error.noise_free_smoothness(full, second, r_second), "aov": aov.info}


def fmt(value: float, digits: int = 4) -> str:
    return "n/a" if value != value else f"{value:.{digits}f}"  # NaN: no flat region


def volume_label(c: dict) -> str:
    """'octree (compact bricks)' for an octree of a brick format other than rgba16f (records
    before step 14 have none)."""
    bricks = c.get("brick_format", "rgba16f")
    return c["volume"] + ("" if bricks == "rgba16f" else f" ({bricks} bricks)")


def cell_label(cell: dict) -> str:
    c = cell["cell"]
    return f"{volume_label(c)} {c['filtering']} {c['resolution']}^3 {c['setting']}"


def plot(scene: str, rows: list[dict], noise: float, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    styles = {("dense", "anisotropic"): ("o", "tab:blue"), ("dense", "isotropic"): ("s", "tab:green"),
              ("octree", "isotropic"): ("^", "tab:red"), ("octree", "anisotropic"): ("v", "tab:purple")}
    for (volume, filtering), (marker, colour) in styles.items():
        sel = [r for r in rows if r["volume"] == volume and r["filtering"] == filtering]
        if not sel:
            continue
        ax.scatter([r["frame_ms"] for r in sel], [r["gi_flip_ldr"] for r in sel], marker=marker,
                   color=colour, label=f"{volume} {filtering}")
        for r in sel:
            tag = f"{r['resolution']}" + ("" if r["setting"] == "default" else f" {r['setting']}")
            ax.annotate(tag, (r["frame_ms"], r["gi_flip_ldr"]), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
    front = [rows[i] for i in image_error.pareto_front([(r["frame_ms"], r["gi_flip_ldr"]) for r in rows])]
    ax.plot([r["frame_ms"] for r in front], [r["gi_flip_ldr"] for r in front], "k--", lw=1,
            label="Pareto front")
    ax.axhline(noise, color="grey", lw=0.8, ls=":", label=f"reference noise ({noise:.3f})")
    ax.set_xscale("log")
    ax.set_xlabel("frame time, median (ms)")
    ax.set_ylabel("LDR-FLIP of the full image (lower is better)")
    ax.set_title(f"{scene}: error against frame time")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def comparison(scene: str, cells: list[dict], bench: Path, ref: dict, path: Path) -> None:
    """Rows gi, direct, indirect; columns the reference and each volume kind and filtering at
    the run's middle resolution (default settings), each row exposed with the reference's k."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    defaults = [c for c in cells if c["cell"]["setting"] == "default"]
    resolutions = sorted({c["cell"]["resolution"] for c in defaults})
    res = resolutions[len(resolutions) // 2]
    shown = [c for c in defaults if c["cell"]["resolution"] == res]
    fig, axes = plt.subplots(3, len(shown) + 1, figsize=(2.4 * (len(shown) + 1), 7.4), squeeze=False)
    for row, term in enumerate(TERMS):
        k = image_error.exposure_scale(ref[term])
        images = [("reference", ref[term])] + [
            (f"{volume_label(c['cell'])} {c['cell']['filtering']}",
             mitsuba_render.read_exr(bench / c["images"][term]))
            for c in shown]
        for col, (title, image) in enumerate(images):
            ax = axes[row][col]
            ax.imshow(image_error.to_ldr(np.maximum(image, 0.0), k))
            ax.set_xticks([])
            ax.set_yticks([])
            if row == 0:
                ax.set_title(title, fontsize=9)
            if col == 0:
                ax.set_ylabel(term, fontsize=10)
    fig.suptitle(f"{scene}, {res}^3: each row exposed by the reference's 99th percentile", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("bench", type=Path, help="folder of a svogi bench matrix --save-images run")
    parser.add_argument("--spp", action="append", default=[],
                        help="SCENE=N: reference samples per pixel of a scene (default 1024)")
    parser.add_argument("--cache", type=Path, action="append",
                        help="reference cache folder (repeatable; default out/references)")
    parser.add_argument("--out", type=Path, help="default BENCH/error")
    args = parser.parse_args(argv)
    spp = {}
    for item in args.spp:
        name, _, n = item.partition("=")
        if not n.isdigit() or int(n) < 2:
            parser.error(f"--spp {item}: expected SCENE=N with N >= 2")
        spp[name] = int(n)
    caches = args.cache or [ROOT / "out" / "references"]
    out = args.out or args.bench / "error"
    out.mkdir(parents=True, exist_ok=True)
    mitsuba_render.mitsuba()

    cells = load_cells(args.bench)
    scenes = sorted({Path(c["cell"]["scene"]).stem for c in cells})
    rows, noise, info, smooth = [], {}, {}, {}
    for scene in scenes:
        folder = args.bench / "mitsuba" / scene
        n = spp.get(scene, 1024)
        mitsuba_render.progress(f"scene {scene}: references at {n} spp")
        ref, half, info[scene] = reference_terms(folder, n, caches)
        comparison(scene, [c for c in cells if Path(c["cell"]["scene"]).stem == scene], args.bench, ref,
                   out / f"comparison_{scene}.png")
        noise[scene] = {t: image_error.errors(half[t], ref[t]) for t in TERMS}
        smooth[scene] = reference_smoothness(folder, ref, half, info[scene]["gi"], caches)
        sm = smooth[scene]
        mitsuba_render.progress(
            f"  flat regions: {100.0 * sm['flat_share']:.1f}% of the pixels; reference indirect hf "
            + ", ".join(f"{s} px {fmt(sm['full'][s])} (halves {fmt(sm['half'][s])} and "
                        f"{fmt(sm['second_half'][s])}, noise-free {fmt(sm['free'][s])}: "
                        f"{fmt(sm['free_first'][s])} and {fmt(sm['free_second'][s])} from each half)"
                        for s in SIGMAS))
        for cell in [c for c in cells if Path(c["cell"]["scene"]).stem == scene]:
            c = cell["cell"]
            row = {"scene": scene, "index": c["index"], "volume": c["volume"],
                   "brick_format": c.get("brick_format", "rgba16f"), "filtering": c["filtering"], "resolution": c["resolution"], "setting": c["setting"],
                   "frame_ms": cell["frame_ms"]["median"], "trace_ms": cell["trace_ms"]["median"],
                   "relight_ms": cell["relight_ms"]["median"],
                   "voxel_mib": cell["voxel_structure_bytes"] / 1048576.0}
            for term in TERMS:
                image = mitsuba_render.read_exr(args.bench / cell["images"][term])
                for metric, value in image_error.errors(image, ref[term]).items():
                    if metric != "k":
                        row[f"{term}_{metric}"] = value
                if term == "indirect":
                    unlit = image_error.unlit_regions(image, ref["indirect"], ref["direct"])
                    row["unlit_regions"] = unlit["count"]
                    row["unlit_ratio_min"] = unlit["min"]
                    row["unlit_ratio_max"] = unlit["max"]
                    row["unlit_within_25"] = unlit["within_25"]
                    lum = image_error.luminance(np.maximum(np.nan_to_num(image), 0.0))
                    hf = image_error.smoothness(lum, sm["mask"], SIGMAS)
            for s in SIGMAS:
                row[f"indirect_hf{s}"] = hf[s]
                row[f"reference_hf{s}"] = sm["full"][s]
                row[f"reference_hf_free{s}"] = sm["free"][s]
            free1 = sm["free"][1]
            row["hf_ratio1"] = hf[1] / free1 if free1 > 0 else float("nan")
            row["flat_share"] = sm["flat_share"]
            rows.append(row)
            mitsuba_render.progress(
                f"  cell {c['index']} {cell_label(cell)}: FLIP gi {row['gi_flip_ldr']:.3f}, "
                f"mean ratio direct {row['direct_mean_ratio']:.2f} indirect {row['indirect_mean_ratio']:.2f}, "
                f"hf {fmt(row['indirect_hf1'])} / {fmt(row['indirect_hf2'])} / {fmt(row['indirect_hf3'])} "
                f"(hf / t at 1 px {fmt(row['hf_ratio1'], 2)})")

    with open(out / "error.csv", "w", newline="") as f:
        # The smoothness columns come last, after pareto, so that older readers' columns keep
        # their places.
        fieldnames = [k for k in rows[0] if k not in SMOOTHNESS_COLUMNS] + ["pareto"] + SMOOTHNESS_COLUMNS
        writer = csv.DictWriter(f, fieldnames=fieldnames)
        writer.writeheader()
        for scene in scenes:
            sel = [r for r in rows if r["scene"] == scene]
            front = set(image_error.pareto_front([(r["frame_ms"], r["gi_flip_ldr"]) for r in sel]))
            for i, r in enumerate(sel):
                r["pareto"] = i in front
                writer.writerow(r)

    md = ["# Error against run time", "",
          "Each cell of the bench run against the path-traced reference of its scene (Mitsuba 3, "
          "`path`; direct: max_depth 2, gi: max_depth 3, indirect: their difference). FLIP is "
          "LDR-FLIP of sRGB(clamp(k x)), k = 1 / the reference's 99th-percentile luminance; "
          "HDR-FLIP of the linear images beside it. Mean ratio: svogi's mean luminance / the "
          "reference's (below 1: too dark). Unlit regions: the indirect term's mean ratio in each "
          "32x32-pixel region that sees no direct light (75% of its pixels below 2% of the "
          "reference direct's 99th percentile), min to max, and the share within 25%. "
          "* marks the Pareto front (frame time, FLIP gi). "
          "Smoothness (issue 26): hf_s = mean |L - G_s(L)| / mean L of the indirect term's "
          "luminance L, G_s a Gaussian of s px, on the flat one-material regions of the "
          "reference (pixels whose window of radius 9 px, 3 times the widest Gaussian, has one "
          "albedo, normal and plane in the reference's AOVs); hf 1 / 2 / 3 px is svogi's; ref hf "
          "1 px is the reference's (mostly its noise), t its noise-free estimate "
          "sqrt(2 hf_full^2 - hf_half^2) from the "
          "reference and its half-sample-count renders (hf_half^2 the mean over the two halves of "
          "its passes); hf / t at 1 px: the target is at most 1.3.",
          ""]
    for scene in scenes:
        i2, i3 = info[scene]["direct"], info[scene]["gi"]
        nz = noise[scene]
        sm = smooth[scene]

        def per_sigma(key: str) -> str:
            return " / ".join(fmt(sm[key][s]) for s in SIGMAS)

        md += [f"## {scene}", "",
               f"Reference: {i3['spp']} spp ({i3['variant']}; max_depth 3 in {i3['seconds']:.0f} s, "
               f"max_depth 2 in {i2['seconds']:.0f} s). Its own noise (the {i3['half_spp']}-spp half "
               f"against it), LDR-FLIP: gi {nz['gi']['flip_ldr']:.3f}, direct "
               f"{nz['direct']['flip_ldr']:.3f}, indirect {nz['indirect']['flip_ldr']:.3f}.", "",
               f"Flat regions: {100.0 * sm['flat_share']:.1f}% of the pixels (radius {sm['radius']} px). "
               f"The reference indirect term's hf at 1 / 2 / 3 px: {per_sigma('full')} ({i3['spp']} "
               f"spp), {per_sigma('half')} (the first {i3['half_spp']} spp), {per_sigma('second_half')} "
               f"(the other passes); noise-free estimate t from both halves: {per_sigma('free')} (from "
               f"each half alone: {per_sigma('free_first')} and {per_sigma('free_second')}; their "
               "difference shows how well t is known).",
               "",
               "| cell | volume | filtering | res | setting | frame ms | FLIP gi | FLIP direct | "
               "FLIP indirect | HDR-FLIP gi | relMSE gi | SSIM gi | mean ratio gi | direct | indirect | "
               "unlit regions: ratio | within 25% | hf 1 / 2 / 3 px | ref hf 1 px | t 1 px | hf / t 1 px |",
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in [r for r in rows if r["scene"] == scene]:
            md.append(
                f"| {r['index']}{' *' if r['pareto'] else ''} | {volume_label(r)} | {r['filtering']} | "
                f"{r['resolution']} | {r['setting']} | {r['frame_ms']:.0f} | {r['gi_flip_ldr']:.3f} | "
                f"{r['direct_flip_ldr']:.3f} | {r['indirect_flip_ldr']:.3f} | {r['gi_flip_hdr']:.3f} | "
                f"{r['gi_rel_mse']:.3f} | {r['gi_ssim']:.3f} | {r['gi_mean_ratio']:.2f} | "
                f"{r['direct_mean_ratio']:.2f} | {r['indirect_mean_ratio']:.2f} | "
                f"{r['unlit_ratio_min']:.2f} to {r['unlit_ratio_max']:.2f} ({r['unlit_regions']}) | "
                f"{100.0 * r['unlit_within_25']:.0f}% | {fmt(r['indirect_hf1'])} / {fmt(r['indirect_hf2'])} / "
                f"{fmt(r['indirect_hf3'])} | {fmt(r['reference_hf1'])} | {fmt(r['reference_hf_free1'])} | "
                f"{fmt(r['hf_ratio1'], 2)} |")
        md.append("")
        plot(scene, [r for r in rows if r["scene"] == scene], nz["gi"]["flip_ldr"],
             out / f"error_vs_time_{scene}.png")
        md += [f"![error against time, {scene}](error_vs_time_{scene}.png)", "",
               f"![reference and svogi, {scene}](comparison_{scene}.png)", ""]
    (out / "error.md").write_text("\n".join(md) + "\n")
    smoothness = {scene: {k: v for k, v in sm.items() if k != "mask"} for scene, sm in smooth.items()}
    (out / "noise.json").write_text(json.dumps({"noise": noise, "references": info, "smoothness": smoothness},
                                               indent=2) + "\n")
    print(f"wrote {out / 'error.md'}, {out / 'error.csv'} and {len(scenes)} plot(s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
