#!/usr/bin/env python3
"""Runs `svogi validate` over meshes, resolutions and modes and prints docs/validation.md's tables.

Usage: .venv/bin/python scripts/validation_table.py [--res 32 64 128 256]
           [--meshes bunny00 armadillo fandisk knot1] [--out out/validation]

It calls the Python module's validate() (docs/python.md), the command's own code, in one
process. Each run's JSON report is kept in --out; the tables are printed as Markdown on stdout,
and a line per run on stderr shows progress.
"""
import argparse
import pathlib
import sys
import time

import svogi

MODES = ("conservative", "thin", "solid")


def run(mesh, res, mode, out):
    report = out / f"{mesh.stem}_{res}_{mode}.json"
    start = time.time()
    try:
        result = svogi.validate(svogi.load_scene(mesh), res=res, mode=mode, report=report)
    except svogi.Error as e:
        sys.exit(f"validate {mesh.stem} {res} {mode} failed: {e}")
    print(f"  {mesh.stem:10} {res:5} {mode:12} {time.time() - start:6.1f} s", file=sys.stderr)
    return result["report"]


def pct(x):
    return f"{100.0 * x:.1f}%"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--res", type=int, nargs="+", default=[32, 64, 128, 256])
    parser.add_argument("--meshes", nargs="+", default=["bunny00", "armadillo", "fandisk", "knot1"])
    parser.add_argument("--out", default="out/validation")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    total = len(args.meshes) * len(args.res) * len(MODES)
    print(f"validate: {total} runs", file=sys.stderr)
    for name in args.meshes:
        mesh = pathlib.Path("data/meshes") / f"{name}.off"
        for res in args.res:
            rows.append((name, res, {m: run(mesh, res, m, out) for m in MODES}))

    print("| mesh | N | C | conservative: extra / missed (outside ties) | tie band | Hausdorff | "
          "leak 26 | normal error mean / p95 | GPU (s) | CGAL C (s) | OpenVDB (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, res, r in rows:
        c = r["conservative"]
        ref = c["references"]["cgal_conservative"]
        ties = c["ties"]
        vdb = c["openvdb"]
        ok = vdb["inner_in_c"] and vdb["c_in_outer"] and vdb["refined_equals_c"]
        leak = c["leak_test"]
        nrm = c["attributes"]["normal_error_degrees"]
        print(f"| {name} | {res} | {ref['reference_voxels']} | {ref['extra']} / {ref['missed']} "
              f"({ties['extra_outside_band']} / {ties['missed_outside_band']}) | "
              f"{ties['band_voxels']} | {ref['hausdorff_gpu_to_reference_voxels']:.2f} / "
              f"{ref['hausdorff_reference_to_gpu_voxels']:.2f} | "
              f"{'no' if not leak['twenty_six_connected']['leaks'] else 'YES'} | "
              f"{nrm['mean']:.1f} / {nrm['p95']:.1f} | {c['gpu']['wall_seconds']:.3f} | "
              f"{ref['reference_seconds']:.2f} | "
              f"{vdb['field_seconds'] + vdb['refine_seconds']:.2f}{'' if ok else ' (bracket FAILS)'} |")
    print()
    print("| mesh | N | 6-separating | thin: extra vs 6-sep / C (beyond snapping) | "
          "recall vs 6-sep | recall vs C | "
          "Hausdorff 6-sep->GPU | leak 6 / 26 (thin) | 6-sep leak 6 | GPU (s) | 6-sep (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, res, r in rows:
        t = r["thin"]
        six = t["references"]["six_separating"]
        c = t["references"]["cgal_conservative"]
        leak = t["leak_test"]
        inside = max(leak["inside_voxels"], 1)
        sixLeak = t["leak_test_six_separating_reference"]["six_connected"]["leaks"]
        ties = t["ties"]
        print(f"| {name} | {res} | {six['reference_voxels']} | {six['extra']} / {c['extra']} "
              f"({ties['extra_outside_six_separating_band']} / {ties['extra_outside_c_band']}) | "
              f"{pct(six['recall'])} | {pct(c['recall'])} | "
              f"{six['hausdorff_reference_to_gpu_voxels']:.2f} | "
              f"{pct(leak['six_connected']['reached'] / inside)} / "
              f"{pct(leak['twenty_six_connected']['reached'] / inside)} | "
              f"{'YES' if sixLeak else 'no'} | {t['gpu']['wall_seconds']:.3f} | "
              f"{six['reference_seconds']:.2f} |")
    print()
    print("| mesh | N | CGAL solid | GPU solid | differing | of which centre > 0.01 voxel from "
          "the surface | IoU | GPU (s) | CGAL solid (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, res, r in rows:
        s = r["solid"]
        ref = s["references"]["cgal_solid"]
        print(f"| {name} | {res} | {ref['reference_voxels']} | {s['gpu']['voxels']} | "
              f"{s['ties']['differing']} | {s['ties']['outside_ties']} | {ref['iou']:.6f} | "
              f"{s['gpu']['wall_seconds']:.3f} | {ref['reference_seconds']:.2f} |")


if __name__ == "__main__":
    main()
