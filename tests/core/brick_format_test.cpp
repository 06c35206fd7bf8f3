// The brick formats' CPU encoders (core/reference/brick_format.hpp) against independent
// references: RGB9_E5 against a search over its shared exponents, the opacity codes against
// round(a 65535), the binary16 bracket against the halves enumerated from their bits.
#include "core/reference/brick_format.hpp"
#include "core/error.hpp"
#include "core/reference/packed_attributes.hpp"

#include <gtest/gtest.h>
#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace svogi {
namespace {

/// An independent RGB9_E5 encoder: the value nearest rgb (each channel clamped to [0, 65408])
/// among all 2^32 codes' values, searched per shared exponent: for each exponent e the channels
/// round to the nearest multiple of 2^(e - 24) within 0..511 (half up), and of the exponents
/// whose mantissas fit the smallest that holds the largest channel within half a step wins,
/// which is GL 4.6 section 8.5.2's choice.
glm::vec3 nearestRgb9e5(const glm::vec3& rgb) {
    glm::vec3 c = glm::clamp(rgb, glm::vec3(0.0f), glm::vec3(kRgb9e5Max));
    const float maxc = std::max(c.r, std::max(c.g, c.b));
    for (int e = 0; e < 32; ++e) {
        const double step = std::ldexp(1.0, e - 24);
        if (std::floor(double(maxc) / step + 0.5) > 511.0)
            continue;  // the largest channel does not fit below this exponent
        glm::vec3 out;
        for (int k = 0; k < 3; ++k)
            out[k] = float(std::floor(double(c[k]) / step + 0.5) * step);
        return out;
    }
    return glm::vec3(-1.0f);
}

std::vector<glm::vec3> testColours(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> logUniform(-24.0, 16.0);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<glm::vec3> colours = {glm::vec3(0.0f),
                                      glm::vec3(1.0f),
                                      glm::vec3(0.5f, 0.25f, 2.0f),
                                      glm::vec3(65408.0f),
                                      glm::vec3(1e6f, 0.0f, 1.0f),
                                      glm::vec3(511.75f / 512.0f),
                                      glm::vec3(3e-7f, 0.0f, 1e-9f)};
    for (int i = 0; i < 20000; ++i) {
        const float scale = static_cast<float>(std::exp2(logUniform(rng)));
        colours.emplace_back(unit(rng) * scale, unit(rng) * scale, unit(rng) * scale);
    }
    return colours;
}

TEST(BrickFormat, Rgb9e5IsTheNearestSharedExponentValue) {
    std::size_t errors = 0;
    for (const glm::vec3& c : testColours(7)) {
        const std::uint32_t bits = packRgb9e5(c);
        const glm::vec3 got = unpackRgb9e5(bits);
        const glm::vec3 expected = nearestRgb9e5(c);
        if (got != expected && ++errors <= 3)
            ADD_FAILURE() << c.r << " " << c.g << " " << c.b << ": " << got.r << " " << got.g << " "
                          << got.b << " vs " << expected.r << " " << expected.g << " "
                          << expected.b;
        // Every channel within half a step of the shared exponent (of the clamped value).
        const double step = std::ldexp(1.0, int(bits >> 27) - 24);
        for (int k = 0; k < 3; ++k)
            EXPECT_LE(std::abs(double(got[k]) - std::min(double(c[k]), 65408.0)), 0.5 * step);
        EXPECT_EQ(packRgb9e5(got), bits);  // representable values are fixed points
    }
    EXPECT_EQ(errors, 0u);
    EXPECT_EQ(unpackRgb9e5(packRgb9e5(glm::vec3(1e6f))), glm::vec3(65408.0f));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(unpackRgb9e5(packRgb9e5(glm::vec3(nan, -1.0f, 2.0f))), glm::vec3(0.0f, 0.0f, 2.0f));
}

TEST(BrickFormat, OpacityCodesAreTheNearestStepsOf65535th) {
    for (int code = 0; code <= 65535; ++code)
        EXPECT_EQ(packOpacity16(float(code) / 65535.0f), code);
    EXPECT_EQ(packOpacity16(0.41666667f), 27306);  // 27306.25
    EXPECT_EQ(packOpacity16(27306.6f / 65535.0f), 27307);
    EXPECT_EQ(packOpacity16(-0.5f), 0);
    EXPECT_EQ(packOpacity16(7.0f), 65535);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < 10000; ++i) {
        const float a = unit(rng);
        EXPECT_LE(std::abs(double(packOpacity16(a)) - double(a) * 65535.0), 0.5 + 1e-2) << a;
    }
}

