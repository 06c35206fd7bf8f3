#pragma once
// The texel formats of the octree's brick pools (gpu/octree/brick_pool.hpp; docs/octree.md,
// "Brick formats") and what storing a value in each does, on the CPU, for the tests that compare
// the GPU's bricks with the CPU references in the same format:
//   rgba16f: one RGBA16F texture, 8 bytes a texel (premultiplied radiance and opacity as IEEE
//            binary16). GL leaves the rounding of a float stored into binary16 to the
//            implementation (llvmpipe truncates), so the bound stated here is the bracket: the
//            stored value is one of the two binary16 values around the exact one.
//   compact: the premultiplied radiance as RGB9_E5 (three 9-bit mantissas and one shared 5-bit
//            exponent, GL 4.6 section 8.5.2) and the opacity as a 16-bit code beside it
//            (R16, steps of 1/65535), 6 bytes a texel. The shaders encode both themselves
//            (shaders/include/brick_format.glsl, through integer views of the textures), to the
//            nearest representable value (floor(x + 0.5), GL's rule), by the same float operations
//            as encodeCompactTexel here: the stored texel is exactly encodeCompactTexel's, on any
//            GL implementation. Sampled together: trilinear filtering is linear, so filtering
//            the two textures apart equals filtering one RGBA texture of the same values.
// No GL.

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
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

/// The largest value RGB9_E5 holds: 511/512 * 2^16.
inline constexpr float kRgb9e5Max = 65408.0f;
/// RGB9_E5 of rgb (each channel clamped to [0, kRgb9e5Max], NaN to 0), to nearest (ties up):
/// red in bits 0..8, green 9..17, blue 18..26, the shared exponent 27..31.
std::uint32_t packRgb9e5(const glm::vec3& rgb);
/// The value an RGB9_E5 texel holds (exact in float).
glm::vec3 unpackRgb9e5(std::uint32_t bits);
/// The 16-bit code of an opacity: floor(clamp(a, 0, 1) * 65535 + 0.5), the product rounded to
/// float first.
std::uint16_t packOpacity16(float opacity);
/// The texel the compact format stores for premultiplied (rgb, opacity): unpack of the packs.
glm::vec4 encodeCompactTexel(const glm::vec4& value);

/// The two binary16 values around x (x finite): lo <= x <= hi, equal when x is one.
std::array<float, 2> halfBracket(float x);

/// Whether `stored` (a texel as the GPU returns it in float) is what `format` may store for the
/// exact value `exact`: compact, encodeCompactTexel(exact) with the opacity compared by its
/// 16-bit code (the normalised-to-float conversion need not give the float nearest
/// code / 65535: llvmpipe's is an ulp off); rgba16f, per channel one of halfBracket(exact).
bool storedInFormat(BrickFormat format, const glm::vec4& exact, const glm::vec4& stored);

}  // namespace svogi
