// The brick formats' rounding brackets (core/reference/brick_format.hpp) against the formats'
// representable values enumerated from their bit layouts: for any x the bracket is the pair of
// neighbouring representable values around it.
#include "core/reference/brick_format.hpp"
#include "core/error.hpp"
#include "core/reference/packed_attributes.hpp"

#include <gtest/gtest.h>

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

/// Every finite value of an unsigned float with 5 exponent bits and `mantissaBits` mantissa
/// bits, decoded from its bits (GL's 11- and 10-bit floats: exponent 0 subnormal, 31 inf/NaN).
std::vector<double> unsignedFloatValues(int mantissaBits) {
    std::vector<double> values;
    const int m = 1 << mantissaBits;
    for (int e = 0; e < 31; ++e)
        for (int f = 0; f < m; ++f)
            values.push_back(e == 0 ? std::ldexp(double(f) / m, -14)
                                    : std::ldexp(1.0 + double(f) / m, e - 15));
    return values;
}

/// Every finite non-negative binary16 value.
std::vector<double> halfValues() {
    std::vector<double> values;
    for (std::uint32_t bits = 0; bits < 0x7C00u; ++bits)
        values.push_back(halfBitsToFloat(static_cast<std::uint16_t>(bits)));
    return values;
}

/// The representable neighbours of x in a sorted list.
std::array<double, 2> neighbours(const std::vector<double>& values, double x) {
    const auto hi = std::lower_bound(values.begin(), values.end(), x);
    if (*hi == x)
        return {x, x};
    return {*(hi - 1), *hi};
}

std::vector<float> testValues(double largest, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> logUniform(-20.0, std::log2(largest) - 1e-3);
    std::vector<float> xs = {0.0f, 1.0f, 0.5f, 1e-7f, 3.0f, 6.1e-5f};
    for (int i = 0; i < 20000; ++i)
        xs.push_back(static_cast<float>(std::exp2(logUniform(rng))));
    return xs;
}

void expectBracketsAreTheNeighbours(BrickFormat format, int channel,
                                    const std::vector<double>& values) {
    std::size_t errors = 0;
    for (const float x : testValues(values.back(), unsigned(7 + channel))) {
        const std::array<float, 2> around = formatBracket(format, channel, x);
        const std::array<double, 2> expected = neighbours(values, double(x));
        if ((double(around[0]) != expected[0] || double(around[1]) != expected[1]) && ++errors <= 3)
            ADD_FAILURE() << brickFormatName(format) << " channel " << channel << " x " << x << ": "
                          << around[0] << ", " << around[1] << " vs " << expected[0] << ", "
                          << expected[1];
    }
    EXPECT_EQ(errors, 0u);
}

TEST(BrickFormat, CompactRadianceBracketsAreTheNeighbouringUnsignedFloats) {
    const std::vector<double> eleven = unsignedFloatValues(6);
    const std::vector<double> ten = unsignedFloatValues(5);
    EXPECT_EQ(eleven.back(), 65024.0);  // GL's largest 11-bit float
    EXPECT_EQ(ten.back(), 64512.0);     // and 10-bit float
    expectBracketsAreTheNeighbours(BrickFormat::Compact, 0, eleven);
    expectBracketsAreTheNeighbours(BrickFormat::Compact, 1, eleven);
    expectBracketsAreTheNeighbours(BrickFormat::Compact, 2, ten);
    // Above the largest value: the largest and infinity.
    const std::array<float, 2> over = formatBracket(BrickFormat::Compact, 0, 1e6f);
    EXPECT_EQ(over[0], 65024.0f);
    EXPECT_EQ(over[1], std::numeric_limits<float>::infinity());
}

TEST(BrickFormat, Rgba16fBracketsAreTheNeighbouringHalves) {
    const std::vector<double> halves = halfValues();
    for (int channel = 0; channel < 4; ++channel)
        expectBracketsAreTheNeighbours(BrickFormat::Rgba16f, channel, halves);
}

TEST(BrickFormat, CompactOpacityIsInStepsOf255th) {
    for (int code = 0; code <= 255; ++code) {
        const float exact = float(code) / 255.0f;
        const std::array<float, 2> at = formatBracket(BrickFormat::Compact, 3, exact);
        EXPECT_EQ(std::lround(at[0] * 255.0f), code);
        EXPECT_EQ(std::lround(at[1] * 255.0f), code);
    }
    const std::array<float, 2> between = formatBracket(BrickFormat::Compact, 3, 0.41666667f);
    EXPECT_EQ(std::lround(between[0] * 255.0f), 106);
    EXPECT_EQ(std::lround(between[1] * 255.0f), 107);
    // A stored value is matched by its code: a conversion an ulp from code / 255 still holds.
    EXPECT_TRUE(storedInFormatBracket(BrickFormat::Compact, 3, 0.41666667f,
                                      std::nextafter(106.0f / 255.0f, 1.0f)));
    EXPECT_FALSE(storedInFormatBracket(BrickFormat::Compact, 3, 0.41666667f, 105.0f / 255.0f));
    EXPECT_FALSE(storedInFormatBracket(BrickFormat::Compact, 3, 0.41666667f, 0.4165f));
    // Radiance channels compare exactly.
    EXPECT_TRUE(storedInFormatBracket(BrickFormat::Compact, 0, 1.0f, 1.0f));
    EXPECT_FALSE(storedInFormatBracket(BrickFormat::Compact, 0, 1.0f, std::nextafter(1.0f, 2.0f)));
}

TEST(BrickFormat, NamesRoundTripAndAnUnknownOneIsNamedInTheError) {
    for (const BrickFormat f : {BrickFormat::Rgba16f, BrickFormat::Compact})
        EXPECT_EQ(parseBrickFormat(brickFormatName(f), "x"), f);
    EXPECT_EQ(brickTexelBytes(BrickFormat::Rgba16f), 8u);
    EXPECT_EQ(brickTexelBytes(BrickFormat::Compact), 5u);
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
