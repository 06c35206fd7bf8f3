#pragma once
// The octree's packed leaf attributes on the CPU (the GPU side is
// shaders/include/packed_attributes.glsl, the same arithmetic), for tests and read-backs:
//   normal: 10-10-10-2, x, y, z as round((n + 1) * 511) (0..1022: the fragments' own
//           quantisation, exact for 0 and +-1) in bits 0..29, bit 30 "occupied", bit 31 "has a
//           direction";
//   emission: RGB as IEEE fp16 halves in two words (r | g << 16, b);
//   radiance (the leaves' injected light, the filter's input): premultiplied RGBA as fp16
//   halves in two words (r | g << 16, b | a << 16), SVOGI_LEAF_RADIANCE_BYTES.
// Quantisation bound of the normal: each component within 1/1022 of the unit normal before the
// renormalisation, so the decoded direction is within about 1.7e-3 (sqrt(3) / 1022).
// No GL.

#include <glm/glm.hpp>

#include <array>
#include <cstdint>

namespace svogi {

std::uint32_t packLeafNormal(const glm::vec4& normal);
/// Unit normal (0 without a direction), w = 1 when occupied.
glm::vec4 unpackLeafNormal(std::uint32_t word);

/// An IEEE binary16 value as float (exact).
float halfBitsToFloat(std::uint16_t bits);
/// x rounded to the nearest binary16, ties to even (roundToHalf), as its bits.
std::uint16_t floatToHalfBits(float x);
/// The two emission words as RGB.
glm::vec3 unpackLeafEmission(std::uint32_t rg, std::uint32_t b);
/// Radiance as its two words, each channel rounded to the nearest half (floatToHalfBits).
std::array<std::uint32_t, 2> packLeafRadiance(const glm::vec4& radiance);
/// The two radiance words as premultiplied RGBA (exact).
glm::vec4 unpackLeafRadiance(std::uint32_t rg, std::uint32_t ba);

}  // namespace svogi
