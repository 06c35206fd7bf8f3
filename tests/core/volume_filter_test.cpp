// CPU reference of the radiance mip filter: the premultiplied box filter is the opacity-weighted
// average of colour with mean opacity; the directional filter composites each column front to
// back; and the half-float rounding used to compare GPU levels.
#include "core/reference/volume_filter.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace svogi {
namespace {

std::size_t at(int i, int j, int k, int n) {
    return static_cast<std::size_t>(i + n * (j + n * k));
}

// The isotropic rule written out for one column pair: over(c0, c1) + over(c1, c0).
glm::vec4 bothWays(const glm::vec4& c0, const glm::vec4& c1) {
    return c0 + (1.0f - c0.a) * c1 + c1 + (1.0f - c1.a) * c0;
}

TEST(VolumeFilter, IsotropicParentIsTheMeanOfWhatAxisRaysSee) {
    // One opaque red child at (0, 0, 0) and a half-transparent green one at (1, 1, 0): they
    // share no column, so each column pair with one of them gives 2 x it, the red one in 3
    // columns, the green one in 3; the parent is (3 * 2 red + 3 * 2 green) / 24.
    std::vector<glm::vec4> level(8, glm::vec4(0.0f));
    const glm::vec4 red(1.0f, 0.0f, 0.0f, 1.0f), green(0.0f, 0.5f, 0.0f, 0.5f);
    level[at(0, 0, 0, 2)] = red;
    level[at(1, 1, 0, 2)] = green;
    const std::vector<glm::vec4> parent = downsampleVolume(level, 2);
    ASSERT_EQ(parent.size(), 1u);
    const glm::vec4 expect = (6.0f * red + 6.0f * green) / 24.0f;
    for (int c = 0; c < 4; ++c)
        EXPECT_FLOAT_EQ(parent[0][c], expect[c]);
    // Two children in one x column: red in front of green composited both ways.
    level.assign(8, glm::vec4(0.0f));
    level[at(0, 0, 0, 2)] = green;
    level[at(1, 0, 0, 2)] = red;
    const glm::vec4 p = downsampleVolume(level, 2)[0];
    const glm::vec4 want = (bothWays(green, red) + 4.0f * green + 4.0f * red) / 24.0f;
    for (int c = 0; c < 4; ++c)
        EXPECT_FLOAT_EQ(p[c], want[c]);
}

TEST(VolumeFilter, IsotropicRuleKeepsTheColourOfARegionOfOneColour) {
    // A surface of colour c filling 1, 2, ... 8 of the children, opaque or half-transparent: the
    // parent's colour stays c (no darkening by empty space); only the opacity changes.
    const glm::vec3 c(0.3f, 0.6f, 0.9f);
    for (float alpha : {1.0f, 0.5f})
        for (int filled = 1; filled <= 8; ++filled) {
            std::vector<glm::vec4> level(8, glm::vec4(0.0f));
            for (int i = 0; i < filled; ++i)
                level[static_cast<std::size_t>(i)] = glm::vec4(c * alpha, alpha);
            const glm::vec4 p = downsampleVolume(level, 2)[0];
            EXPECT_GT(p.a, 0.0f);
            EXPECT_NEAR(p.r / p.a, c.r, 1e-6f);
            EXPECT_NEAR(p.g / p.a, c.g, 1e-6f);
            EXPECT_NEAR(p.b / p.a, c.b, 1e-6f);
        }
}

TEST(VolumeFilter, AUniformMediumGetsTheOpacityOfTheParentsLongerPath) {
    // Every child of opacity a: a ray crossing the parent crosses two of them, 1 - (1 - a)^2.
    for (float a : {0.1f, 0.5f, 0.9f, 1.0f}) {
        const std::vector<glm::vec4> level(8, glm::vec4(0.5f * a, 0.25f * a, a, a));
        const glm::vec4 p = downsampleVolume(level, 2)[0];
        EXPECT_NEAR(p.a, 1.0f - (1.0f - a) * (1.0f - a), 1e-6f);
        EXPECT_NEAR(p.b / p.a, 1.0f, 1e-6f);
    }
}

TEST(VolumeFilter, AOneVoxelWallKeepsItsOpacityAtEveryLevel) {
    // An opaque one-voxel wall x = 0 in a 64^3 volume. The mean of 8 children gave it 2^-l at
    // level l (1/64 at level 6): wide cones saw walls as nearly transparent. Now, at every
    // level, the directional value along the wall's normal stays 1 and the isotropic value
    // follows a(l + 1) = a(l) - a(l)^2 / 3, above 0.28 at level 6.
    const int n = 64;
    std::vector<glm::vec4> level0(static_cast<std::size_t>(n) * n * n, glm::vec4(0.0f));
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            level0[at(0, j, k, n)] = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    const auto chain = buildMipChain(level0, n);
    std::vector<glm::vec4> directional = level0;
    double a = 1.0;
    for (int l = 1; l < static_cast<int>(chain.size()); ++l) {
        const int size = n >> l;
        directional = downsampleDirectional(directional, 2 * size, VolumeDirection::kPosX);
        a = a - a * a / 3.0;
        for (int k = 0; k < size; ++k)
            for (int j = 0; j < size; ++j) {
                EXPECT_EQ(directional[at(0, j, k, size)].a, 1.0f) << "level " << l;
                EXPECT_NEAR(chain[static_cast<std::size_t>(l)][at(0, j, k, size)].a, a, 1e-5)
                    << "level " << l;
                EXPECT_NEAR(chain[static_cast<std::size_t>(l)][at(0, j, k, size)].r /
                                chain[static_cast<std::size_t>(l)][at(0, j, k, size)].a,
                            0.5f, 1e-6f);
            }
    }
    EXPECT_GT(chain[6][0].a, 0.28f);
    EXPECT_GT(chain[6][0].a, 18.0f / 64.0f);  // 18 times the mean's 1/64
}

TEST(VolumeFilter, ChainGoesDownToOneTexelByTheIsotropicRule) {
    const int n = 8;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<glm::vec4> level0(static_cast<std::size_t>(n * n * n));
    for (glm::vec4& v : level0) {
        const float a = u(rng) < 0.3f ? 0.0f : u(rng);
        v = glm::vec4(u(rng) * a, u(rng) * a, u(rng) * a, a);
    }
    const auto chain = buildMipChain(level0, n);
    ASSERT_EQ(chain.size(), 4u);
    EXPECT_EQ(chain[1].size(), 64u);
    EXPECT_EQ(chain[2].size(), 8u);
    ASSERT_EQ(chain[3].size(), 1u);
    // A texel of level 1 is the rule of its own children, here (1, 0, 1) from (2..3, 0..1, 2..3).
    std::array<glm::vec4, 8> children;
    for (int c = 0; c < 8; ++c)
        children[static_cast<std::size_t>(c)] =
            level0[at(2 + (c & 1), (c >> 1) & 1, 2 + (c >> 2), n)];
    const glm::vec4 expect = isotropicParent(children);
    EXPECT_EQ(chain[1][at(1, 0, 1, 4)], expect);
    // Opacity stays in [0, 1].
    for (const auto& level : chain)
        for (const glm::vec4& v : level) {
            EXPECT_GE(v.a, 0.0f);
            EXPECT_LE(v.a, 1.0f + 1e-6f);
        }
}

TEST(VolumeFilter, RejectsBadSizes) {
    EXPECT_THROW(downsampleVolume(std::vector<glm::vec4>(27), 3), Error);
    EXPECT_THROW(downsampleVolume(std::vector<glm::vec4>(8), 1), Error);
    EXPECT_THROW(downsampleVolume(std::vector<glm::vec4>(7), 2), Error);
}

// Exact binary16 -> float, for checking roundToHalf against every half value.
float halfBitsToFloat(std::uint16_t h) {
    const int sign = (h >> 15) & 1;
    const int exponent = (h >> 10) & 0x1f;
    const int mantissa = h & 0x3ff;
    float v;
    if (exponent == 0)
        v = std::ldexp(static_cast<float>(mantissa), -24);
    else if (exponent == 31)
        v = mantissa == 0 ? std::numeric_limits<float>::infinity()
                          : std::numeric_limits<float>::quiet_NaN();
    else
        v = std::ldexp(static_cast<float>(mantissa + 1024), exponent - 25);
    return sign != 0 ? -v : v;
}

/// The parent of one 2x2x2 block for every direction, in VolumeDirection order.
std::array<glm::vec4, 6> directionalParents(const std::vector<glm::vec4>& block) {
    std::array<glm::vec4, 6> p{};
    for (int d = 0; d < 6; ++d) {
        const std::vector<glm::vec4> parent =
            downsampleDirectional(block, 2, static_cast<VolumeDirection>(d));
        EXPECT_EQ(parent.size(), 1u);
        p[static_cast<std::size_t>(d)] = parent[0];
    }
    return p;
}

TEST(VolumeFilter, AWallAcrossARayStaysOpaqueAndAlongItKeepsItsCoverage) {
    // A full opaque plane of colour c at x = 0 (4 of the 8 children): every ray along x crosses
    // it (opacity 1, colour c), while a ray along y or z crosses it in half the columns. The
    // isotropic mean would give 1/2 for every direction.
    const glm::vec3 c(0.2f, 0.4f, 0.8f);
    std::vector<glm::vec4> block(8, glm::vec4(0.0f));
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            block[at(0, j, k, 2)] = glm::vec4(c, 1.0f);
    const std::array<glm::vec4, 6> p = directionalParents(block);
    for (int d = 0; d < 2; ++d) {
        EXPECT_FLOAT_EQ(p[static_cast<std::size_t>(d)].a, 1.0f) << "direction " << d;
        EXPECT_FLOAT_EQ(p[static_cast<std::size_t>(d)].b, c.b) << "direction " << d;
    }
    for (int d = 2; d < 6; ++d) {
        EXPECT_FLOAT_EQ(p[static_cast<std::size_t>(d)].a, 0.5f) << "direction " << d;
        EXPECT_FLOAT_EQ(p[static_cast<std::size_t>(d)].b / 0.5f, c.b) << "direction " << d;
    }
    // The isotropic rule: the 4 x columns give 8 opaque composites, the 2 y and 2 z columns at
    // x = 0 give 4 each, the columns at x = 1 nothing: opacity (8 + 4 + 4) / 24 = 2/3 (the mean
    // of 8 children gave 1/2).
    EXPECT_FLOAT_EQ(downsampleVolume(block, 2)[0].a, 2.0f / 3.0f);
}

TEST(VolumeFilter, EachDirectionSeesTheSideItMeetsFirst) {
    // One (y, z) column: a half-transparent red child at x = 0 in front of an opaque green one
    // at x = 1; the other 3 columns empty. Along +x: red over green,
    // (0.5, 0, 0, 0.5) + (1 - 0.5) (0, 1, 0, 1) = (0.5, 0.5, 0, 1), a quarter of it as the mean
    // of 4 columns. Along -x: the green child hides the red one: (0, 1, 0, 1) / 4.
    // Along y (or z) the two children lie in different columns: their mean, as isotropic
    // filtering but over 4 columns instead of 8 children: (0.5, 1, 0, 1.5) / 4.
    std::vector<glm::vec4> block(8, glm::vec4(0.0f));
    block[at(0, 1, 0, 2)] = {0.5f, 0.0f, 0.0f, 0.5f};
    block[at(1, 1, 0, 2)] = {0.0f, 1.0f, 0.0f, 1.0f};
    const std::array<glm::vec4, 6> p = directionalParents(block);
    EXPECT_EQ(p[0], glm::vec4(0.125f, 0.125f, 0.0f, 0.25f));
    EXPECT_EQ(p[1], glm::vec4(0.0f, 0.25f, 0.0f, 0.25f));
    for (int d = 2; d < 6; ++d)
        EXPECT_EQ(p[static_cast<std::size_t>(d)], glm::vec4(0.125f, 0.25f, 0.0f, 0.375f))
            << "direction " << d;
}

TEST(VolumeFilter, OpposedDirectionsAreMirrorImages) {
    // Mirroring the volume along an axis swaps that axis's two directions and keeps the others.
    const int n = 8;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<glm::vec4> level(static_cast<std::size_t>(n * n * n));
    for (glm::vec4& v : level) {
        const float a = u(rng) < 0.4f ? 0.0f : u(rng);
        v = glm::vec4(u(rng) * a, u(rng) * a, u(rng) * a, a);
    }
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<glm::vec4> mirrored(level.size());
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    glm::ivec3 q(i, j, k);
                    q[axis] = n - 1 - q[axis];
                    mirrored[at(q.x, q.y, q.z, n)] = level[at(i, j, k, n)];
                }
        for (int d = 0; d < 6; ++d) {
            const int swapped = d / 2 == axis ? d ^ 1 : d;
            const auto a = downsampleDirectional(level, n, static_cast<VolumeDirection>(d));
            const auto b =
                downsampleDirectional(mirrored, n, static_cast<VolumeDirection>(swapped));
            const int m = n / 2;
            for (int k = 0; k < m; ++k)
                for (int j = 0; j < m; ++j)
                    for (int i = 0; i < m; ++i) {
                        glm::ivec3 q(i, j, k);
                        q[axis] = m - 1 - q[axis];
                        const glm::vec4 x = a[at(i, j, k, m)];
                        const glm::vec4 y = b[at(q.x, q.y, q.z, m)];
                        for (int c = 0; c < 4; ++c)
                            ASSERT_NEAR(x[c], y[c], 1e-6f) << "axis " << axis << " dir " << d;
                    }
        }
    }
}

