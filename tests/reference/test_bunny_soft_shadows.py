"""Soft shadows on a curved receiver against the path tracer: the Cornell box with the bunny
(its ceiling light is a sphere light of the quad's area for svogi, and the quad itself for the
reference), svogi's direct term from the shadow maps against the reference's max_depth 2, on the
bunny's part of the image. The bunny's back lies in the penumbra of its ears: the blocker search
once counted the back's own bumps as blockers and left dark patches with the shapes of the facets
there (issue 26). A guard, not the patches' own test: measured at 96x96 (svogi supersampled 4x4
and box-filtered as the reference's pixels are; reference 512 spp), LDR-FLIP of the bunny's crop
is 0.0906 with the bumps counted and 0.0956 now, mean ratio 1.014 and 1.026, and neither shows a
dark patch at this size (at 256x256 the old rule left 13 pixels below 60% of the reference on
the back, the new one none; FLIP 0.111 both). tests/gpu/curved_receiver_shadow_test.cpp tests the
cause on a wavy floor against the analytic visibility.
"""

from __future__ import annotations

import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np
from scipy.ndimage import uniform_filter

sys.path.insert(0, str(Path(__file__).resolve().parent))
import test_mitsuba_export as support  # noqa: E402
from svogi_reference import image_error  # noqa: E402

BUNNY = support.ROOT / "data" / "meshes" / "bunny00.off"
# The bunny's pixels in the box's default camera at 96x96 (rows, columns).
CROP = (slice(48, 88), slice(30, 68))


class BunnySoftShadows(unittest.TestCase):
    @unittest.skipUnless(BUNNY.exists(), f"{BUNNY} is not unpacked (scripts/setup.sh)")
    def test_the_bunny_in_its_ears_penumbra_matches_the_path_tracer(self):
        mr = support.mitsuba_render
        mr.mitsuba()
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            scene = ["cornell", "--insert", str(BUNNY)]
            support.run_svogi("export", *scene, "--mitsuba", str(tmp / "scene"), "--size", "96x96")
            ref = mr.render_reference(tmp / "scene", mr.RenderSettings(spp=512, max_depth=2, pass_spp=256),
                                      [tmp / "cache"], log=print).image
            exr = tmp / "svogi_direct.exr"
            support.run_svogi("render", *scene, "--res", "64", "--mode", "direct", "--size", "384x384",
                              "--out", str(exr))
            ours = support.downsample(mr.read_exr(exr), 4)
            e = image_error.errors(ours[CROP], ref[CROP])
            # Dark patches: pixels the reference lights (above 30% of its 99th percentile) that
            # svogi renders below 60% of it, after a 3x3 box filter on both (the reference's noise).
            lum_ref = uniform_filter(image_error.luminance(ref), 3)[CROP]
            lum_ours = uniform_filter(image_error.luminance(ours), 3)[CROP]
            lit = lum_ref > 0.3 * np.percentile(image_error.luminance(ref), 99)
            dark = int(np.count_nonzero(lit & (lum_ours < 0.6 * lum_ref)))
            print(f"bunny crop: LDR-FLIP {e['flip_ldr']:.4f}, mean ratio {e['mean_ratio']:.3f}, "
                  f"dark patches {dark} of {int(lit.sum())} lit pixels")
            self.assertLessEqual(e["flip_ldr"], 0.11)
            self.assertAlmostEqual(e["mean_ratio"], 1.0, delta=0.05)
            self.assertLessEqual(dark, 0.005 * lit.sum())


if __name__ == "__main__":
    unittest.main()
