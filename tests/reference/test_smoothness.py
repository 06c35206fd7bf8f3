"""Issue 26's smoothness metric (tools/svogi_reference/image_error.py: smoothness, flat_regions,
noise_free_smoothness) on images whose answer is known, and the AOV render
(mitsuba_render.render_aov) that gives the regions, on a tiny exported plane."""

from __future__ import annotations

import math
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))

from svogi_reference import image_error  # noqa: E402

SIGMAS = (1, 2, 3)
RADIUS = image_error.smoothness_radius(SIGMAS)


def inner_mask(h: int, w: int, radius: int) -> np.ndarray:
    m = np.zeros((h, w), dtype=bool)
    m[radius:h - radius, radius:w - radius] = True
    return m


class Smoothness(unittest.TestCase):
    def test_a_constant_image_has_no_high_frequencies(self):
        hf = image_error.smoothness(np.full((40, 50), 0.37), np.ones((40, 50), dtype=bool), SIGMAS)
        self.assertEqual(set(hf), set(SIGMAS))
        for s in SIGMAS:
            self.assertLess(hf[s], 1e-12, s)

    def test_a_linear_ramp_is_smooth_away_from_the_borders(self):
        y, x = np.mgrid[0:64, 0:80].astype(np.float64)
        ramp = 1.0 + 0.02 * x + 0.01 * y
        hf = image_error.smoothness(ramp, inner_mask(64, 80, RADIUS), SIGMAS)
        for s in SIGMAS:
            self.assertLess(hf[s], 1e-9, s)
        # At the border the clamped blur bends the ramp: the mask is what keeps hf at 0.
        border = image_error.smoothness(ramp, ~inner_mask(64, 80, RADIUS), SIGMAS)
        self.assertGreater(border[1], 1e-5)

    def test_a_sinusoid_loses_what_the_gaussian_removes(self):
        # L = 1 + a cos(2 pi x / P): the sampled Gaussian (weights exp(-k^2 / 2 s^2), |k| up to
        # 3 s, normalized) keeps g = sum_k w_k cos(2 pi k / P) of the wave, so on whole periods
        # hf_s = a (1 - g) mean_x |cos(2 pi x / P)|, computed here from the kernel directly.
        a, period = 0.1, 16
        width = 2 * RADIUS + 4 * period
        image = 1.0 + a * np.cos(2.0 * np.pi * np.mgrid[0:48, 0:width][1] / period)
        hf = image_error.smoothness(image, inner_mask(48, width, RADIUS), SIGMAS)
        mean_abs_cos = np.abs(np.cos(2.0 * np.pi * np.arange(period) / period)).mean()
        for s in SIGMAS:
            k = np.arange(-int(3 * s + 0.5), int(3 * s + 0.5) + 1)
            w = np.exp(-k ** 2 / (2.0 * s * s))
            g = float(np.sum(w * np.cos(2.0 * np.pi * k / period)) / w.sum())
            expected = a * (1.0 - g) * mean_abs_cos
            self.assertAlmostEqual(hf[s] / expected, 1.0, delta=1e-6, msg=f"s={s}")
        self.assertLess(hf[1], hf[2])  # a wider Gaussian removes more of the wave

    def test_the_noise_free_estimate_recovers_the_clean_image(self):
        # A clean image with a high-frequency part of its own (a blurred random field, 2%), and
        # per-pixel Gaussian noise of variance v (the "full" reference) and 2v (the "half"), as
        # a path tracer's noise at N and N/2 samples (hf_full about 1.5 times the clean hf at
        # 1 px, as in issue 26's room). The residual of either is Gaussian, so t = sqrt(2
        # hf_full^2 - hf_half^2) is the clean hf up to sampling: over seeds its ratio to the
        # truth is 1.000 with a spread of 2.4% at 1 px and 1% at 2 and 3 px; allowed: 6%.
        from scipy.ndimage import gaussian_filter

        rng = np.random.default_rng(26)
        h = w = 128
        field = gaussian_filter(rng.standard_normal((h, w)), 1.0)
        clean = 1.0 + 0.02 * field / field.std()
        mask = inner_mask(h, w, RADIUS)
        truth = image_error.smoothness(clean, mask, SIGMAS)
        sigma = 0.01
        full = clean + rng.normal(0.0, sigma, (h, w))
        half = clean + rng.normal(0.0, sigma * math.sqrt(2.0), (h, w))
        hf_full = image_error.smoothness(full, mask, SIGMAS)
        hf_half = image_error.smoothness(half, mask, SIGMAS)
        t = image_error.noise_free_smoothness(hf_full, hf_half)
        for s in SIGMAS:
            self.assertGreater(hf_full[s], 1.05 * truth[s], f"s={s}: the noise should matter")
            self.assertAlmostEqual(t[s] / truth[s], 1.0, delta=0.06, msg=f"s={s}")
        self.assertGreater(hf_full[1], 1.3 * truth[1])

    def test_noise_free_smoothness_of_numbers(self):
        self.assertAlmostEqual(image_error.noise_free_smoothness(0.02, 0.02), 0.02)
        self.assertAlmostEqual(image_error.noise_free_smoothness(math.sqrt(0.5), 1.0), 0.0)
        self.assertEqual(image_error.noise_free_smoothness(0.01, 0.1), 0.0)  # clamped, not NaN
        self.assertAlmostEqual(image_error.noise_free_smoothness(0.05, math.sqrt(0.005 - 0.0009)), 0.03)
        # hf^2 = t^2 + c / spp: at N = 3000 and N / 3 = 1000 spp, t = 0.01, c = 0.9.
        full, third = math.sqrt(1e-4 + 0.9 / 3000), math.sqrt(1e-4 + 0.9 / 1000)
        self.assertAlmostEqual(image_error.noise_free_smoothness(full, third, spp_ratio=3.0), 0.01)
        self.assertNotAlmostEqual(image_error.noise_free_smoothness(full, third), 0.01, places=3)

    def test_an_empty_mask_gives_nan(self):
        hf = image_error.smoothness(np.ones((20, 20)), np.zeros((20, 20), dtype=bool), SIGMAS)
        self.assertTrue(all(math.isnan(v) for v in hf.values()))


