"""The Cornell box's light against its real emitter: svogi models the ceiling quad as a spot
light (core/scene/cornell_box.cpp); the path-traced reference has the quad itself as an area
emitter. Without the blocks nothing shadows the direct light, so svogi's local (phong) view
and the reference's direct light (max_depth 2) differ only by the point-source approximation
of a 13 x 10.5 cm quad at 0.55 m: within 1.5% in total and 4% per pixel in the lower part of
the image, away from the box's edges (near the ceiling the quad is seen at grazing angles and no
point source can match it).

The 64x64, 1024-spp reference is committed (tests/data/references, keyed by the exported
scene's hash); a change to the export renders it again into a temporary cache (a few seconds).
"""

from __future__ import annotations

import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import test_mitsuba_export as support  # noqa: E402
from svogi_reference.image_error import luminance  # noqa: E402

COMMITTED = support.ROOT / "tests" / "data" / "references"


class CornellLight(unittest.TestCase):
    def test_direct_light_matches_the_quad_emitter(self):
        mr = support.mitsuba_render
        mr.mitsuba()
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            support.run_svogi("export", "cornell", "--no-blocks", "--mitsuba", str(tmp / "scene"),
                              "--size", "64x64")
            ref = mr.render_reference(tmp / "scene", mr.RenderSettings(spp=1024, max_depth=2, pass_spp=512),
                                      [tmp / "cache", COMMITTED], log=print).image
            exr = tmp / "svogi.exr"
            support.run_svogi("render", "cornell", "--no-blocks", "--mode", "phong", "--size", "256x256",
                              "--out", str(exr))
            ours = support.downsample(mr.read_exr(exr), 4)
        total = ours.sum(axis=(0, 1)) / ref.sum(axis=(0, 1))
        np.testing.assert_allclose(total, 1.0, atol=0.015)
        lo, lr = luminance(ours), luminance(ref)
        below = np.zeros_like(lr, dtype=bool)
        below[24:, :] = True  # the lower 5/8 of the image: floor, walls, back wall
        # Away from the box's edges, where a pixel straddles two walls and svogi's 4x4 samples
        # and the reference's continuous coverage differ by up to 1/8 pixel of the contrast.
        pad = np.pad(lr, 1, mode="edge")
        windows = np.stack([pad[dy:dy + lr.shape[0], dx:dx + lr.shape[1]]
                            for dy in range(3) for dx in range(3)])
        smooth = windows.max(axis=0) < 1.3 * windows.min(axis=0)
        lit = below & smooth & (lr > 0.01 * np.median(lr))
        self.assertGreater(lit.sum(), 1500)
        ratio = lo[lit] / lr[lit]
        self.assertLess(np.abs(ratio - 1).max(), 0.04, f"ratio {ratio.min()}..{ratio.max()}")


if __name__ == "__main__":
    unittest.main()
