"""The metrics of tools/svogi_reference/image_error.py on images whose answer is known."""

from __future__ import annotations

import sys
import unittest
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))

from svogi_reference import image_error  # noqa: E402


class ImageError(unittest.TestCase):
    def setUp(self):
        rng = np.random.default_rng(7)
        self.ref = (rng.random((48, 64, 3)) * 0.5 + 0.1).astype(np.float32)

    def test_an_image_against_itself_has_no_error(self):
        e = image_error.errors(self.ref, self.ref)
        self.assertEqual(e["flip_ldr"], 0.0)
        self.assertEqual(e["rel_mse"], 0.0)
        self.assertAlmostEqual(e["ssim"], 1.0, places=6)
        self.assertAlmostEqual(e["mean_ratio"], 1.0, places=6)

    def test_mean_ratio_and_relative_mse_of_a_scaled_image(self):
        e = image_error.errors(2.0 * self.ref, self.ref)
        self.assertAlmostEqual(e["mean_ratio"], 2.0, places=5)
        r = self.ref.astype(np.float64)
        expected = np.mean(r ** 2 / (r ** 2 + 0.01 * r.mean() ** 2))
        self.assertAlmostEqual(e["rel_mse"], expected, places=5)
        self.assertGreater(e["flip_ldr"], 0.05)

    def test_the_exposure_maps_the_99th_percentile_to_one(self):
        k = image_error.exposure_scale(self.ref)
        lum = image_error.luminance(self.ref * k)
        self.assertAlmostEqual(float(np.percentile(lum, 99.0)), 1.0, places=5)
        # The LDR images are sRGB-encoded: linear 0.5 encodes as 0.7354.
        self.assertAlmostEqual(float(image_error.to_ldr(np.full((1, 1, 3), 0.5), 1.0)[0, 0, 0]),
                               0.735357, places=5)

    def test_more_error_scores_worse(self):
        small = image_error.errors(self.ref * 1.05, self.ref)
        large = image_error.errors(self.ref * 1.5, self.ref)
        for metric in ("flip_ldr", "flip_hdr", "rel_mse"):
            self.assertLess(small[metric], large[metric], metric)
        self.assertGreater(small["ssim"], large["ssim"])

    def test_pareto_front(self):
        points = [(1.0, 0.5), (2.0, 0.4), (2.5, 0.45), (3.0, 0.1), (0.5, 0.9), (3.0, 0.2)]
        self.assertEqual(image_error.pareto_front(points), [4, 0, 1, 3])

    def test_sizes_must_agree(self):
        with self.assertRaises(ValueError):
            image_error.errors(self.ref[:10], self.ref)

    def test_unlit_regions_are_compared_one_by_one(self):
        # A 64x64 reference: direct light on the left half only, indirect 1 everywhere. A test
        # image twice too bright in the unlit top-right region and right in the unlit
        # bottom-right one: two regions, ratios 2 and 1, one of them within 25%.
        direct = np.zeros((64, 64, 3), np.float32)
        direct[:, :32] = 1.0
        indirect = np.ones((64, 64, 3), np.float32)
        test = indirect.copy()
        test[:32, 32:] = 2.0
        u = image_error.unlit_regions(test, indirect, direct, tile=32)
        self.assertEqual(u["count"], 2)
        self.assertAlmostEqual(u["min"], 1.0, places=6)
        self.assertAlmostEqual(u["max"], 2.0, places=6)
        self.assertAlmostEqual(u["within_25"], 0.5)
        # No global scale brings both regions within 25%.
        for scale in (0.5, 0.6, 0.7, 0.8, 1.25):
            scaled = image_error.unlit_regions(test * scale, indirect, direct, tile=32)
            self.assertLess(scaled["within_25"], 1.0)


if __name__ == "__main__":
    unittest.main()
