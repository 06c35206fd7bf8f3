// RAII GL objects: round trips through buffers, textures and framebuffers, ownership on move,
// and the GPU memory totals.
#include "gpu/platform/gl_objects.hpp"
#include "core/error.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <vector>

namespace svogi {
namespace {

std::vector<std::uint32_t> pattern(std::size_t n, std::uint32_t seed) {
    std::vector<std::uint32_t> values(n);
    std::uint32_t x = seed;
    for (auto& v : values) {
        x = x * 1664525u + 1013904223u;  // Numerical Recipes LCG: distinct, non-trivial words.
        v = x;
    }
    return values;
}

TEST(GlBuffer, UploadDownloadRoundTrip) {
    const std::vector<std::uint32_t> values = pattern(1000, 7);
    GlBuffer buffer(GlBufferDesc{"test round trip", values.size() * 4});
    buffer.uploadValues(std::span<const std::uint32_t>(values));
    EXPECT_EQ(buffer.downloadValues<std::uint32_t>(), values);
    // A partial write lands where asked and leaves the rest alone.
    const std::vector<std::uint32_t> patch = {1u, 2u, 3u};
    buffer.uploadValues(std::span<const std::uint32_t>(patch), 10);
    const auto after = buffer.downloadValues<std::uint32_t>(9, 5);
    EXPECT_EQ(after, (std::vector<std::uint32_t>{values[9], 1u, 2u, 3u, values[13]}));
}

TEST(GlBuffer, InitialDataAndFill) {
    const std::vector<float> values = {1.5f, -2.0f, 3.25f, 1e-7f};
    GlBuffer buffer = GlBuffer::fromValues("test initial", std::span<const float>(values));
    EXPECT_EQ(buffer.size(), 16u);
    EXPECT_EQ(buffer.downloadValues<float>(), values);
    buffer.fillUint32(0xA5A5A5A5u);
    EXPECT_EQ(buffer.downloadValues<std::uint32_t>(), std::vector<std::uint32_t>(4, 0xA5A5A5A5u));
    buffer.clearToZero();
    EXPECT_EQ(buffer.downloadValues<std::uint32_t>(), std::vector<std::uint32_t>(4, 0u));
}

TEST(GlBuffer, RejectsMisuseWithoutGlErrors) {
    GlBuffer fixed(GlBufferDesc{"test immutable", 16, 0});
    const std::array<std::byte, 4> bytes{};
    EXPECT_THROW(fixed.upload(bytes), Error);  // No GL_DYNAMIC_STORAGE_BIT.
    GlBuffer buffer(GlBufferDesc{"test small", 16});
    const std::array<std::byte, 32> tooMany{};
    EXPECT_THROW(buffer.upload(tooMany), Error);
    EXPECT_THROW(buffer.download(8, 16), Error);
    EXPECT_THROW(GlBuffer(GlBufferDesc{"test empty", 0}), Error);
}

TEST(GlBuffer, MoveTransfersOwnership) {
    GlBuffer a(GlBufferDesc{"test move", 64});
    const GLuint id = a.id();
    ASSERT_NE(id, 0u);
    GlBuffer b(std::move(a));
    EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): the point of the test.
    EXPECT_EQ(a.size(), 0u);
    EXPECT_EQ(b.id(), id);
    EXPECT_EQ(b.size(), 64u);
    EXPECT_TRUE(glIsBuffer(b.id()));
    GlBuffer c;
    c = std::move(b);
    EXPECT_EQ(b.id(), 0u);  // NOLINT(bugprone-use-after-move)
    EXPECT_EQ(c.id(), id);
    EXPECT_TRUE(glIsBuffer(c.id()));
    { GlBuffer d = std::move(c); }
    EXPECT_FALSE(glIsBuffer(id));  // Deleted with its last owner.
}

TEST(GlBuffer, MemoryTotalsFollowLifetime) {
    const GpuMemoryTotals before = gpuMemoryTotals();
    {
        GlBuffer buffer(GlBufferDesc{"test memory", 4096});
        GlBuffer moved = std::move(buffer);
        const GpuMemoryTotals during = gpuMemoryTotals();
        EXPECT_EQ(during.bufferBytes, before.bufferBytes + 4096);
        EXPECT_EQ(during.buffers, before.buffers + 1);
    }
    const GpuMemoryTotals after = gpuMemoryTotals();
    EXPECT_EQ(after.bufferBytes, before.bufferBytes);
    EXPECT_EQ(after.buffers, before.buffers);
}

// A texture the device refuses (llvmpipe: "texture too large", GL_OUT_OF_MEMORY) is an error
// naming it, not an empty texture that samples as 0 (Sponza's 4 GB brick pools at 2048^3).
TEST(GlTexture, StorageTheDeviceRefusesIsAnErrorNamingTheTexture) {
    GLint max3d = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
    try {
        // 64 GiB at 2048^3, more than any device of today allocates.
        GlTexture texture(
            GlTextureDesc{"test pool", GL_TEXTURE_3D, GL_RGBA16F, max3d, max3d, max3d});
        ADD_FAILURE() << "a " << max3d << "^3 RGBA16F texture was allocated";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("texture 'test pool': the device could not allocate"),
                  std::string::npos)
            << what;
    }
    test::forgetGlErrors();  // the GL_OUT_OF_MEMORY it reported
    const GpuMemoryTotals totals = gpuMemoryTotals();
    GlTexture small(GlTextureDesc{"test small", GL_TEXTURE_3D, GL_RGBA16F, 4, 4, 4});
    EXPECT_EQ(gpuMemoryTotals().textureBytes, totals.textureBytes + 4 * 4 * 4 * 8);
}

