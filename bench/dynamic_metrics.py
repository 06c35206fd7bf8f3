#!/usr/bin/env python3
"""The tables of bench/README.md "Step 10: dynamic objects".

The error table: the moved Cornell box's last frame after a partial and a full update, and a
fresh render of the moved scene, against the max_depth 3 reference of the moved scene
(bench/dynamic.sh makes the images in DIR).

The motion table (--motion DIR...): the motion rows of `svogi bench dynamic --motion-only
--save-images --out DIR`, recomputed here in numpy from the frames and masks it saved
(docs/dynamic_objects.md "Measuring motion"), beside the figures svogi wrote, and the path ratio
with the counted pixels chosen by their end-to-end change instead (the choice the metric does
not make: it drops the pixels whose light goes back and forth). Usage:
  .venv/bin/python bench/dynamic_metrics.py DIR
  .venv/bin/python bench/dynamic_metrics.py --motion DIR [DIR...]"""
import json
import pathlib
import sys

import imageio.v3 as iio
import numpy as np

sys.path.insert(0, "tools")
from svogi_reference.image_error import errors, luminance  # noqa: E402
from svogi_reference.mitsuba_render import read_exr  # noqa: E402


def motion_figures(frames: np.ndarray, mask: np.ndarray, threshold: float,
                   by_end_to_end: bool = False) -> dict:
    """frames: K x H x W luminance; mask: H x W bool (static pixels)."""
    mean = float(frames.mean())
    steps = np.abs(np.diff(frames, axis=0))  # K-1 x H x W
    path = steps.sum(axis=0)
    end = np.abs(frames[-1] - frames[0])
    counted = mask & ((end if by_end_to_end else path) > threshold * mean)
    ratio = float(path[counted].sum() / end[counted].sum()) if end[counted].sum() > 0 else None
    relative = steps[:, counted] / mean
    return {"changing": int(counted.sum()), "path_ratio": ratio,
            "p99": float(np.percentile(relative, 99.0)) if relative.size else 0.0,
            "max": float(relative.max()) if relative.size else 0.0}


def motion_table(folders: list) -> int:
    print("| res | volume | interleaved cones | static px | changing px | path ratio (svogi / numpy) "
          "| p99 step % | max step % | path ratio, pixels by end-to-end change |")
    print("|---:|---|---|---:|---:|---|---:|---:|---:|")
    for folder in map(pathlib.Path, folders):
        data = json.loads((folder / "dynamic.json").read_text())
        for row in data["motion"]:
            frames_dir = folder / "motion_frames"
            frames = np.stack([luminance(read_exr(str(frames_dir / name))) for name in
                               row["frame_files"]])
            mask = np.asarray(iio.imread(frames_dir / row["mask_file"]))
            mask = (mask if mask.ndim == 2 else mask[..., 0]) > 127
            f = motion_figures(frames, mask, row["change_threshold"])
            e = motion_figures(frames, mask, row["change_threshold"], by_end_to_end=True)
            ratio = row["path_ratio"]
            print(f"| {row['resolution']} | {row['volume']} | "
                  f"{'yes' if row['interleaved_cones'] else 'no'} | {row['static_pixels']} | "
                  f"{row['changing_pixels']} / {f['changing']} | "
                  f"{ratio:.3f} / {f['path_ratio']:.3f} | {100 * row['p99_step']:.2f} / "
                  f"{100 * f['p99']:.2f} | {100 * row['max_step']:.1f} / {100 * f['max']:.1f} | "
                  f"{e['path_ratio']:.3f} ({e['changing']} px) |")
    return 0


def main() -> int:
    if sys.argv[1] == "--motion":
        return motion_table(sys.argv[2:])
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