TEST(VolumeFilter, AOneVoxelWallShowsItsRadianceOnlyFromItsFront) {
    // An opaque lit wall x = 0 whose surface faces -x (the lit room's side) in a 2^3 block: a
    // ray travelling +x meets its front and sees its radiance, one travelling -x meets its back
    // and sees an opaque black wall; rays along the wall see it in full (edge-on).
    std::vector<glm::vec4> block(8, glm::vec4(0.0f));
    std::vector<glm::vec3> normals(8, glm::vec3(0.0f));
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j) {
            block[at(0, j, k, 2)] = glm::vec4(0.6f, 0.6f, 0.6f, 1.0f);
            normals[at(0, j, k, 2)] = glm::vec3(-1.0f, 0.0f, 0.0f);
        }
    const auto seen = [&](VolumeDirection d) {
        return downsampleDirectionalFacing(block, normals, 2, d)[0];
    };
    EXPECT_EQ(seen(VolumeDirection::kPosX), glm::vec4(0.6f, 0.6f, 0.6f, 1.0f));
    EXPECT_EQ(seen(VolumeDirection::kNegX), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (VolumeDirection d : {VolumeDirection::kPosY, VolumeDirection::kNegZ}) {
        const glm::vec4 v = seen(d);
        EXPECT_FLOAT_EQ(v.a, 0.5f);
        EXPECT_FLOAT_EQ(v.r / v.a, 0.6f);
    }
    // The weight itself: front, edge-on, back, and a voxel without a normal.
    EXPECT_EQ(facingWeight({-1, 0, 0}, {1, 0, 0}), 1.0f);
    EXPECT_EQ(facingWeight({0, 1, 0}, {1, 0, 0}), 1.0f);
    EXPECT_NEAR(facingWeight(glm::normalize(glm::vec3(1, 2, 0)), {1, 0, 0}),
                1.0 - 2.0 / std::sqrt(5.0), 1e-6);
    EXPECT_EQ(facingWeight({1, 0, 0}, {1, 0, 0}), 0.0f);
    EXPECT_EQ(facingWeight({0, 0, 0}, {1, 0, 0}), 1.0f);
    EXPECT_THROW(
        downsampleDirectionalFacing(block, std::vector<glm::vec3>(7), 2, VolumeDirection::kPosX),
        Error);
}

