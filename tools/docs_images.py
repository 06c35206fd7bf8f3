#!/usr/bin/env python3
"""Renders the README's pictures (docs/images/) with `svogi render`, so that they can be made
again after a change to what svogi renders:

  cornell.png          the Cornell box with the bunny, dense volume at 128^3: gi, indirect, ao,
                       and the voxels at mip level 1, 256x256 each, side by side
  octree_vs_dense.png  the same scene's gi through the dense volume and the octree
  sponza_octree.png    Sponza under the default sun, octree at 128^3, 640x360
  sponza_dense.png     the same through the dense volume

  .venv/bin/python tools/docs_images.py [--svogi build/release/tools/svogi] [--out docs/images]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
BUNNY = ["cornell", "--insert", str(ROOT / "data" / "meshes" / "bunny00.off"), "--res", "128"]
SPONZA = [str(ROOT.parent / "shared" / "scenes" / "sponza" / "sponza.gltf"), "--res", "128",
          "--size", "640x360", "--eye", "-11,1.8,-0.4", "--target", "4,4,-0.4", "--fov", "65"]


def render(svogi: str, args: list[str], out: Path) -> np.ndarray:
    import imageio.v3 as iio

    start = time.monotonic()
    p = subprocess.run([svogi, "render", *args, "--out", str(out)], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"svogi render {' '.join(args)} failed:\n{p.stderr}")
    print(f"  {out.name}: {time.monotonic() - start:.1f} s", flush=True)
    return iio.imread(out)


def main(argv=None) -> int:
    import imageio.v3 as iio

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--svogi", default=str(ROOT / "build" / "release" / "tools" / "svogi"))
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "images")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        print("cornell.png (dense, 128^3)", flush=True)
        panels = [render(args.svogi, BUNNY + ["--volume", "dense", "--size", "256x256", "--mode", mode]
                         + (["--voxel-level", "1"] if mode == "voxels" else []), tmp / f"{mode}.png")
                  for mode in ("gi", "indirect", "ao", "voxels")]
        iio.imwrite(args.out / "cornell.png", np.concatenate(panels, axis=1))
        print("octree_vs_dense.png", flush=True)
        octree = render(args.svogi, BUNNY + ["--size", "256x256"], tmp / "octree.png")
        iio.imwrite(args.out / "octree_vs_dense.png", np.concatenate([panels[0], octree], axis=1))
        print("sponza_octree.png and sponza_dense.png", flush=True)
        for volume in ("octree", "dense"):
            iio.imwrite(args.out / f"sponza_{volume}.png",
                        render(args.svogi, SPONZA + ["--volume", volume], tmp / f"sponza_{volume}.png"))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
