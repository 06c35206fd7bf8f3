#include "core/reference/brick_format.hpp"

#include "core/error.hpp"
#include "core/reference/volume_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace svogi {

const char* brickFormatName(BrickFormat format) {
    return format == BrickFormat::Compact ? "compact" : "rgba16f";
}

BrickFormat parseBrickFormat(std::string_view text, const std::string& what) {
    if (text == "rgba16f")
        return BrickFormat::Rgba16f;
    if (text == "compact")
        return BrickFormat::Compact;
    throw Error(fmt::format("{}: unknown brick format (expected rgba16f or compact)", what));
}

std::size_t brickTexelBytes(BrickFormat format) {
    return format == BrickFormat::Compact ? 4 + 2 : 8;
}

namespace {

// floor(log2(x)) of a float x > 0 from its bits (the shader's bitfieldExtract), -127 for 0 and
// the subnormals (both fall below the -16 that RGB9_E5's exponent is clamped to).
int floatExponent(float x) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    return static_cast<int>((bits >> 23) & 0xFFu) - 127;
}

float clampChannel(float c) {
    return c > 0.0f ? std::min(c, kRgb9e5Max) : 0.0f;
}

}  // namespace

std::uint32_t packRgb9e5(const glm::vec3& rgb) {
    // GL 4.6 section 8.5.2, N = 9 mantissa bits, B = 15, in float as the shader computes it
    // (brick_format.glsl): every product with a power of two is exact, so the only rounding is
    // the floor(x + 0.5)'s.
    const glm::vec3 c(clampChannel(rgb.r), clampChannel(rgb.g), clampChannel(rgb.b));
    const float maxc = std::max(c.r, std::max(c.g, c.b));
    int exponent = std::max(-16, floatExponent(maxc)) + 16;
    const auto mantissa = [&](float v) {
        const float scaled = std::ldexp(v, 24 - exponent);  // v / 2^(exponent - B - N)
        return static_cast<std::uint32_t>(std::floor(scaled + 0.5f));
    };
    if (mantissa(maxc) == 512u)
        ++exponent;
    return mantissa(c.r) | (mantissa(c.g) << 9) | (mantissa(c.b) << 18) |
           (static_cast<std::uint32_t>(exponent) << 27);
}

glm::vec3 unpackRgb9e5(std::uint32_t bits) {
    const int exponent = static_cast<int>(bits >> 27) - 24;
    return {std::ldexp(float(bits & 511u), exponent),
            std::ldexp(float((bits >> 9) & 511u), exponent),
            std::ldexp(float((bits >> 18) & 511u), exponent)};
}

std::uint16_t packOpacity16(float opacity) {
    const float a = opacity > 0.0f ? std::min(opacity, 1.0f) : 0.0f;
    const float scaled = a * 65535.0f;
    // The shader's float sum scaled + 0.5 is exact for scaled <= 65535, so the double one equals
    // it.
    return static_cast<std::uint16_t>(std::floor(double(scaled) + 0.5));
}

glm::vec4 encodeCompactTexel(const glm::vec4& value) {
    return {unpackRgb9e5(packRgb9e5(glm::vec3(value))), float(packOpacity16(value.a)) / 65535.0f};
}

std::array<float, 2> halfBracket(float x) {
    // Around x within half a spacing of binary16 either side: the nearest and its neighbour.
    const float nearest = roundToHalf(x);
    if (nearest == x)
        return {x, x};
    const float step = 2.0f * halfRoundingError(x);
    return nearest < x ? std::array<float, 2>{nearest, roundToHalf(nearest + step)}
                       : std::array<float, 2>{roundToHalf(nearest - step), nearest};
}

bool storedInFormat(BrickFormat format, const glm::vec4& exact, const glm::vec4& stored) {
    if (format == BrickFormat::Compact) {
        const glm::vec4 expected = encodeCompactTexel(exact);
        const long code = std::lround(double(stored.a) * 65535.0);
        return glm::vec3(stored) == glm::vec3(expected) &&
               std::abs(double(stored.a) - double(code) / 65535.0) <= 1e-6 &&
               code == long(packOpacity16(exact.a));
    }
    for (int k = 0; k < 4; ++k) {
        const std::array<float, 2> around = halfBracket(exact[k]);
        if (stored[k] != around[0] && stored[k] != around[1])
            return false;
    }
    return true;
}

}  // namespace svogi
