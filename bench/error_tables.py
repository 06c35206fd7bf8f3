#!/usr/bin/env python3
"""The two tables of bench/README.md "Error against run time" (the Cornell box with the bunny
and Sponza, default settings) from the error table that tools/error_vs_time.py writes:
python3 bench/error_tables.py [bench/results/llvmpipe/error/error.csv]. Prints Markdown; * marks
the Pareto front of frame time and FLIP gi over every cell of the scene, as error.md does.
Where the table has issue 26's smoothness columns, two more: svogi's hf of the indirect term at
1 / 2 / 3 px and hf / t at 1 px (t the reference's noise-free hf; an older table lacks them)."""
import csv
import sys

SCENES = ("cornell_bunny", "sponza")


def number(value: str, digits: int) -> str:
    v = float(value)
    return "n/a" if v != v else f"{v:.{digits}f}"  # NaN: no flat region, or t = 0


def table(rows: list[dict]) -> str:
    smoothness = "indirect_hf1" in rows[0]
    lines = ["| volume | res | frame ms | FLIP gi | FLIP direct | FLIP indirect | SSIM gi "
             "| mean ratio gi / direct / indirect | unlit regions: ratio | within 25% |"
             + (" hf 1 / 2 / 3 px | hf / t 1 px |" if smoothness else ""),
             "|---|---|---|---|---|---|---|---|---|---|" + ("---|---|" if smoothness else "")]
    for r in rows:
        star = " *" if r["pareto"] == "True" else ""
        unlit = (f"{float(r['unlit_ratio_min']):.2f} to {float(r['unlit_ratio_max']):.2f} "
                 f"({r['unlit_regions']})" if int(r["unlit_regions"]) > 0 else "none")
        lines.append(
            f"| {r['volume']} {r['filtering']} | {r['resolution']} | {float(r['frame_ms']):,.0f} "
            f"| {float(r['gi_flip_ldr']):.3f}{star} | {float(r['direct_flip_ldr']):.3f} "
            f"| {float(r['indirect_flip_ldr']):.3f} | {float(r['gi_ssim']):.3f} "
            f"| {float(r['gi_mean_ratio']):.2f} / {float(r['direct_mean_ratio']):.2f} / "
            f"{float(r['indirect_mean_ratio']):.2f} | {unlit} "
            f"| {float(r['unlit_within_25']):.0%} |"
            + (f" {number(r['indirect_hf1'], 4)} / {number(r['indirect_hf2'], 4)} / "
               f"{number(r['indirect_hf3'], 4)} | {number(r['hf_ratio1'], 2)} |" if smoothness else ""))
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    path = argv[1] if len(argv) > 1 else "bench/results/llvmpipe/error/error.csv"
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for scene in SCENES:
        cells = [r for r in rows if r["scene"] == scene and r["setting"] == "default"]
        if not cells:
            print(f"error_tables: no default cells of {scene} in {path}", file=sys.stderr)
            return 1
        cells.sort(key=lambda r: (int(r["resolution"]), r["volume"], r["filtering"]))
        print(f"{scene}:\n\n{table(cells)}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