class FlatRegions(unittest.TestCase):
    def aov(self):
        """64x64: albedo 0.5 left of column 32, 0.8 from it; normal +y above row 40, +z from it;
        every pixel on the plane through its own position and normal (positions on a grid)."""
        h = w = 64
        albedo = np.full((h, w, 3), 0.5)
        albedo[:, 32:] = 0.8
        normal = np.zeros((h, w, 3))
        normal[:40, :, 1] = 1.0
        normal[40:, :, 2] = 1.0
        y, x = np.mgrid[0:h, 0:w].astype(np.float64)
        position = np.zeros((h, w, 3))
        position[..., 0] = x
        position[:40, :, 2] = y[:40]   # the plane y = 0 (normal +y)
        position[40:, :, 1] = y[40:]   # the plane z = 0 (normal +z)
        return albedo, normal, position

    def expected(self, radius, edges_x=(32,), edges_y=(40,), h=64, w=64):
        """Independently: inside the image by radius, and no edge between pixel i - 1 and i
        with i within (c - radius, c + radius]: the window [c - r, c + r] then spans it."""
        m = inner_mask(h, w, radius)
        for e in edges_x:
            m[:, max(0, e - radius):e + radius] = False
        for e in edges_y:
            m[max(0, e - radius):e + radius, :] = False
        return m

    def test_albedo_edges_and_normal_creases_are_kept_out_by_the_radius(self):
        albedo, normal, position = self.aov()
        for radius in (0, 1, 3):
            got = image_error.flat_regions(albedo, normal, radius, position)
            np.testing.assert_array_equal(got, self.expected(radius) if radius else np.ones((64, 64), bool),
                                          err_msg=f"radius {radius}")
        # The edge pixels themselves, and those next to them: not flat at radius 1.
        got = image_error.flat_regions(albedo, normal, 1)
        self.assertFalse(got[10, 31] or got[10, 32] or got[39, 10] or got[40, 10])
        self.assertTrue(got[10, 29] and got[10, 34] and got[37, 10] and got[42, 10])

    def test_a_faint_albedo_step_and_a_slight_bend_count_as_edges(self):
        albedo, normal, _ = self.aov()
        albedo[:, 32:] = 0.5 * 1.02  # 2% brighter: above the 1% tolerance
        normal[40:] = [0.0, math.cos(0.05), math.sin(0.05)]  # a 3 degree bend
        np.testing.assert_array_equal(image_error.flat_regions(albedo, normal, 2), self.expected(2))

    def test_pixels_of_nothing_and_averaged_normals_are_not_flat(self):
        albedo, normal, _ = self.aov()
        normal[5:9, 5:9] = 0.0  # the background: no hit
        normal[20, 20] = [0.0, 0.8, 0.0]  # a pixel that averaged two faces
        got = image_error.flat_regions(albedo, normal, 0)
        self.assertFalse(got[5:9, 5:9].any())
        self.assertFalse(got[20, 20])
        self.assertTrue(got[20, 21] and got[4, 4])
        self.assertFalse(image_error.flat_regions(albedo, normal, 1)[19:22, 19:22].any())

    def test_parallel_surfaces_one_behind_the_other_are_parted_by_the_position(self):
        albedo = np.full((32, 32, 3), 0.6)
        normal = np.zeros((32, 32, 3))
        normal[..., 2] = 1.0
        y, x = np.mgrid[0:32, 0:32].astype(np.float64)
        position = np.stack([x * 0.01, y * 0.01, np.where(x < 16, 0.0, -2.0)], axis=-1)
        without = image_error.flat_regions(albedo, normal, 2)
        with_position = image_error.flat_regions(albedo, normal, 2, position)
        np.testing.assert_array_equal(without, inner_mask(32, 32, 2))
        np.testing.assert_array_equal(with_position, self.expected(2, (16,), (), 32, 32))


