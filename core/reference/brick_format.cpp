#include "core/reference/brick_format.hpp"

#include "core/error.hpp"
#include "core/reference/volume_filter.hpp"

#include <algorithm>
#include <cmath>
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
    return format == BrickFormat::Compact ? 4 + 1 : 8;
}

std::array<float, 2> unsignedFloatBracket(float x, int mantissaBits) {
    constexpr int kBias = 15;
    constexpr int kMinExponent = 1 - kBias;  // of the normal values; subnormals share its spacing
    const double largest = std::ldexp(2.0 - std::ldexp(1.0, -mantissaBits), 30 - kBias);
    if (x >= largest)
        return {float(largest),
                x == largest ? float(largest) : std::numeric_limits<float>::infinity()};
    const int e = x > 0.0f ? std::max(std::ilogb(x), kMinExponent) : kMinExponent;
    const double spacing = std::ldexp(1.0, e - mantissaBits);
    const double lo = std::floor(double(x) / spacing) * spacing;
    const double hi = lo == double(x) ? lo : lo + spacing;
    return {float(lo), float(hi)};
}

std::array<float, 2> formatBracket(BrickFormat format, int channel, float x) {
    if (format == BrickFormat::Rgba16f) {
        // Around x within half a spacing of binary16 either side: the nearest and its neighbour.
        const float nearest = roundToHalf(x);
        if (nearest == x)
            return {x, x};
        const float step = 2.0f * halfRoundingError(x);
        return nearest < x ? std::array<float, 2>{nearest, roundToHalf(nearest + step)}
                           : std::array<float, 2>{roundToHalf(nearest - step), nearest};
    }
    if (channel == 3) {
        const float v = std::min(std::max(x, 0.0f), 1.0f) * 255.0f;
        return {std::floor(v) / 255.0f, std::ceil(v) / 255.0f};
    }
    return unsignedFloatBracket(x, channel == 2 ? 5 : 6);
}

bool storedInFormatBracket(BrickFormat format, int channel, float x, float stored) {
    const std::array<float, 2> around = formatBracket(format, channel, x);
    if (format == BrickFormat::Compact && channel == 3) {
        const auto code = [](float v) { return std::lround(double(v) * 255.0); };
        const double exact = double(code(stored)) / 255.0;
        return std::abs(double(stored) - exact) <= 1e-6 &&
               (code(stored) == code(around[0]) || code(stored) == code(around[1]));
    }
    return stored == around[0] || stored == around[1];
}

}  // namespace svogi
