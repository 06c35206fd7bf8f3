"""Image error of a render against its reference, per term (direct, indirect, gi).

The metrics, all computed from arrays (FLIP's own EXR reader misreads PIZ-compressed files):
  flip_ldr   LDR-FLIP of sRGB(clamp(k x)) for both images, k such that the reference's 99th
             percentile luminance maps to 1 (the same k for the test image)
  flip_hdr   HDR-FLIP of the linear images (FLIP picks the exposure range from the reference)
  rel_mse    mean over pixels and channels of (x - r)^2 / (r^2 + eps), eps = 0.01 mean(r)^2,
             so that it does not depend on the scene's units
  ssim       SSIM of the two sRGB(clamp(k x)) images (scikit-image, data range 1)
  mean_ratio mean luminance of the test image / the reference's: below 1 too dark

unlit_regions() compares the indirect term region by region where no direct light falls (the
target of step 7: a global scale factor cannot meet it).

smoothness() is issue 26's measure of blocks and blotches where a viewer looks: on flat
one-material regions (flat_regions(), from the reference's albedo, normal and position AOVs),
hf_s = mean |L - G_s(L)| / mean L of a luminance L, G_s a Gaussian of s pixels. On such a region
the albedo is constant, so hf measures the irradiance's own high frequencies. A path-traced
reference's hf is mostly its noise; noise_free_smoothness() estimates the noise-free value from
the reference at N and at N/2 samples per pixel.
"""

from __future__ import annotations

import numpy as np

LUMINANCE = np.array([0.2126, 0.7152, 0.0722], dtype=np.float64)


def luminance(rgb: np.ndarray) -> np.ndarray:
    return rgb[..., :3].astype(np.float64) @ LUMINANCE


def exposure_scale(reference: np.ndarray) -> float:
    """k of the LDR variant: the reference's 99th-percentile luminance maps to 1."""
    p99 = float(np.percentile(luminance(reference), 99.0))
    return 1.0 / p99 if p99 > 0.0 else 1.0


def to_ldr(rgb: np.ndarray, k: float) -> np.ndarray:
    c = np.clip(rgb[..., :3].astype(np.float64) * k, 0.0, 1.0)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1.0 / 2.4) - 0.055).astype(np.float32)


def errors(test: np.ndarray, reference: np.ndarray) -> dict:
    """Every metric of the module docstring, test against reference (HxWx3 linear arrays)."""
    import flip_evaluator as flip
    from skimage.metrics import structural_similarity

    if test.shape[:2] != reference.shape[:2]:
        raise ValueError(f"image sizes differ: {test.shape[1]}x{test.shape[0]} against "
                         f"{reference.shape[1]}x{reference.shape[0]}")
    t = np.maximum(np.nan_to_num(test[..., :3].astype(np.float32)), 0.0)
    r = np.maximum(reference[..., :3].astype(np.float32), 0.0)
    k = exposure_scale(r)
    tl, rl = to_ldr(t, k), to_ldr(r, k)
    _, flip_ldr, _ = flip.evaluate(rl, tl, "LDR", inputsRGB=True, applyMagma=False)
    _, flip_hdr, _ = flip.evaluate(r, t, "HDR", applyMagma=False)
    r64, t64 = r.astype(np.float64), t.astype(np.float64)
    eps = 0.01 * float(r64.mean()) ** 2 + 1e-30
    rel_mse = float(np.mean((t64 - r64) ** 2 / (r64 ** 2 + eps)))
    ssim = float(structural_similarity(rl, tl, channel_axis=2, data_range=1.0))
    ref_mean = float(luminance(r).mean())
    return {"flip_ldr": float(flip_ldr), "flip_hdr": float(flip_hdr), "rel_mse": rel_mse,
            "ssim": ssim, "mean_ratio": float(luminance(t).mean()) / ref_mean if ref_mean > 0 else float("nan"),
            "k": k}


def unlit_regions(test_indirect: np.ndarray, reference_indirect: np.ndarray,
                  reference_direct: np.ndarray, tile: int = 32, unlit_share: float = 0.75,
                  dark: float = 0.02) -> dict:
    """The indirect term's mean-luminance ratio, test / reference, per tile x tile region of the
    image that sees (almost) no direct light: at least `unlit_share` of its pixels have a
    reference direct luminance below `dark` times the reference direct's 99th percentile, and
    the reference's indirect light there is not 0. Returns the ratios (row-major tiles) and
    their summary: count, min, max, and the share within 25% of 1."""
    ti, ri = luminance(np.maximum(np.nan_to_num(test_indirect), 0.0)), luminance(reference_indirect)
    rd = luminance(reference_direct)
    threshold = dark * float(np.percentile(rd, 99.0))
    ratios = []
    h, w = ri.shape
    for y in range(0, h - tile + 1, tile):
        for x in range(0, w - tile + 1, tile):
            window = (slice(y, y + tile), slice(x, x + tile))
            if (rd[window] < threshold).mean() < unlit_share:
                continue
            ref_mean = float(ri[window].mean())
            if ref_mean <= 0.0:
                continue
            ratios.append(float(ti[window].mean()) / ref_mean)
    within = [r for r in ratios if abs(r - 1.0) <= 0.25]
    return {"count": len(ratios), "min": min(ratios) if ratios else float("nan"),
            "max": max(ratios) if ratios else float("nan"),
            "within_25": len(within) / len(ratios) if ratios else float("nan"), "ratios": ratios}


