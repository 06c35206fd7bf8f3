#include "core/reference/volume_filter.hpp"

#include "core/error.hpp"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace svogi {

namespace {

std::size_t cube(int n) {
    const auto s = static_cast<std::size_t>(n);
    return s * s * s;
}

}  // namespace

glm::vec4 isotropicParent(const std::array<glm::vec4, 8>& children) {
    glm::vec4 sum(0.0f);
    for (int axis = 0; axis < 3; ++axis) {
        const int u = axis == 0 ? 1 : 0;
        const int v = axis == 2 ? 1 : 2;
        for (int dv = 0; dv < 2; ++dv)
            for (int du = 0; du < 2; ++du) {
                const int lower = (du << u) | (dv << v);
                const glm::vec4 c0 = children[static_cast<std::size_t>(lower)];
                const glm::vec4 c1 = children[static_cast<std::size_t>(lower | (1 << axis))];
                sum += c0 + (1.0f - c0.a) * c1;
                sum += c1 + (1.0f - c1.a) * c0;
            }
    }
    return sum * (1.0f / 24.0f);
}

std::vector<glm::vec4> downsampleVolume(const std::vector<glm::vec4>& level, int n) {
    SVOGI_CHECK(n >= 2 && std::has_single_bit(static_cast<unsigned>(n)),
                "downsampleVolume: resolution {} is not a power of two >= 2", n);
    SVOGI_CHECK(level.size() == cube(n), "downsampleVolume: {} texels given for a {}^3 level",
                level.size(), n);
    const int m = n / 2;
    const auto index = [](int i, int j, int k, int size) {
        return static_cast<std::size_t>(i) +
               static_cast<std::size_t>(size) *
                   (static_cast<std::size_t>(j) +
                    static_cast<std::size_t>(size) * static_cast<std::size_t>(k));
    };
    std::vector<glm::vec4> parent(cube(m));
    for (int k = 0; k < m; ++k)
        for (int j = 0; j < m; ++j)
            for (int i = 0; i < m; ++i) {
                std::array<glm::vec4, 8> children;
                for (int c = 0; c < 8; ++c)
                    children[static_cast<std::size_t>(c)] =
                        level[index(2 * i + (c & 1), 2 * j + ((c >> 1) & 1), 2 * k + (c >> 2), n)];
                parent[index(i, j, k, m)] = isotropicParent(children);
            }
    return parent;
}

std::vector<glm::vec4> downsampleDirectional(const std::vector<glm::vec4>& level, int n,
                                             VolumeDirection direction) {
    SVOGI_CHECK(n >= 2 && std::has_single_bit(static_cast<unsigned>(n)),
                "downsampleDirectional: resolution {} is not a power of two >= 2", n);
    SVOGI_CHECK(level.size() == cube(n), "downsampleDirectional: {} texels given for a {}^3 level",
                level.size(), n);
    const int d = static_cast<int>(direction);
    const int axis = d / 2;
    // A ray travelling along +axis meets the child at offset 0 first; along -axis, offset 1.
    const int front = d % 2 == 0 ? 0 : 1;
    // The two other axes, lower first: the columns are summed with the lower one fastest.
    const int u = axis == 0 ? 1 : 0;
    const int v = axis == 2 ? 1 : 2;
    const int m = n / 2;
    const auto index = [](glm::ivec3 p, int size) {
        return static_cast<std::size_t>(p.x) +
               static_cast<std::size_t>(size) *
                   (static_cast<std::size_t>(p.y) +
                    static_cast<std::size_t>(size) * static_cast<std::size_t>(p.z));
    };
    std::vector<glm::vec4> parent(cube(m));
    for (int k = 0; k < m; ++k)
        for (int j = 0; j < m; ++j)
            for (int i = 0; i < m; ++i) {
                const glm::ivec3 base(2 * i, 2 * j, 2 * k);
                glm::vec4 sum(0.0f);
                for (int dv = 0; dv < 2; ++dv)
                    for (int du = 0; du < 2; ++du) {
                        glm::ivec3 p = base;
                        p[u] += du;
                        p[v] += dv;
                        glm::ivec3 q = p;
                        p[axis] += front;
                        q[axis] += 1 - front;
                        const glm::vec4 f = level[index(p, n)];
                        const glm::vec4 b = level[index(q, n)];
                        sum += f + (1.0f - f.a) * b;
                    }
                parent[index(glm::ivec3(i, j, k), m)] = sum * 0.25f;
            }
    return parent;
}

float facingWeight(const glm::vec3& n, const glm::vec3& direction) {
    if (glm::dot(n, n) < 0.25f)
        return 1.0f;
    return std::clamp(1.0f - 2.0f * glm::dot(n, direction), 0.0f, 1.0f);
}

std::vector<glm::vec4> downsampleDirectionalFacing(const std::vector<glm::vec4>& level,
                                                   const std::vector<glm::vec3>& normals, int n,
                                                   VolumeDirection direction) {
    SVOGI_CHECK(normals.size() == level.size(),
                "downsampleDirectionalFacing: {} normals for {} texels", normals.size(),
                level.size());
    glm::vec3 d(0.0f);
    const int axis = static_cast<int>(direction) / 2;
    d[axis] = static_cast<int>(direction) % 2 == 0 ? 1.0f : -1.0f;
    std::vector<glm::vec4> seen(level.size());
    for (std::size_t i = 0; i < level.size(); ++i)
        seen[i] = glm::vec4(glm::vec3(level[i]) * facingWeight(normals[i], d), level[i].a);
    return downsampleDirectional(seen, n, direction);
}

std::vector<std::vector<glm::vec4>> buildMipChain(const std::vector<glm::vec4>& level0, int n) {
    std::vector<std::vector<glm::vec4>> chain{level0};
    for (int size = n; size > 1; size /= 2)
        chain.push_back(downsampleVolume(chain.back(), size));
    return chain;
}

float roundToHalf(float x) {
    if (!std::isfinite(x))
        return x;
    const float a = std::fabs(x);
    constexpr float kMaxHalf = 65504.0f;
    // Values at or beyond the midpoint between the largest half and 2^16 round to infinity.
    if (a >= 65520.0f)
        return std::copysign(std::numeric_limits<float>::infinity(), x);
    if (a == 0.0f)
        return x;
    // Spacing of halves around a: 2^(e - 10) for normal halves (e = floor(log2 a) >= -14),
    // 2^-24 for subnormals. Scaling by the spacing makes the rounding an integer rounding, and
    // std::nearbyint rounds ties to even in the default rounding mode.
    int e = std::ilogb(a);
    if (e < -14)
        e = -14;
    const float spacing = std::ldexp(1.0f, e - 10);
    const float rounded = std::nearbyint(a / spacing) * spacing;
    return std::copysign(std::fmin(rounded, kMaxHalf), x);
}

float halfRoundingError(float x) {
    const float a = std::fabs(x);
    if (!std::isfinite(a))
        return std::numeric_limits<float>::infinity();
    int e = a > 0.0f ? std::ilogb(a) : -14;
    if (e < -14)
        e = -14;
    return std::ldexp(1.0f, e - 11);
}

}  // namespace svogi
