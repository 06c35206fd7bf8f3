"""Textures and alpha masks in the Mitsuba export: a quad with a 4x4 texture of distinct
colours, two texels of it transparent (glTF alpha mode MASK), seen face-on under a sun. svogi's
local shading and the reference's direct light must agree pixel by pixel: a texture flipped in
u or v, a factor not baked in, an sRGB texture read as linear or a mask on the wrong texels
would each break it. (The mask's edges are where svogi's bilinear alpha of a checker crosses
0.5, which is the texel boundary, the reference's nearest-filtered mask.)
"""

from __future__ import annotations

import json
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np
from PIL import Image as PilImage

sys.path.insert(0, str(Path(__file__).resolve().parent))
import test_mitsuba_export as support  # noqa: E402

# sRGB bytes, row 0 at the top of the image; alpha 0 on two texels of the top row's right half.
TEXELS = np.array([[[230, 40, 40], [40, 230, 40], [40, 40, 230], [230, 230, 40]],
                   [[200, 120, 60], [60, 200, 120], [120, 60, 200], [250, 250, 250]],
                   [[90, 90, 90], [160, 20, 120], [20, 160, 160], [140, 140, 20]],
                   [[255, 128, 0], [0, 128, 255], [128, 255, 0], [60, 60, 60]]], dtype=np.uint8)
TRANSPARENT = [(0, 2), (0, 3)]  # (row, column)
FACTOR = [0.8, 0.9, 1.0, 1.0]


def write_quad_gltf(folder: Path) -> Path:
    rgba = np.concatenate([TEXELS, np.full((4, 4, 1), 255, np.uint8)], axis=2)
    for r, c in TRANSPARENT:
        rgba[r, c, 3] = 0
    PilImage.fromarray(rgba, "RGBA").save(folder / "texels.png")
    # glTF's uv (0, 0) is the image's top-left corner: the quad's top-left vertex.
    positions = [(-1, 1, 0), (1, 1, 0), (1, -1, 0), (-1, -1, 0)]
    gltf = support.single_mesh_gltf(
        {"POSITION": positions, "NORMAL": [(0, 0, 1)] * 4, "TEXCOORD_0": [(0, 0), (1, 0), (1, 1), (0, 1)]},
        [0, 3, 2, 0, 2, 1],
        {"name": "texels", "alphaMode": "MASK", "alphaCutoff": 0.5, "doubleSided": True,
         "pbrMetallicRoughness": {"baseColorFactor": FACTOR, "baseColorTexture": {"index": 0},
                                  "metallicFactor": 0, "roughnessFactor": 1}},
        {"type": "directional", "intensity": 3.0, "color": [1, 1, 1]},
        {},  # the sun keeps glTF's default orientation: it shines along -z, onto the quad
        images=[{"uri": "texels.png"}],
        textures=[{"source": 0}])  # glTF's default sampler: repeat, as svogi always samples
    path = folder / "quad.gltf"
    path.write_text(json.dumps(gltf))
    return path


class TexturedMask(unittest.TestCase):
    def test_texture_and_mask_match_svogi(self):
        mr = support.mitsuba_render
        mr.mitsuba()
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            scene = write_quad_gltf(tmp)
            args = [str(scene), "--eye", "0,0,3", "--target", "0,0,0", "--fov", "45"]
            support.run_svogi("export", *args, "--mitsuba", str(tmp / "m"), "--size", "48x48")
            xml = (tmp / "m" / "scene.xml").read_text()
            self.assertIn('type="mask"', xml)
            self.assertIn('type="volpath"', xml)
            ref = mr.render_reference(tmp / "m", mr.RenderSettings(spp=256, max_depth=2, pass_spp=128),
                                      [tmp / "cache"], log=lambda m: None).image
            exr = tmp / "svogi.exr"
            support.run_svogi("render", *args, "--size", "192x192", "--mode", "phong", "--out", str(exr))
            ours = support.downsample(mr.read_exr(exr), 4)

        # The quad spans x, y in [-1, 1] at 3 m: pixel centres inside it, away from its edge and
        # from the texel boundaries (where bilinear colour and coverage are steep).
        t = np.tan(np.radians(45) / 2)
        ndc = (np.arange(48) + 0.5) / 48 * 2 - 1
        x = ndc * t * 3.0  # world x of each column's centre on the quad
        y = -ndc * t * 3.0  # world y of each row's centre (row 0 at the top)
        u = (x + 1) / 2  # the quad's uv: (0, 0) at its top-left corner (-1, 1)
        v = (1 - y) / 2
        texel_u, texel_v = u * 4, v * 4
        inside_u = (u > 0.03) & (u < 0.97) & (np.abs(texel_u - np.round(texel_u)) > 0.2)
        inside_v = (v > 0.03) & (v < 0.97) & (np.abs(texel_v - np.round(texel_v)) > 0.2)
        checked = 0
        for row in np.nonzero(inside_v)[0]:
            for col in np.nonzero(inside_u)[0]:
                tr, tc = int(texel_v[row]), int(texel_u[col])
                if (tr, tc) in TRANSPARENT:
                    self.assertLess(ref[row, col].max(), 1e-6, (row, col))
                    self.assertLess(ours[row, col].max(), 1e-6, (row, col))
                    continue
                np.testing.assert_allclose(ours[row, col], ref[row, col], rtol=0.04, atol=0.005,
                                           err_msg=f"pixel ({col}, {row}), texel ({tc}, {tr})")
                checked += 1
        self.assertGreater(checked, 300)
        # Far from the boundaries the colour is the texel's own: sRGB-decoded x factor x E / pi.
        row, col = int(np.argmin(np.abs(v * 4 - 3.5))), int(np.argmin(np.abs(u * 4 - 0.5)))
        expected = (TEXELS[3, 0] / 255.0)
        expected = np.where(expected <= 0.04045, expected / 12.92, ((expected + 0.055) / 1.055) ** 2.4)
        expected = expected * np.array(FACTOR[:3]) * 3.0 / np.pi
        # (Within 5%: the pixel is 0.05 texel from the centre, where neighbours blend in.)
        np.testing.assert_allclose(ref[row, col], expected, rtol=0.05, atol=0.02)


if __name__ == "__main__":
    unittest.main()
