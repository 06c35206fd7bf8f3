// Radiance mip filter: every level the GPU writes, isotropic or directional, equals the CPU
// filter (core/reference/volume_filter.hpp) of the level below as the GPU stored it, within fp16
// rounding.
#include "gpu/dense/mip_filter.hpp"
#include "core/error.hpp"
#include "core/reference/volume_filter.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace svogi {
namespace {

constexpr std::size_t kBudget = std::size_t(1) << 30;

/// Premultiplied radiance: about a third of the voxels empty, the rest with opacity in
/// (0, 1] (a quarter of them opaque) and HDR colour up to 8; every value an fp16 value, so that
/// the upload stores it exactly.
std::vector<glm::vec4> randomPremultiplied(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<glm::vec4> v(static_cast<std::size_t>(n) * static_cast<std::size_t>(n) *
                             static_cast<std::size_t>(n));
    for (glm::vec4& texel : v) {
        const float kind = u(rng);
        if (kind < 0.35f) {
            texel = glm::vec4(0.0f);
            continue;
        }
        const float a = kind < 0.5f ? 1.0f : std::max(u(rng), 1e-3f);
        const glm::vec3 colour = glm::vec3(u(rng), u(rng), u(rng)) * 8.0f;
        texel = glm::vec4(colour * a, a);
        for (int c = 0; c < 4; ++c)
            texel[c] = roundToHalf(texel[c]);
    }
    return v;
}

/// Per channel |gpu - cpu| against the tolerance below: the number of values out of it and the
/// largest error in fp16 ulps of the expected value.
struct Comparison {
    int failures = 0;
    double worstUlps = 0.0;
};

Comparison compareLevel(const std::vector<glm::vec4>& gpu, const std::vector<glm::vec4>& cpu) {
    Comparison c;
    for (std::size_t i = 0; i < gpu.size(); ++i)
        for (int ch = 0; ch < 4; ++ch) {
            const float expected = cpu[i][ch];
            const float error = std::fabs(gpu[i][ch] - expected);
            // Tolerance: one fp16 ulp, relative 2^-10 (round-to-nearest errs by half of it; Mesa
            // 22's llvmpipe truncates, erring by up to a whole one: about half of its texels are
            // not the nearest half), plus 2^-20 relative for a compiler that reorders the fp32
            // sum, plus one subnormal step.
            const float tolerance =
                (std::ldexp(1.0f, -10) + std::ldexp(1.0f, -20)) * std::fabs(expected) +
                std::ldexp(1.0f, -24);
            if (error > tolerance)
                ++c.failures;
            c.worstUlps = std::max(
                c.worstUlps, static_cast<double>(error) / (2.0 * halfRoundingError(expected)));
        }
    return c;
}

void checkChainMatchesCpu(int n, unsigned seed) {
    const VoxelGridMap grid(glm::dvec3(0.0), 1.0, n);
    DenseVolume volume = DenseVolume::allocate(grid, false, kBudget);
    const std::vector<glm::vec4> level0 = randomPremultiplied(n, seed);
    volume.radiance.uploadValues(std::span<const glm::vec4>(level0), GL_RGBA, GL_FLOAT, 0);
    GpuTimer timer;
    MipFilterStage(MipFilterOptions{}).run(volume, &timer);
    ASSERT_EQ(volume.levels(), static_cast<int>(std::log2(n)) + 1);

    std::vector<glm::vec4> below = volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);
    ASSERT_EQ(below, level0);  // fp16 values survive the upload, and the filter keeps level 0
    for (int level = 1; level < volume.levels(); ++level) {
        const int size = n >> level;
        const std::vector<glm::vec4> gpu =
            volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, level);
        ASSERT_EQ(gpu.size(), static_cast<std::size_t>(size * size * size));
        const std::vector<glm::vec4> cpu = downsampleVolume(below, 2 * size);
        const Comparison c = compareLevel(gpu, cpu);
        EXPECT_EQ(c.failures, 0) << "level " << level << " of " << n << "^3, worst error "
                                 << c.worstUlps << " fp16 ulps";
        EXPECT_LE(c.worstUlps, 1.01) << "level " << level;
        below = gpu;
    }
    timer.collect(true);
    ASSERT_EQ(timer.results().size(), 1u);
    EXPECT_EQ(timer.results()[0].stage, "mip_filter");
}