TEST(GlTexture, RoundTrip3dAllLevels) {
    // Odd sizes so that rows are not multiples of 4 bytes and levels round down.
    GlTexture texture(GlTextureDesc{"test 3D", GL_TEXTURE_3D, GL_RGBA8, 7, 5, 3, 0});
    ASSERT_EQ(texture.levels(), 3);  // 7x5x3, 3x2x1, 1x1x1.
    EXPECT_EQ(texture.levelSize(1), glm::ivec3(3, 2, 1));
    EXPECT_EQ(texture.bytes(), (7u * 5 * 3 + 3 * 2 * 1 + 1) * 4);
    for (int level = 0; level < texture.levels(); ++level) {
        const glm::ivec3 size = texture.levelSize(level);
        const auto n = std::size_t(size.x * size.y * size.z);
        const std::vector<std::uint32_t> texels = pattern(n, 100u + std::uint32_t(level));
        texture.uploadValues(std::span<const std::uint32_t>(texels), GL_RGBA, GL_UNSIGNED_BYTE,
                             level);
        EXPECT_EQ(texture.downloadValues<std::uint32_t>(GL_RGBA, GL_UNSIGNED_BYTE, level), texels)
            << "level " << level;
    }
}

TEST(GlTexture, RoundTrip3dFloatRegion) {
    GlTexture texture(GlTextureDesc{"test 3D float", GL_TEXTURE_3D, GL_R32F, 4, 4, 4});
    std::vector<float> zeros(64, 0.0f);
    texture.uploadValues(std::span<const float>(zeros), GL_RED, GL_FLOAT);
    const std::vector<float> box = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f, 8.0f};
    texture.uploadRegion(std::as_bytes(std::span(box)), GL_RED, GL_FLOAT, 0, {1, 2, 2}, {2, 2, 2});
    const std::vector<float> all = texture.downloadValues<float>(GL_RED, GL_FLOAT);
    std::vector<float> expected = zeros;
    int i = 0;
    for (int z = 2; z < 4; ++z) {
        for (int y = 2; y < 4; ++y) {
            for (int x = 1; x < 3; ++x) {
                expected[std::size_t(x + 4 * (y + 4 * z))] = box[std::size_t(i++)];
            }
        }
    }
    EXPECT_EQ(all, expected);
    EXPECT_THROW(texture.uploadRegion(std::as_bytes(std::span(box)), GL_RED, GL_FLOAT, 0, {3, 3, 3},
                                      {2, 2, 2}),
                 Error);  // Overruns the level: caught before GL sees it.
}

TEST(GlTexture, CubeMapAndArrayLayers) {
    GlTexture cube(GlTextureDesc{"test cube", GL_TEXTURE_CUBE_MAP, GL_R32UI, 2, 2});
    EXPECT_EQ(cube.levelSize(0), glm::ivec3(2, 2, 6));
    const std::vector<std::uint32_t> faces = pattern(24, 5);
    cube.uploadValues(std::span<const std::uint32_t>(faces), GL_RED_INTEGER, GL_UNSIGNED_INT);
    EXPECT_EQ(cube.downloadValues<std::uint32_t>(GL_RED_INTEGER, GL_UNSIGNED_INT), faces);

    GlTexture array(GlTextureDesc{"test array", GL_TEXTURE_2D_ARRAY, GL_RG16F, 8, 4, 3, 0});
    EXPECT_EQ(array.levels(), 4);
    EXPECT_EQ(array.levelSize(3), glm::ivec3(1, 1, 3));  // Layers do not shrink.
}

