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


def pareto_front(points: list[tuple[float, float]]) -> list[int]:
    """Indices of the points no other point beats on both time and error (lower is better)."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], float("inf")
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front