TEST(MipFilter, EveryLevelIsTheCpuFilterOfTheLevelBelow) {
    checkChainMatchesCpu(32, 11);
}

TEST(MipFilter, SmallestVolumeHasOneFilteredLevel) {
    checkChainMatchesCpu(2, 5);
    checkChainMatchesCpu(4, 6);
}

TEST(MipFilter, CoarseLevelsKeepTheColourOfPartlyCoveredSurfaces) {
    // One opaque voxel of colour c in an otherwise empty 8^3 volume: every coarser level
    // holds colour c (rgb / a) with opacity 8^-level (the isotropic rule: the voxel is one of
    // the 8 children, in 3 column pairs, each both ways: 6/24 = 1/4 per level), so a cone sees
    // c, only fainter.
    const int n = 8;
    DenseVolume volume =
        DenseVolume::allocate(VoxelGridMap(glm::dvec3(0.0), 1.0, n), false, kBudget);
    std::vector<glm::vec4> level0(512, glm::vec4(0.0f));
    const glm::vec3 c(0.25f, 0.5f, 2.0f);
    level0[0] = glm::vec4(c, 1.0f);
    volume.radiance.uploadValues(std::span<const glm::vec4>(level0), GL_RGBA, GL_FLOAT, 0);
    MipFilterStage().run(volume);
    for (int level = 1; level < volume.levels(); ++level) {
        const glm::vec4 t = volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, level)[0];
        const float a = std::pow(0.25f, static_cast<float>(level));
        EXPECT_NEAR(t.a, a, a * 1e-3f) << "level " << level;
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_NEAR(t[ch] / t.a, c[ch], c[ch] * 2e-3f);
    }
}

TEST(MipFilter, LastLevelLeavesTheCoarserLevelsAlone) {
    const int n = 8;
    DenseVolume volume =
        DenseVolume::allocate(VoxelGridMap(glm::dvec3(0.0), 1.0, n), false, kBudget);
    const std::vector<glm::vec4> level0 = randomPremultiplied(n, 9);
    volume.radiance.uploadValues(std::span<const glm::vec4>(level0), GL_RGBA, GL_FLOAT, 0);
    MipFilterStage(MipFilterOptions{.lastLevel = 1}).run(volume);
    const auto level1 = volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 1);
    EXPECT_EQ(compareLevel(level1, downsampleVolume(level0, n)).failures, 0);
    for (int level = 2; level < volume.levels(); ++level)
        for (const glm::vec4& t :
             volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, level))
            EXPECT_EQ(t, glm::vec4(0.0f)) << "level " << level;  // as allocated
    EXPECT_EQ(MipFilterOptions{.lastLevel = 1}.toJson().at("last_level"), 1);
}

void checkDirectionalChainMatchesCpu(int n, unsigned seed) {
    const VoxelGridMap grid(glm::dvec3(0.0), 1.0, n);
    DenseVolume volume = DenseVolume::allocate(grid, false, kBudget, true);
    ASSERT_TRUE(volume.anisotropic());
    const std::vector<glm::vec4> level0 = randomPremultiplied(n, seed);
    volume.radiance.uploadValues(std::span<const glm::vec4>(level0), GL_RGBA, GL_FLOAT, 0);
    GpuTimer timer;
    MipFilterStage(MipFilterOptions{}).run(volume, &timer);
    for (std::size_t d = 0; d < volume.directional.size(); ++d) {
        const GlTexture& t = volume.directional[d];
        ASSERT_EQ(t.levels(), volume.levels() - 1);
        ASSERT_EQ(t.levelSize(0), glm::ivec3(n / 2));
        std::vector<glm::vec4> below = level0;  // directional level 1 comes from level 0
        for (int level = 0; level < t.levels(); ++level) {
            const int size = n >> (level + 1);
            const std::vector<glm::vec4> gpu =
                t.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, level);
            ASSERT_EQ(gpu.size(), static_cast<std::size_t>(size * size * size));
            const std::vector<glm::vec4> cpu =
                downsampleDirectional(below, 2 * size, static_cast<VolumeDirection>(d));
            const Comparison c = compareLevel(gpu, cpu);
            EXPECT_EQ(c.failures, 0) << t.label() << " level " << level << " of " << n
                                     << "^3, worst error " << c.worstUlps << " fp16 ulps";
            EXPECT_LE(c.worstUlps, 1.01) << t.label() << " level " << level;
            below = gpu;
        }
    }
    timer.collect(true);
    ASSERT_EQ(timer.results().size(), 2u);
    EXPECT_EQ(timer.results()[0].stage, "mip_filter");
    EXPECT_EQ(timer.results()[1].stage, "mip_filter_directional");
}