TEST(BrickFormat, StoredTexelsAreCheckedExactlyForCompactAndWithinTheHalfBracketForRgba16f) {
    const glm::vec4 exact(0.3f, 1.7f, 0.01f, 0.41666667f);
    const glm::vec4 compact = encodeCompactTexel(exact);
    EXPECT_TRUE(storedInFormat(BrickFormat::Compact, exact, compact));
    // The opacity by its code: a conversion an ulp from code / 65535 still holds.
    glm::vec4 nearby = compact;
    nearby.a = std::nextafter(compact.a, 1.0f);
    EXPECT_TRUE(storedInFormat(BrickFormat::Compact, exact, nearby));
    nearby.a = 27307.0f / 65535.0f;
    EXPECT_FALSE(storedInFormat(BrickFormat::Compact, exact, nearby));
    nearby = compact;
    nearby.g = std::nextafter(compact.g, 2.0f);
    EXPECT_FALSE(storedInFormat(BrickFormat::Compact, exact, nearby));
    // rgba16f: either binary16 neighbour, nothing else.
    const std::array<float, 2> around = halfBracket(exact.r);
    EXPECT_LT(around[0], exact.r);
    EXPECT_GT(around[1], exact.r);
    EXPECT_TRUE(storedInFormat(BrickFormat::Rgba16f, exact,
                               glm::vec4(around[0], halfBracket(exact.g)[1],
                                         halfBracket(exact.b)[0], halfBracket(exact.a)[1])));
    EXPECT_FALSE(storedInFormat(BrickFormat::Rgba16f, exact, exact));
}

TEST(BrickFormat, HalfBracketsAreTheNeighbouringHalves) {
    std::vector<double> halves;
    for (std::uint32_t bits = 0; bits < 0x7C00u; ++bits)
        halves.push_back(halfBitsToFloat(static_cast<std::uint16_t>(bits)));
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> logUniform(-26.0, 15.9);
    std::size_t errors = 0;
    for (int i = 0; i < 20000; ++i) {
        const float x = static_cast<float>(std::exp2(logUniform(rng)));
        const std::array<float, 2> got = halfBracket(x);
        const auto hi = std::lower_bound(halves.begin(), halves.end(), double(x));
        const double lo = *hi == double(x) ? *hi : *(hi - 1);
        if ((double(got[0]) != lo || double(got[1]) != *hi) && ++errors <= 3)
            ADD_FAILURE() << x << ": " << got[0] << ", " << got[1] << " vs " << lo << ", " << *hi;
    }
    EXPECT_EQ(errors, 0u);
}

TEST(BrickFormat, NamesRoundTripAndAnUnknownOneIsNamedInTheError) {
    for (const BrickFormat f : {BrickFormat::Rgba16f, BrickFormat::Compact})
        EXPECT_EQ(parseBrickFormat(brickFormatName(f), "x"), f);
    EXPECT_EQ(brickTexelBytes(BrickFormat::Rgba16f), 8u);
    EXPECT_EQ(brickTexelBytes(BrickFormat::Compact), 6u);
    try {
        parseBrickFormat("rgb9e5", "--brick-format rgb9e5");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("--brick-format rgb9e5"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("unknown brick format"), std::string::npos);
    }
}

}  // namespace
}  // namespace svogi
