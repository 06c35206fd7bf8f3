#pragma once
// The texel formats of the octree's brick pools (gpu/octree/brick_pool.hpp; docs/octree.md,
// "Brick formats") and what storing a value in each does, on the CPU, for the tests that compare
// the GPU's bricks with the CPU references in the same format:
//   rgba16f: one RGBA16F texture, 8 bytes a texel (premultiplied radiance and opacity as IEEE
//            binary16);
//   compact: premultiplied radiance in an R11F_G11F_B10F texture (unsigned floats with a 5-bit
//            exponent and 6, 6 and 5 mantissa bits, no sign: radiance is never negative) and the
//            opacity in an R8 texture beside it (unsigned normalised, steps of 1/255), 5 bytes a
//            texel. Sampled together: trilinear filtering is linear, so filtering the two
//            textures apart equals filtering one RGBA texture of the same values.
// The GL specification leaves the rounding of a float stored into an unsigned 10- or 11-bit
// float to the implementation (to nearest or toward zero), and of a normalised value it asks
// for the nearest within one step; so the rounding bound stated here is the bracket: a stored
// value is one of the two representable values around the exact one (formatBracket).
// No GL.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace svogi {

enum class BrickFormat { Rgba16f, Compact };

/// "rgba16f" or "compact".
const char* brickFormatName(BrickFormat format);
/// Parses a name of brickFormatName; `what` names the input in the error (svogi::Error).
BrickFormat parseBrickFormat(std::string_view text, const std::string& what);
/// Bytes of one brick texel, over all of the format's textures.
std::size_t brickTexelBytes(BrickFormat format);

/// The two values of channel `channel` (0..3: r, g, b, opacity) of `format` around x (x >= 0,
/// finite): lo <= x <= hi, both representable, equal when x is. A value the format cannot hold
/// (above its largest) gives {largest, infinity}.
std::array<float, 2> formatBracket(BrickFormat format, int channel, float x);

/// Whether `stored` (a texel's channel as the GPU returns it in float) is one of
/// formatBracket(format, channel, x). The opacity of the compact format is compared by its 8-bit
/// code: the unsigned-normalised conversion to float need not be the float nearest code / 255
/// (llvmpipe's is off by an ulp).
bool storedInFormatBracket(BrickFormat format, int channel, float x, float stored);

/// An unsigned float with 5 exponent bits (bias 15) and `mantissaBits` mantissa bits, as GL's
/// R11F_G11F_B10F stores it (6 for red and green, 5 for blue): the representable values around
/// x >= 0, as formatBracket.
std::array<float, 2> unsignedFloatBracket(float x, int mantissaBits);

}  // namespace svogi