class AovRender(unittest.TestCase):
    def test_the_albedo_aov_is_the_materials_albedo_on_a_flat_plane(self):
        import test_mitsuba_export as support
        from svogi_reference import mitsuba_render

        with tempfile.TemporaryDirectory() as tmp:
            d = Path(tmp)
            plane = support.write_plane_obj(d, 0.35, half=1.0)
            scene = d / "scene"
            support.run_svogi("export", str(plane), "--mitsuba", str(scene), "--size", "32x32",
                              "--eye", "0.3,2.0,1.2", "--target", "0,0,0", "--fov", "60")
            cache = [d / "cache"]
            aov = mitsuba_render.render_aov(scene, cache, log=lambda m: None)
            self.assertEqual(aov.albedo.shape, (32, 32, 3))
            hit = np.linalg.norm(aov.normal, axis=-1) > 0.5
            self.assertGreater(hit.mean(), 0.2)
            self.assertLess(hit.mean(), 1.0)  # the plane's edge is in view: some pixels miss
            flat = image_error.flat_regions(aov.albedo, aov.normal, 2, aov.position)
            self.assertGreater(flat.sum(), 50)
            np.testing.assert_allclose(aov.albedo[flat], 0.35, atol=1e-5)
            np.testing.assert_allclose(np.abs(aov.normal[flat][:, 1]), 1.0, atol=1e-5)
            np.testing.assert_allclose(aov.position[flat][:, 1], 0.0, atol=1e-4)
            miss = np.all(aov.normal == 0.0, axis=-1)  # no sample of the pixel hit the plane
            self.assertTrue(miss.any())
            np.testing.assert_array_equal(aov.albedo[miss], 0.0)
            # The second call is served by the cache, under a key of its own.
            again = mitsuba_render.render_aov(scene, cache, log=lambda m: None)
            np.testing.assert_array_equal(again.albedo, aov.albedo)
            self.assertEqual(again.info["kind"], "aov")


if __name__ == "__main__":
    unittest.main()
