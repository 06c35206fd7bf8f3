#include "core/reference/packed_attributes.hpp"
#include "core/reference/volume_filter.hpp"

#include <cmath>
#include <cstring>

namespace svogi {

std::uint32_t packLeafNormal(const glm::vec4& normal) {
    const glm::vec3 n(normal);
    std::uint32_t word = 0;
    if (glm::dot(n, n) > 0.0f) {
        for (int a = 0; a < 3; ++a) {
            const float q = (std::fmin(std::fmax(n[a], -1.0f), 1.0f) + 1.0f) * 511.0f;
            word |= static_cast<std::uint32_t>(std::nearbyint(q)) << (10 * a);
        }
        word |= 1u << 31;
    }
    if (normal.w > 0.0f)
        word |= 1u << 30;
    return word;
}

glm::vec4 unpackLeafNormal(std::uint32_t word) {
    const float occupied = (word & (1u << 30)) != 0 ? 1.0f : 0.0f;
    if ((word & (1u << 31)) == 0)
        return {0.0f, 0.0f, 0.0f, occupied};
    glm::vec3 n;
    for (int a = 0; a < 3; ++a)
        n[a] = static_cast<float>((word >> (10 * a)) & 1023u) / 511.0f - 1.0f;
    const float length2 = glm::dot(n, n);
    return {length2 > 0.0f ? n / std::sqrt(length2) : glm::vec3(0.0f), occupied};
}

float halfBitsToFloat(std::uint16_t h) {
    const std::uint32_t sign = std::uint32_t(h >> 15) << 31;
    const std::uint32_t exponent = (h >> 10) & 31u, mantissa = h & 1023u;
    if (exponent == 0)
        return (sign ? -1.0f : 1.0f) * std::ldexp(static_cast<float>(mantissa), -24);
    const std::uint32_t bits =
        sign | ((exponent == 31 ? 255u : exponent + 112u) << 23) | (mantissa << 13);
    float value;
    std::memcpy(&value, &bits, 4);
    return value;
}

std::uint16_t floatToHalfBits(float x) {
    const float r = roundToHalf(x);
    const std::uint16_t sign = std::signbit(r) ? 0x8000u : 0u;
    const float a = std::fabs(r);
    if (std::isnan(a))
        return 0x7E00u;
    if (std::isinf(a))
        return static_cast<std::uint16_t>(sign | 0x7C00u);
    if (a < std::ldexp(1.0f, -14))  // subnormal (or 0): a multiple of 2^-24, exactly
        return static_cast<std::uint16_t>(sign | static_cast<std::uint32_t>(std::ldexp(a, 24)));
    const int e = std::ilogb(a);  // -14..15
    const auto mantissa = static_cast<std::uint32_t>(std::ldexp(a, 10 - e)) - 1024u;
    return static_cast<std::uint16_t>(sign | (std::uint32_t(e + 15) << 10) | mantissa);
}

std::array<std::uint32_t, 2> packLeafRadiance(const glm::vec4& radiance) {
    return {std::uint32_t(floatToHalfBits(radiance.r)) |
                (std::uint32_t(floatToHalfBits(radiance.g)) << 16),
            std::uint32_t(floatToHalfBits(radiance.b)) |
                (std::uint32_t(floatToHalfBits(radiance.a)) << 16)};
}

glm::vec4 unpackLeafRadiance(std::uint32_t rg, std::uint32_t ba) {
    return {halfBitsToFloat(static_cast<std::uint16_t>(rg & 0xFFFFu)),
            halfBitsToFloat(static_cast<std::uint16_t>(rg >> 16)),
            halfBitsToFloat(static_cast<std::uint16_t>(ba & 0xFFFFu)),
            halfBitsToFloat(static_cast<std::uint16_t>(ba >> 16))};
}

glm::vec3 unpackLeafEmission(std::uint32_t rg, std::uint32_t b) {
    return {halfBitsToFloat(static_cast<std::uint16_t>(rg & 0xFFFFu)),
            halfBitsToFloat(static_cast<std::uint16_t>(rg >> 16)),
            halfBitsToFloat(static_cast<std::uint16_t>(b & 0xFFFFu))};
}

}  // namespace svogi
