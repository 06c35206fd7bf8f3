// core/scene/texture_sampling.hpp against hand-worked values: GL's wrap of texel indices, nearest
// and bilinear filtering, sRGB decoding for colour only, texCoord and KHR_texture_transform.
#include "core/scene/texture_sampling.hpp"

#include "core/io/image.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace svogi {
namespace {

// 4 x 1 texels with R = 0, 85, 170, 255 (G = B = R, alpha 255).
Texture ramp() {
    Texture t;
    t.width = 4;
    t.height = 1;
    t.rgba8.assign(16, 255);
    for (std::size_t x = 0; x < 4; ++x)
        for (std::size_t c = 0; c < 3; ++c)
            t.rgba8[4 * x + c] = static_cast<std::uint8_t>(85 * x);
    return t;
}

TEST(TextureSampling, WrapsTexelIndicesAsGlDoes) {
    // Repeat: i mod n.
    EXPECT_EQ(wrapTexelIndex(-1, 4, TextureWrap::Repeat), 3);
    EXPECT_EQ(wrapTexelIndex(-4, 4, TextureWrap::Repeat), 0);
    EXPECT_EQ(wrapTexelIndex(9, 4, TextureWrap::Repeat), 1);
    // Clamp to edge.
    EXPECT_EQ(wrapTexelIndex(-7, 4, TextureWrap::ClampToEdge), 0);
    EXPECT_EQ(wrapTexelIndex(11, 4, TextureWrap::ClampToEdge), 3);
    // Mirrored repeat: ... 1 0 | 0 1 2 3 | 3 2 1 0 | 0 1 ...
    const int expected[] = {1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1};
    for (int i = -2; i < 10; ++i)
        EXPECT_EQ(wrapTexelIndex(i, 4, TextureWrap::MirroredRepeat), expected[i + 2]) << i;
}

TEST(TextureSampling, NearestAndBilinearWithEachWrap) {
    const Texture t = ramp();
    TextureRef ref;
    ref.texture = 0;
    const auto red = [&](double s, TextureFilter f) {
        return sampleTextureAt(t, ref, {s, 0.5}, f, TexelEncoding::Linear).r;
    };
    // Texel centres are (i + 1/2) / 4.
    EXPECT_NEAR(red(0.375, TextureFilter::Nearest), 1.0 / 3.0, 1e-7);
    EXPECT_NEAR(red(0.5, TextureFilter::Linear), 0.5, 1e-7);  // between texels 1 and 2
    // s = 0: halfway between texel -1 and texel 0.
    ref.wrapS = TextureWrap::Repeat;
    EXPECT_NEAR(red(0.0, TextureFilter::Linear), 0.5, 1e-7);  // (1 + 0) / 2
    ref.wrapS = TextureWrap::ClampToEdge;
    EXPECT_NEAR(red(0.0, TextureFilter::Linear), 0.0, 1e-7);
    EXPECT_NEAR(red(-3.0, TextureFilter::Nearest), 0.0, 1e-7);
    EXPECT_NEAR(red(7.0, TextureFilter::Linear), 1.0, 1e-7);
    ref.wrapS = TextureWrap::MirroredRepeat;
    EXPECT_NEAR(red(0.0, TextureFilter::Linear), 0.0, 1e-7);           // texel -1 mirrors to 0
    EXPECT_NEAR(red(1.125, TextureFilter::Nearest), 1.0, 1e-7);        // texel 4 mirrors to 3
    EXPECT_NEAR(red(1.625, TextureFilter::Nearest), 1.0 / 3.0, 1e-7);  // texel 6 -> 1
    EXPECT_NEAR(red(2.125, TextureFilter::Nearest), 0.0, 1e-7);        // texel 8 -> 0
}

TEST(TextureSampling, DecodesSrgbForColourOnlyAndNeverAlpha) {
    Texture t;
    t.width = 1;
    t.height = 1;
    t.rgba8 = {128, 64, 255, 128};
    TextureRef ref;
    ref.texture = 0;
    const glm::dvec4 colour = sampleTextureRef(t, ref, {0.5, 0.5}, TexelEncoding::Srgb);
    const glm::dvec4 data = sampleTextureRef(t, ref, {0.5, 0.5}, TexelEncoding::Linear);
    EXPECT_NEAR(colour.r, srgbToLinear(128.0f / 255.0f), 1e-7);
    EXPECT_NEAR(colour.r, 0.2158605, 1e-5);
    EXPECT_NEAR(data.r, 128.0 / 255.0, 1e-7);
    EXPECT_NEAR(colour.a, 128.0 / 255.0, 1e-7);
    EXPECT_NEAR(data.a, 128.0 / 255.0, 1e-7);
}

TEST(TextureSampling, AppliesTheTextureTransformBeforeWrapping) {
    const Texture t = ramp();
    TextureRef ref;
    ref.texture = 0;
    ref.magFilter = TextureFilter::Nearest;
    ref.offset = glm::vec2(0.5f, 0.0f);
    // uv 0.125 -> st 0.625: texel 2.
    EXPECT_NEAR(sampleTextureRef(t, ref, {0.125, 0.5}, TexelEncoding::Linear).r, 2.0 / 3.0, 1e-7);
    ref.offset = glm::vec2(0.0f);
    ref.scale = glm::vec2(2.0f, 1.0f);
    // uv 0.3 -> st 0.6: texel 2 (repeat: uv 0.8 -> 1.6 -> texel 6 mod 4 = 2).
    EXPECT_NEAR(sampleTextureRef(t, ref, {0.3, 0.5}, TexelEncoding::Linear).r, 2.0 / 3.0, 1e-7);
    EXPECT_NEAR(sampleTextureRef(t, ref, {0.8, 0.5}, TexelEncoding::Linear).r, 2.0 / 3.0, 1e-7);
    // A quarter turn (counter-clockwise in the image, as glTF viewers turn: scene.cpp) maps
    // uv (0, 0.875) to st (0.875, 0): texel 3.
    ref.scale = glm::vec2(1.0f);
    ref.rotation = static_cast<float>(M_PI / 2.0);
    const glm::vec2 st = ref.transformUv({0.0f, 0.875f});
    EXPECT_NEAR(st.x, 0.875f, 1e-6f);
    EXPECT_NEAR(st.y, 0.0f, 1e-6f);
    EXPECT_NEAR(sampleTextureRef(t, ref, {0.0, 0.875}, TexelEncoding::Linear).r, 1.0, 1e-7);
}

TEST(TextureSampling, AnEmptyTextureReadsWhite) {
    Texture t;
    TextureRef ref;
    EXPECT_EQ(sampleTextureRef(t, ref, {0.3, 0.2}, TexelEncoding::Srgb), glm::dvec4(1.0));
}

}  // namespace
}  // namespace svogi