TEST(VolumeFilter, DirectionalFilterRejectsBadSizes) {
    EXPECT_THROW(downsampleDirectional(std::vector<glm::vec4>(27), 3, VolumeDirection::kPosX),
                 Error);
    EXPECT_THROW(downsampleDirectional(std::vector<glm::vec4>(7), 2, VolumeDirection::kNegZ),
                 Error);
}

TEST(VolumeFilter, RoundToHalfKeepsHalvesAndRoundsMidpointsToEven) {
    for (std::uint32_t bits = 0; bits < 0x7c00u; ++bits) {  // every finite positive half
        const float h = halfBitsToFloat(static_cast<std::uint16_t>(bits));
        ASSERT_EQ(roundToHalf(h), h) << "half 0x" << std::hex << bits;
        ASSERT_EQ(roundToHalf(-h), -h);
        if (bits + 1 < 0x7c00u) {
            const float next = halfBitsToFloat(static_cast<std::uint16_t>(bits + 1));
            const float mid = 0.5f * (h + next);  // exact in float
            // Ties go to the even mantissa.
            ASSERT_EQ(roundToHalf(mid), (bits & 1u) == 0 ? h : next)
                << "half 0x" << std::hex << bits;
            ASSERT_LE(std::fabs(roundToHalf(std::nextafter(mid, 0.0f)) - h), 0.0f);
            ASSERT_LE(halfRoundingError(h), 0.5f * (next - h) * 1.0000001f);
        }
    }
    EXPECT_EQ(roundToHalf(65519.0f), 65504.0f);
    EXPECT_TRUE(std::isinf(roundToHalf(65520.0f)));
    EXPECT_TRUE(std::isinf(roundToHalf(1e6f)));
    EXPECT_TRUE(std::isnan(roundToHalf(std::numeric_limits<float>::quiet_NaN())));
    EXPECT_EQ(roundToHalf(1.0f + 1.0f / 4096.0f), 1.0f);  // below half an ulp (2^-11)
    EXPECT_FLOAT_EQ(halfRoundingError(1.0f), 1.0f / 2048.0f);
}

}  // namespace
}  // namespace svogi