def flat_regions(albedo: np.ndarray, normal: np.ndarray, radius: int,
                 position: np.ndarray | None = None, albedo_tolerance: float = 0.01,
                 normal_tolerance: float = 0.01, plane_tolerance: float = 0.01) -> np.ndarray:
    """HxW bool: the pixels whose (2 radius + 1)^2 window lies on one flat surface of one
    material, inside the image. In the window every pixel's albedo is within albedo_tolerance
    x (the centre's largest channel + 0.01) of the centre's in each channel, and its normal
    within normal_tolerance (Euclidean) of the centre's, which is a unit vector (a pixel of
    nothing has normal 0; one that averages two faces is shorter than 1). With `position`, the
    window also stays on the centre's plane: for each pixel q, |n . (p_q - p)| <= plane_tolerance
    x |p_q - p|, which parts two parallel surfaces of one material seen one behind the other."""
    if radius < 0:
        raise ValueError(f"radius {radius} < 0")
    a = np.asarray(albedo, dtype=np.float64)[..., :3]
    n = np.asarray(normal, dtype=np.float64)[..., :3]
    p = None if position is None else np.asarray(position, dtype=np.float64)[..., :3]
    h, w = a.shape[:2]
    length = np.linalg.norm(n, axis=-1)
    flat = np.abs(length - 1.0) <= 1e-3
    flat &= np.isfinite(a).all(axis=-1)
    a_tol = albedo_tolerance * (a.max(axis=-1) + 0.01)
    if 2 * radius + 1 > min(h, w):
        return np.zeros((h, w), dtype=bool)
    flat[:radius, :] = flat[h - radius:, :] = False
    flat[:, :radius] = flat[:, w - radius:] = False
    inner = (slice(radius, h - radius), slice(radius, w - radius))
    for dy in range(-radius, radius + 1):
        for dx in range(-radius, radius + 1):
            if dy == 0 and dx == 0:
                continue
            moved = (slice(radius + dy, h - radius + dy), slice(radius + dx, w - radius + dx))
            ok = np.all(np.abs(a[moved] - a[inner]) <= a_tol[inner][..., None], axis=-1)
            ok &= np.linalg.norm(n[moved] - n[inner], axis=-1) <= normal_tolerance
            if p is not None:
                d = p[moved] - p[inner]
                off_plane = np.abs(np.einsum("...i,...i", n[inner], d))
                ok &= off_plane <= plane_tolerance * np.linalg.norm(d, axis=-1)
            flat[inner] &= ok
    return flat


GAUSSIAN_TRUNCATE = 3.0  # G_s reaches 3 s pixels: flat_regions(radius >= 3 max(s)) keeps it on the surface


def smoothness_radius(sigmas=(1, 2, 3)) -> int:
    """The flat_regions() radius at which every G_s of `sigmas` stays inside the region."""
    return int(np.ceil(GAUSSIAN_TRUNCATE * max(sigmas)))


def smoothness(luminance_image: np.ndarray, mask: np.ndarray, sigmas=(1, 2, 3)) -> dict:
    """hf_s = mean over the mask of |L - G_s(L)| / mean over the mask of L, per s in `sigmas`
    (a Gaussian of standard deviation s pixels, truncated at 3 s). The blur runs over the whole
    image: pass a mask whose pixels lie at least 3 max(s) from anything else (flat_regions with
    smoothness_radius(sigmas)) so that it only mixes pixels of their own surface. NaN where the
    mask is empty or L's mean on it is not positive."""
    from scipy.ndimage import gaussian_filter

    lum = np.asarray(luminance_image, dtype=np.float64)
    m = np.asarray(mask, dtype=bool)
    if lum.shape != m.shape:
        raise ValueError(f"luminance {lum.shape} and mask {m.shape} differ")
    mean = float(lum[m].mean()) if m.any() else 0.0
    result = {}
    for s in sigmas:
        if mean <= 0.0:
            result[s] = float("nan")
            continue
        blurred = gaussian_filter(lum, sigma=float(s), mode="nearest", truncate=GAUSSIAN_TRUNCATE)
        result[s] = float(np.abs(lum - blurred)[m].mean()) / mean
    return result


def noise_free_smoothness(hf_full, hf_half, spp_ratio: float = 2.0):
    """The noise-free hf estimated from a reference at N spp (hf_full) and one at N/2 spp with
    other seeds (hf_half): the noise's variance doubles at half the samples, so if hf^2 is the
    truth's plus the noise's, t^2 = 2 hf_full^2 - hf_half^2 (clamped at 0). With the other at
    N / spp_ratio spp, t^2 = (r hf_full^2 - hf_half^2) / (r - 1), r = spp_ratio. Exact for residuals
    whose distribution is Gaussian (mean |x| is then proportional to the RMS, and variances add).
    A truth of sharp steps has a sparse residual, and t overestimates it: on 8 px blocks of 2%
    contrast under white noise that makes hf_full 1.5 to 4 times the truth, t is 1.15 to 1.26 times
    the truth at 1 px, 1.02 to 1.07 at 2 px, 1.00 to 1.01 at 3 px. Floats, arrays, or dicts
    keyed alike (smoothness()'s) in, the same out."""
    if spp_ratio <= 1.0:
        raise ValueError(f"spp_ratio {spp_ratio}: the second render needs fewer samples")
    if isinstance(hf_full, dict):
        return {s: noise_free_smoothness(hf_full[s], hf_half[s], spp_ratio) for s in hf_full}
    r = float(spp_ratio)
    t = np.sqrt(np.maximum(0.0, (r * np.square(hf_full) - np.square(hf_half)) / (r - 1.0)))
    return float(t) if np.ndim(t) == 0 else t


def pareto_front(points: list[tuple[float, float]]) -> list[int]:
    """Indices of the points no other point beats on both time and error (lower is better)."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], float("inf")
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front
