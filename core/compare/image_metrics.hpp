#pragma once
// Image error metrics between a test image and a reference, over the RGB channels (alpha
// is ignored: it carries coverage, not radiance). All sums are in double.

#include "core/io/image.hpp"

namespace svogi {

/// Root mean squared error over all pixels and the three colour channels.
double rmse(const Image& test, const Image& reference);
/// Relative MSE: mean over pixels and channels of (t - r)^2 / (r^2 + epsilon), the
/// scale-independent error used for rendering comparisons (Rousselle et al. 2011, with an
/// epsilon that keeps black reference pixels from dominating).
double relativeMse(const Image& test, const Image& reference, double epsilon = 1e-2);
/// Mean linear RGB over all pixels (in double); zero for an empty image. The first figure to
/// compare against a reference: a too dark or too bright term shows here.
glm::dvec3 meanRgb(const Image& image);
/// Sum over pixels and channels of |t - r|, over the sum of r: how far two renders of the same
/// frame are apart, relative to its brightness (0 for equal images, 1 when the reference is
/// black and the test is not).
double relativeMeanAbsoluteDifference(const Image& test, const Image& reference);
/// Peak signal-to-noise ratio in dB, 10 log10(peak^2 / MSE); +infinity for equal images.
double psnr(const Image& test, const Image& reference, double peak = 1.0);

}  // namespace svogi
