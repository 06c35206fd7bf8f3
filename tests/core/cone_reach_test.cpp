// The coarsest mip level a cone reads (core/grid/cone_reach.hpp) against a replay of the cone
// tracer's own march (shaders/include/cone_tracing.glsl traceCone): the levels its samples take,
// with the one above a fractional level, never pass the bound, and the bound is reached.
#include "core/grid/cone_reach.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace svogi;

namespace {

// traceCone's sample levels, in float as the shader computes them, for a cone far from any
// surface (the level cap by height is off): the coarsest level a sample reads.
int marchedCoarsestLevel(float aperture, float maxDistance, float h, float stepFactor) {
    const float tanHalf = std::tan(0.5f * aperture);
    int coarsest = 0;
    for (float t = h; t < maxDistance;) {
        const float footprint = std::max(h, 2.0f * t * tanHalf);
        const float level = std::log2(footprint / h);
        coarsest = std::max(coarsest, static_cast<int>(std::ceil(level)));
        t += stepFactor * h * std::exp2(level);
    }
    return coarsest;
}

}  // namespace

TEST(ConeReach, NoSampleOfTheMarchReadsACoarserLevel) {
    for (const float apertureDeg : {1.0f, 10.0f, 30.0f, 60.0f, 90.0f, 120.0f, 170.0f})
        for (const float reach : {0.05f, 0.1f, 0.37f, 1.0f, 3.0f})
            for (const float step : {0.1f, 0.5f, 1.0f}) {
                const float aperture = apertureDeg * std::numbers::pi_v<float> / 180.0f;
                const float h = 1.0f / 64.0f;
                const int marched = marchedCoarsestLevel(aperture, reach, h, step);
                const int bound = coarsestConeLevel(aperture, reach, h);
                EXPECT_LE(marched, bound) << apertureDeg << " deg, " << reach << ", " << step;
                // Tight: the finest steps reach the bound or the level below it. (Wider cones
                // step by more than a level at a time: at 170 degrees each sample is 3.3 times
                // as far as the last.)
                if (step == 0.1f && apertureDeg <= 120.0f) {
                    EXPECT_GE(marched, bound - 1) << apertureDeg << " deg, " << reach;
                }
            }
}

TEST(ConeReach, ShadowConesStayBelowTheirDistance) {
    const double h = 1.0 / 64.0;
    EXPECT_EQ(coarsestShadowConeLevel(h / 2, h), 0);
    EXPECT_EQ(coarsestShadowConeLevel(1.0, h), 7);  // log2(64) = 6, plus the margin's ceil
    EXPECT_EQ(coarsestShadowConeLevel(0.9, h), 6);
}

TEST(ConeReach, WideOrEndlessConesReachEveryLevel) {
    EXPECT_GT(coarsestConeLevel(std::numbers::pi, 1.0, 0.01), 1000);
    EXPECT_GT(coarsestConeLevel(1.0, INFINITY, 0.01), 1000);
    EXPECT_EQ(coarsestConeLevel(1.0, 0.0, 0.01), 0);
}