TEST(MipFilter, EveryDirectionalLevelIsTheCpuFilterOfTheLevelBelow) {
    checkDirectionalChainMatchesCpu(32, 13);
    checkDirectionalChainMatchesCpu(2, 14);
}

TEST(MipFilter, FirstDirectionalLevelSeesEachVoxelFromTheSideItsNormalShows) {
    // With the volume's normal texture the first directional level weights each finest voxel's
    // radiance by facingWeight: the CPU reference downsampleDirectionalFacing, within fp16.
    const int n = 16;
    const VoxelGridMap grid(glm::dvec3(0.0), 1.0, n);
    DenseVolume volume = DenseVolume::allocate(grid, true, kBudget, true);
    ASSERT_TRUE(volume.normal);
    const std::vector<glm::vec4> level0 = randomPremultiplied(n, 21);
    std::mt19937 rng(22);
    std::normal_distribution<float> g(0.0f, 1.0f);
    std::vector<glm::vec4> normalTexels(level0.size());
    std::vector<glm::vec3> normals(level0.size());
    for (std::size_t i = 0; i < level0.size(); ++i) {
        glm::vec3 v = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
        for (int c = 0; c < 3; ++c)
            v[c] = roundToHalf(v[c]);
        normals[i] = level0[i].a > 0.0f ? v : glm::vec3(0.0f);
        normalTexels[i] = glm::vec4(normals[i], level0[i].a > 0.0f ? 1.0f : 0.0f);
    }
    volume.radiance.uploadValues(std::span<const glm::vec4>(level0), GL_RGBA, GL_FLOAT, 0);
    volume.normal.uploadValues(std::span<const glm::vec4>(normalTexels), GL_RGBA, GL_FLOAT, 0);
    MipFilterStage().run(volume);
    for (int d = 0; d < 6; ++d) {
        const std::vector<glm::vec4> gpu =
            volume.directional[static_cast<std::size_t>(d)].downloadValues<glm::vec4>(GL_RGBA,
                                                                                      GL_FLOAT, 0);
        const std::vector<glm::vec4> cpu =
            downsampleDirectionalFacing(level0, normals, n, static_cast<VolumeDirection>(d));
        EXPECT_EQ(compareLevel(gpu, cpu).failures, 0) << "direction " << d;
        // And it is not the plain rule: some voxels are seen from behind.
        EXPECT_GT(
            compareLevel(gpu, downsampleDirectional(level0, n, static_cast<VolumeDirection>(d)))
                .failures,
            0);
    }
}

