#!/usr/bin/env python3
"""The thin-wall leak test (issue 11): a lit room and a dark room side by side, parted by a wall
that is one quad, so one finest voxel thick at every resolution. The dark room sees nothing of
the light, so every bit of light svogi puts there leaked through the wall (the path-traced
answer is exactly 0). Renders both rooms' views with `svogi render` for each volume kind,
filtering and resolution, and writes a markdown table of the dark room's mean radiance as a
fraction of the lit room's, per term (gi, direct, indirect).

  .venv/bin/python tools/thin_wall.py [--svogi build/release/tools/svogi] [--res 32 64 128]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from svogi_reference import mitsuba_render  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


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


def mean_radiance(svogi: str, scene: Path, out: Path, eye: str, target: str, extra: list[str]) -> float:
    subprocess.run([svogi, "render", str(scene), "--light", "0.5,0.6,0.5,0.5", "--no-default-light",
                    "--eye", eye, "--target", target, "--fov", "80", "--size", "64x64",
                    "--out", str(out), *extra], check=True, capture_output=True, text=True)
    return float(mitsuba_render.read_exr(out)[..., :3].mean())


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--svogi", default=str(ROOT / "build" / "release" / "tools" / "svogi"))
    parser.add_argument("--res", type=int, nargs="+", default=[32, 64, 128])
    args = parser.parse_args(argv)
    mitsuba_render.mitsuba()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        scene = write_scene(tmp)
        for res in args.res:
            for volume in ("dense", "octree"):
                for filtering in ("isotropic", "anisotropic"):
                    extra = ["--volume", volume, "--res", str(res)]
                    if filtering == "isotropic":
                        extra.append("--isotropic")
                    row = [res, volume, filtering]
                    for mode in ("gi", "direct", "indirect"):
                        e = extra + ["--mode", mode]
                        lit = mean_radiance(args.svogi, scene, tmp / "lit.exr", "0.1,0.8,0.5", "0.9,0.2,0.5", e)
                        dark = mean_radiance(args.svogi, scene, tmp / "dark.exr", "1.9,0.8,0.5", "1.1,0.2,0.5", e)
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
