"""Direct light from the shadow maps against the path tracer, with the same light shape: a
floor, a back wall, a box and a thin post under a sphere light of radius 0.12 m (the export
writes it as a spherical emitter of that radius, step 5), svogi's direct term (`--shadows maps`,
percentage-closer soft shadows) against the reference's max_depth 2. Step 7's target is LDR-FLIP
<= 0.03; measured 0.009 at 256x256 (reference 1024 spp, its own noise 0.002), and about the same
here at 96x96 (0.007; svogi supersampled 4x4 and box-filtered as the reference's pixels are). The
shadow cones (`--shadows cones`) are measured beside it: 0.023 at both sizes.
"""

from __future__ import annotations

import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import test_mitsuba_export as support  # noqa: E402
from svogi_reference import image_error  # noqa: E402

LIGHT = ["--light", "0.3,1.5,0.6,1.0,0.12", "--no-default-light"]
CAMERA = ["--eye", "0,1.0,2.6", "--target", "0,0.2,-0.2", "--fov", "45"]


def box(lo, hi):
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    c = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    faces = [(4, 5, 6, 7), (1, 0, 3, 2), (5, 1, 2, 6), (0, 4, 7, 3), (7, 6, 2, 3), (0, 1, 5, 4)]
    return [tuple(c[i] for i in f) for f in faces]


def write_scene(folder: Path) -> Path:
    quads = [((-1.5, 0, 1.5), (1.5, 0, 1.5), (1.5, 0, -1.5), (-1.5, 0, -1.5)),  # floor
             ((-1.5, 0, -1.5), (1.5, 0, -1.5), (1.5, 2, -1.5), (-1.5, 2, -1.5))]  # back wall
    quads += box((-0.5, 0.0, -0.3), (-0.1, 0.4, 0.1)) + box((0.35, 0.0, 0.2), (0.45, 0.7, 0.3))
    obj = folder / "sphere_light.obj"
    lines = ["mtllib sphere_light.mtl", "usemtl white"]
    for q in quads:
        lines += [f"v {x} {y} {z}" for x, y, z in q]
    lines += [f"f {4 * k + 1} {4 * k + 2} {4 * k + 3} {4 * k + 4}" for k in range(len(quads))]
    obj.write_text("\n".join(lines) + "\n")
    (folder / "sphere_light.mtl").write_text("newmtl white\nKd 0.7 0.7 0.7\n")
    return obj


class SphereLightShadows(unittest.TestCase):
    def test_shadow_maps_match_the_spherical_emitter(self):
        mr = support.mitsuba_render
        mr.mitsuba()
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            obj = write_scene(tmp)
            support.run_svogi("export", str(obj), "--mitsuba", str(tmp / "scene"), "--size", "96x96",
                              *LIGHT, *CAMERA)
            ref = mr.render_reference(tmp / "scene", mr.RenderSettings(spp=512, max_depth=2, pass_spp=256),
                                      [tmp / "cache"], log=print).image
            flip = {}
            for shadows in ("maps", "cones"):
                exr = tmp / f"svogi_{shadows}.exr"
                support.run_svogi("render", str(obj), "--res", "128", "--mode", "direct", "--shadows",
                                  shadows, "--size", "384x384", "--out", str(exr), *LIGHT, *CAMERA)
                ours = support.downsample(mr.read_exr(exr), 4)
                e = image_error.errors(ours, ref)
                flip[shadows] = e["flip_ldr"]
                print(f"shadows {shadows}: LDR-FLIP {e['flip_ldr']:.4f}, mean ratio {e['mean_ratio']:.3f}")
                self.assertAlmostEqual(e["mean_ratio"], 1.0, delta=0.03)
        self.assertLessEqual(flip["maps"], 0.03)
        # The maps are the more accurate source of the two.
        self.assertLess(flip["maps"], flip["cones"])


if __name__ == "__main__":
    unittest.main()