TEST(MipFilter, AThinWallStaysOpaqueForRaysCrossingItAtEveryLevel) {
    // Opaque one-voxel planes at x = 0 (red) and x = 1 (green) of an 8^3 volume: a ray along +x
    // meets red first at every level, one along -x green, both fully opaque.
    const int n = 8;
    DenseVolume volume =
        DenseVolume::allocate(VoxelGridMap(glm::dvec3(0.0), 1.0, n), false, kBudget, true);
    std::vector<glm::vec4> level0(512, glm::vec4(0.0f));
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j) {
            level0[static_cast<std::size_t>(n * (j + n * k))] = {1.0f, 0.0f, 0.0f, 1.0f};
            level0[static_cast<std::size_t>(1 + n * (j + n * k))] = {0.0f, 1.0f, 0.0f, 1.0f};
        }
    volume.radiance.uploadValues(std::span<const glm::vec4>(level0), GL_RGBA, GL_FLOAT, 0);
    MipFilterStage().run(volume);
    for (int level = 0; level < volume.directional[0].levels(); ++level) {
        const glm::vec4 px =
            volume.directional[0].downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, level)[0];
        const glm::vec4 nx =
            volume.directional[1].downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, level)[0];
        EXPECT_EQ(px, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)) << "+x, volume level " << level + 1;
        EXPECT_EQ(nx, glm::vec4(0.0f, 1.0f, 0.0f, 1.0f)) << "-x, volume level " << level + 1;
        const glm::vec4 iso =
            volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, level + 1)[0];
        // The isotropic rule keeps the wall far more opaque than the mean's 2 / 2^level: the
        // pair fills its level-1 texel (opacity 1), and above, opacity 1 along x and the
        // coverage across keep it above 1/3.
        EXPECT_GE(iso.a, 1.0f / 3.0f) << "volume level " << level + 1;
        EXPECT_GE(iso.a, 2.0f / static_cast<float>(2 << level)) << "volume level " << level + 1;
    }
}

TEST(MipFilter, IsotropicOptionLeavesTheDirectionalLevelsAlone) {
    const int n = 8;
    DenseVolume volume =
        DenseVolume::allocate(VoxelGridMap(glm::dvec3(0.0), 1.0, n), false, kBudget, true);
    const std::vector<glm::vec4> level0 = randomPremultiplied(n, 4);
    volume.radiance.uploadValues(std::span<const glm::vec4>(level0), GL_RGBA, GL_FLOAT, 0);
    GpuTimer timer;
    MipFilterStage(MipFilterOptions{.anisotropic = false}).run(volume, &timer);
    for (const GlTexture& t : volume.directional)
        for (int level = 0; level < t.levels(); ++level)
            for (const glm::vec4& texel : t.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, level))
                ASSERT_EQ(texel, glm::vec4(0.0f)) << t.label() << " level " << level;
    timer.collect(true);
    ASSERT_EQ(timer.results().size(), 1u);
    EXPECT_EQ(MipFilterOptions{}.toJson().at("anisotropic"), true);
    EXPECT_EQ(MipFilterOptions{.anisotropic = false}.toJson().at("anisotropic"), false);
}

TEST(MipFilter, DirectionalTexturesAreCountedInTheVolumeMemory) {
    for (bool anisotropic : {false, true}) {
        const DenseVolume v = DenseVolume::allocate(VoxelGridMap(glm::dvec3(0.0), 1.0, 16), true,
                                                    kBudget, anisotropic);
        EXPECT_EQ(v.anisotropic(), anisotropic);
        EXPECT_EQ(v.bytes(), denseVolumeBytes(16, true, anisotropic));
        const nlohmann::json report = v.memoryReport();
        // 6 textures of 8^3 + 4^3 + 2^3 + 1 texels of 8 bytes.
        EXPECT_EQ(report.at("directional"), anisotropic ? 6u * 585u * 8u : 0u);
        EXPECT_EQ(report.at("total"), v.bytes());
    }
}

TEST(MipFilter, RejectsTexturesItCannotFilter) {
    GlTexture rgba8(GlTextureDesc{.label = "test rgba8 volume",
                                  .target = GL_TEXTURE_3D,
                                  .format = GL_RGBA8,
                                  .width = 4,
                                  .height = 4,
                                  .depth = 4,
                                  .levels = 0});
    MipFilterStage stage;
    EXPECT_THROW(stage.run(rgba8), Error);
    GlTexture flat(GlTextureDesc{.label = "test flat volume",
                                 .target = GL_TEXTURE_3D,
                                 .format = GL_RGBA16F,
                                 .width = 4,
                                 .height = 4,
                                 .depth = 2,
                                 .levels = 0});
    EXPECT_THROW(stage.run(flat), Error);
}

}  // namespace
}  // namespace svogi