TEST(GlTexture, MoveTransfersOwnershipAndBytes) {
    const GpuMemoryTotals before = gpuMemoryTotals();
    GlTexture a(GlTextureDesc{"test texture move", GL_TEXTURE_2D, GL_RGBA16F, 16, 16});
    const GLuint id = a.id();
    GlTexture b = std::move(a);
    EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move)
    EXPECT_EQ(a.bytes(), 0u);
    EXPECT_EQ(b.id(), id);
    EXPECT_TRUE(glIsTexture(b.id()));
    EXPECT_EQ(gpuMemoryTotals().textureBytes, before.textureBytes + 16 * 16 * 8);
}

TEST(GlFramebuffer, ClearAndReadBack) {
    GlTexture color(GlTextureDesc{"test colour", GL_TEXTURE_2D, GL_RGBA32F, 5, 3});
    GlTexture depth(GlTextureDesc{"test depth", GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, 5, 3});
    GlFramebuffer framebuffer(GlFramebufferDesc{"test framebuffer"});
    framebuffer.attachColor(0, color);
    framebuffer.attachDepth(depth);
    framebuffer.checkComplete();
    const glm::vec4 clear(0.25f, -1.5f, 1024.0f, 0.125f);
    framebuffer.clearColor(0, clear);
    framebuffer.clearDepth(0.75f);

    const auto pixels = framebuffer.readPixels(0, 0, 0, 5, 3, GL_RGBA, GL_FLOAT);
    ASSERT_EQ(pixels.size(), 5u * 3 * 16);
    std::vector<glm::vec4> read(15);
    std::memcpy(read.data(), pixels.data(), pixels.size());
    for (const glm::vec4& p : read) {
        EXPECT_EQ(p, clear);
    }
    // The same through the texture, and the depth attachment.
    EXPECT_EQ(color.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT), read);
    EXPECT_EQ(depth.downloadValues<float>(GL_DEPTH_COMPONENT, GL_FLOAT),
              std::vector<float>(15, 0.75f));
}

TEST(GlFramebuffer, IncompleteThrowsNamingIt) {
    GlFramebuffer framebuffer(GlFramebufferDesc{"test incomplete"});
    try {
        framebuffer.checkComplete();
        FAIL() << "a framebuffer without attachments was complete";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("test incomplete"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("MISSING_ATTACHMENT"), std::string::npos) << e.what();
    }
}

TEST(GlObjects, LabelsAreApplied) {
    GlBuffer buffer(GlBufferDesc{"labelled buffer", 4});
    char label[64] = {};
    GLsizei length = 0;
    glGetObjectLabel(GL_BUFFER, buffer.id(), sizeof(label), &length, label);
    EXPECT_STREQ(label, "labelled buffer");
    GlQuery query(GlQueryDesc{"labelled query", GL_TIME_ELAPSED});
    glGetObjectLabel(GL_QUERY, query.id(), sizeof(label), &length, label);
    EXPECT_STREQ(label, "labelled query");
    GlSampler sampler(GlSamplerDesc{"labelled sampler"});
    glGetObjectLabel(GL_SAMPLER, sampler.id(), sizeof(label), &length, label);
    EXPECT_STREQ(label, "labelled sampler");
}

TEST(GlObjects, FormatTables) {
    EXPECT_EQ(texelBytes(GL_RGBA8), 4u);
    EXPECT_EQ(texelBytes(GL_RGBA16F), 8u);
    EXPECT_EQ(texelBytes(GL_R32UI), 4u);
    EXPECT_EQ(pixelBytes(GL_RGBA, GL_FLOAT), 16u);
    EXPECT_EQ(pixelBytes(GL_RGB, GL_UNSIGNED_INT_10F_11F_11F_REV), 4u);
    EXPECT_THROW(texelBytes(GL_COMPRESSED_RGBA_S3TC_DXT5_EXT), Error);
}

}  // namespace
}  // namespace svogi
