#include "core/reference/packed_attributes.hpp"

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

glm::vec3 unpackLeafEmission(std::uint32_t rg, std::uint32_t b) {
    return {halfBitsToFloat(static_cast<std::uint16_t>(rg & 0xFFFFu)),
            halfBitsToFloat(static_cast<std::uint16_t>(rg >> 16)),
            halfBitsToFloat(static_cast<std::uint16_t>(b & 0xFFFFu))};
}

}  // namespace svogi
