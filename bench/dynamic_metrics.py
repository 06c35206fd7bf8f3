#!/usr/bin/env python3
"""The error table of bench/README.md "Step 10: dynamic objects": the moved Cornell box's last
frame after a partial and a full update, and a fresh render of the moved scene, against the
max_depth 3 reference of the moved scene (bench/dynamic.sh makes the images in DIR). Usage:
  .venv/bin/python bench/dynamic_metrics.py DIR"""
import json
import sys

sys.path.insert(0, "tools")
from svogi_reference.image_error import errors, luminance  # noqa: E402
from svogi_reference.mitsuba_render import read_exr  # noqa: E402


def main() -> int:
    folder = sys.argv[1].rstrip("/") + "/"
    ref = read_exr(folder + "ref3.exr")[..., :3]
    print("| volume | frame | FLIP | relative MSE | mean ratio | last frame ms (wall) | its voxel stage |")
    print("|---|---|---:|---:|---:|---:|---|")
    for volume in ("dense", "octree"):
        for frame in ("partial", "full", "fresh"):
            name = f"{volume}_{frame}"
            img = read_exr(folder + name + ".exr")[..., :3]
            report = json.load(open(folder + name + ".json"))
            e = errors(img, ref)
            ratio = float(luminance(img).mean() / luminance(ref).mean())
            last = report["frame_times"][-1]
            print(f"| {volume} | {frame} | {e['flip_ldr']:.4f} | {e['rel_mse']:.4f} | {ratio:.3f} "
                  f"| {last['ms']:.0f} | {last['voxelization']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
