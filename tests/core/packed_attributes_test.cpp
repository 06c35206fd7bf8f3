// The octree's packed leaf attributes (core/reference/packed_attributes.hpp): normals round-trip
// within the stated quantisation bound, the flags survive, and fp16 decoding is exact.
#include "core/reference/packed_attributes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace svogi {
namespace {

TEST(PackedAttributes, NormalsRoundTripWithinTheQuantisationBound) {
    std::mt19937 rng(3);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    float worst = 0.0f;
    for (int i = 0; i < 20000; ++i) {
        glm::vec3 n(gauss(rng), gauss(rng), gauss(rng));
        if (glm::length(n) < 1e-3f)
            continue;
        n = glm::normalize(n);
        const glm::vec4 decoded = unpackLeafNormal(packLeafNormal(glm::vec4(n, 1.0f)));
        EXPECT_EQ(decoded.w, 1.0f);
        EXPECT_NEAR(glm::length(glm::vec3(decoded)), 1.0f, 1e-6f);
        worst = std::max(worst, glm::length(glm::vec3(decoded) - n));
    }
    // sqrt(3) / 1022: every component within 1/1022 before the renormalisation.
    EXPECT_LE(worst, std::sqrt(3.0f) / 1022.0f);
    EXPECT_GT(worst, 0.0f);
    // Axis-aligned normals are exact.
    EXPECT_EQ(unpackLeafNormal(packLeafNormal({0.0f, 0.0f, -1.0f, 1.0f})),
              glm::vec4(0.0f, 0.0f, -1.0f, 1.0f));
}

TEST(PackedAttributes, FlagsAndTheCancelledNormal) {
    // Empty leaf: all zero.
    EXPECT_EQ(packLeafNormal(glm::vec4(0.0f)), 0u);
    EXPECT_EQ(unpackLeafNormal(0u), glm::vec4(0.0f));
    // Occupied, but the fragments' normals cancelled: no direction, still occupied.
    EXPECT_EQ(unpackLeafNormal(packLeafNormal({0.0f, 0.0f, 0.0f, 1.0f})),
              glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

TEST(PackedAttributes, HalfDecodingIsExact) {
    EXPECT_EQ(halfBitsToFloat(0x3C00u), 1.0f);
    EXPECT_EQ(halfBitsToFloat(0xC000u), -2.0f);
    EXPECT_EQ(halfBitsToFloat(0x7BFFu), 65504.0f);
    EXPECT_EQ(halfBitsToFloat(0x0001u), std::ldexp(1.0f, -24));
    EXPECT_TRUE(std::isinf(halfBitsToFloat(0x7C00u)));
    // Emission: r | g << 16, b.
    EXPECT_EQ(unpackLeafEmission(0x40003C00u, 0x7BFFu), glm::vec3(1.0f, 2.0f, 65504.0f));
}

// Every finite half's bits, decoded and encoded again, are the same bits (the encoder is exact
// on halves), and a float between halves encodes as roundToHalf's nearest (ties to even).
TEST(PackedAttributes, HalfEncodingIsTheNearestHalf) {
    for (std::uint32_t bits = 0; bits < 0x10000u; ++bits) {
        if (((bits >> 10) & 31u) == 31u)
            continue;  // infinities and NaNs
        const float x = halfBitsToFloat(static_cast<std::uint16_t>(bits));
        ASSERT_EQ(floatToHalfBits(x), bits) << x;
        // Halfway to the next half up (towards +inf in magnitude) and a quarter of the way.
        const std::uint32_t up = bits + 1;
        if (((up >> 10) & 31u) == 31u || (bits & 0x8000u) != (up & 0x8000u))
            continue;
        const float next = halfBitsToFloat(static_cast<std::uint16_t>(up));
        const float quarter = x + 0.25f * (next - x), half = x + 0.5f * (next - x);
        ASSERT_EQ(floatToHalfBits(quarter), bits) << quarter;
        ASSERT_EQ(floatToHalfBits(half), (bits & 1u) == 0u ? bits : up) << half;  // ties to even
    }
    EXPECT_EQ(floatToHalfBits(70000.0f), 0x7C00u);
    EXPECT_EQ(floatToHalfBits(-70000.0f), 0xFC00u);
    // Radiance: r | g << 16, b | a << 16.
    const auto words = packLeafRadiance({1.0f, 2.0f, 65504.0f, 0.5f});
    EXPECT_EQ(words[0], 0x40003C00u);
    EXPECT_EQ(words[1], 0x38007BFFu);
    EXPECT_EQ(unpackLeafRadiance(words[0], words[1]), glm::vec4(1.0f, 2.0f, 65504.0f, 0.5f));
}

}  // namespace
}  // namespace svogi
