#include "core/scene/texture_sampling.hpp"

#include "core/io/image.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace svogi {

namespace {

// Texel indices are kept within 2^40 of zero (uv beyond that has no texel precision left, and
// the wrapped index stays the same for repeat and mirror by periodicity when sizes are powers
// of two; clamp is unaffected).
long long texelIndex(double x) {
    const double limited = std::clamp(x, -1099511627776.0, 1099511627776.0);
    return static_cast<long long>(std::floor(limited));
}

}  // namespace

int wrapTexelIndex(long long i, int size, TextureWrap wrap) {
    const long long n = std::max(size, 1);
    switch (wrap) {
        case TextureWrap::ClampToEdge:
            return static_cast<int>(std::clamp<long long>(i, 0, n - 1));
        case TextureWrap::MirroredRepeat: {
            const long long p = ((i % (2 * n)) + 2 * n) % (2 * n);
            return static_cast<int>(p < n ? p : 2 * n - 1 - p);
        }
        case TextureWrap::Repeat:
            break;
    }
    return static_cast<int>(((i % n) + n) % n);
}

glm::dvec4 fetchTexel(const Texture& texture, long long x, long long y, TextureWrap wrapS,
                      TextureWrap wrapT, TexelEncoding encoding) {
    const int tx = wrapTexelIndex(x, texture.width, wrapS);
    const int ty = wrapTexelIndex(y, texture.height, wrapT);
    const std::size_t at = (static_cast<std::size_t>(ty) * static_cast<std::size_t>(texture.width) +
                            static_cast<std::size_t>(tx)) *
                           4;
    glm::dvec4 texel;
    for (int c = 0; c < 4; ++c) {
        const float v =
            static_cast<float>(texture.rgba8[at + static_cast<std::size_t>(c)]) / 255.0f;
        texel[c] = encoding == TexelEncoding::Srgb && c < 3 ? static_cast<double>(srgbToLinear(v))
                                                            : static_cast<double>(v);
    }
    return texel;
}

glm::dvec4 sampleTextureAt(const Texture& texture, const TextureRef& ref, glm::dvec2 st,
                           TextureFilter filter, TexelEncoding encoding) {
    const int w = texture.width, h = texture.height;
    if (w <= 0 || h <= 0 ||
        texture.rgba8.size() < static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4)
        return glm::dvec4(1.0);
    const auto fetch = [&](long long x, long long y) {
        return fetchTexel(texture, x, y, ref.wrapS, ref.wrapT, encoding);
    };
    if (filter == TextureFilter::Nearest)
        return fetch(texelIndex(st.x * w), texelIndex(st.y * h));
    const double x = st.x * w - 0.5, y = st.y * h - 0.5;
    const long long x0 = texelIndex(x), y0 = texelIndex(y);
    const double fx = x - static_cast<double>(x0), fy = y - static_cast<double>(y0);
    return (1.0 - fy) * ((1.0 - fx) * fetch(x0, y0) + fx * fetch(x0 + 1, y0)) +
           fy * ((1.0 - fx) * fetch(x0, y0 + 1) + fx * fetch(x0 + 1, y0 + 1));
}

glm::dvec4 sampleTextureRef(const Texture& texture, const TextureRef& ref, glm::dvec2 uv,
                            TexelEncoding encoding) {
    const glm::dvec2 st(ref.transformUv(glm::vec2(uv)));
    return sampleTextureAt(texture, ref, st, ref.magFilter, encoding);
}

}  // namespace svogi
