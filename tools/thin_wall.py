#!/usr/bin/env python3
"""The thin-wall leak test (issue 11): a lit room and a dark room side by side, parted by a wall
that is one quad, so one finest voxel thick at every resolution. The dark room sees nothing of
the light, so every bit of light svogi puts there leaked through the wall (the path-traced
answer is exactly 0). Renders both rooms' views with `svogi render` for each volume kind,
filtering and resolution, and writes a markdown table of the dark room's mean radiance as a
fraction of the lit room's, per term (gi, direct, indirect). It renders through the Python
module (docs/python.md): one scene, one process, one GL context for every view.

  .venv/bin/python tools/thin_wall.py [--res 32 64 128]
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
from pathlib import Path

import numpy as np

import svogi


# The lit room's view and the dark room's, (eye, target) in metres.
VIEWS = [((0.1, 0.8, 0.5), (0.9, 0.2, 0.5)), ((1.9, 0.8, 0.5), (1.1, 0.2, 0.5))]


def write_scene(folder: Path) -> Path:
    """Rooms [0, 1] and [1, 2] in x, 1 m high and deep, inside one closed box; the wall at x = 1."""
    quads = [
        # the outer box
        [(0, 0, 0), (2, 0, 0), (2, 0, 1), (0, 0, 1)],  # floor
        [(0, 1, 0), (0, 1, 1), (2, 1, 1), (2, 1, 0)],  # ceiling
        [(0, 0, 0), (0, 1, 0), (2, 1, 0), (2, 0, 0)],  # back
        [(0, 0, 1), (2, 0, 1), (2, 1, 1), (0, 1, 1)],  # front
        [(0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)],  # left end
        [(2, 0, 0), (2, 1, 0), (2, 1, 1), (2, 0, 1)],  # right end
        [(1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1)],  # the wall between the rooms (last)
    ]
    # Wound so that every normal faces into the rooms (the wall's into the lit room): svogi's
    # voxels keep one normal and take light on that side only.
    centre = np.array([1.0, 0.5, 0.5])
    wound = []
    for i, q in enumerate(quads):
        a, b, c = (np.array(p, dtype=float) for p in q[:3])
        normal = np.cross(b - a, c - a)
        inward = np.array([-1.0, 0, 0]) if i == len(quads) - 1 else centre - a
        wound.append(q if np.dot(normal, inward) > 0 else q[::-1])
    lines = ["mtllib rooms.mtl", "usemtl white"]
    for q in wound:
        lines += ["v {} {} {}".format(*p) for p in q]
    for i in range(len(quads)):
        a = 4 * i + 1
        lines += [f"f {a} {a + 1} {a + 2}", f"f {a} {a + 2} {a + 3}"]
    (folder / "rooms.mtl").write_text("newmtl white\nKd 0.8 0.8 0.8\n")
    (folder / "rooms.obj").write_text("\n".join(lines) + "\n")
    return folder / "rooms.obj"


def mean_radiances(scene, views, settings: dict) -> list[float]:
    """The mean of each view's image; the views share one renderer's voxels."""
    renderer = svogi.Renderer(scene, size=(64, 64), **settings)
    means = []
    for eye, target in views:
        renderer.set_camera(position=eye, target=target, yfov=math.radians(80))
        means.append(float(renderer.render().mean()))
    return means


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--res", type=int, nargs="+", default=[32, 64, 128])
    args = parser.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        scene = svogi.load_scene(write_scene(Path(tmp)), default_light=False)
        scene.add_point_light(position=(0.5, 0.6, 0.5), intensity=0.5)
        for res in args.res:
            for volume in ("dense", "octree"):
                for filtering in ("isotropic", "anisotropic"):
                    row = [res, volume, filtering]
                    for mode in ("gi", "direct", "indirect"):
                        settings = dict(volume=volume, res=res, mode=mode,
                                        isotropic=filtering == "isotropic")
                        lit, dark = mean_radiances(scene, VIEWS, settings)
                        row.append(dark / lit if lit > 0 else float("nan"))
                    rows.append(row)
                    print(f"res {res} {volume} {filtering}: dark / lit gi {row[3]:.4f}, direct {row[4]:.4f}, "
                          f"indirect {row[5]:.4f}", file=sys.stderr, flush=True)
    print("| res | volume | filtering | leak, gi | leak, direct | leak, indirect |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.4f} | {r[4]:.4f} | {r[5]:.4f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
