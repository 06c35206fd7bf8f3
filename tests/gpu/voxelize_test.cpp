// The dense voxelizer against the CPU reference (core/reference/cpu_voxelizer.hpp): exact voxel
// sets for an axis-aligned quad and a tilted triangle, exact fixed-point sums and means,
// bit-identical volumes for a shuffled scene, HDR emission without overflow, alpha masks, and bad
// settings.
#include "gpu/voxelize/voxelize.hpp"
#include "tests/test_scenes.hpp"

#include "core/error.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "core/reference/packed_attributes.hpp"
#include "core/scene/cornell_box.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace svogi {
namespace {

constexpr std::size_t kBudget = std::size_t{1} << 30;

// The normal and emission textures are read back raw, for bit-exact comparison, and decoded
// with halfBitsToFloat.

// Everything the stage wrote, read back.
struct Readback {
    int n = 0;
    std::vector<std::uint8_t> albedo;     // RGBA8 per voxel
    std::vector<std::uint16_t> normal;    // RGBA16F raw per voxel
    std::vector<std::uint16_t> emission;  // RGBA16F raw per voxel; empty without emission
    std::vector<std::uint32_t> sums;      // the accumulation buffer
    std::uint32_t words = 0;

    std::size_t index(const glm::ivec3& v) const {
        return static_cast<std::size_t>(v.x) +
               static_cast<std::size_t>(n) *
                   (static_cast<std::size_t>(v.y) +
                    static_cast<std::size_t>(n) * static_cast<std::size_t>(v.z));
    }
    bool occupied(std::size_t i) const { return normal[4 * i + 3] != 0; }  // w = 1
    std::uint32_t count(std::size_t i) const { return sums[i * words]; }
    std::uint32_t word(std::size_t i, std::uint32_t w) const { return sums[i * words + w]; }
    glm::vec4 normalAt(std::size_t i) const {
        return {halfBitsToFloat(normal[4 * i]), halfBitsToFloat(normal[4 * i + 1]),
                halfBitsToFloat(normal[4 * i + 2]), halfBitsToFloat(normal[4 * i + 3])};
    }
    glm::vec3 emissionAt(std::size_t i) const {
        return {halfBitsToFloat(emission[4 * i]), halfBitsToFloat(emission[4 * i + 1]),
                halfBitsToFloat(emission[4 * i + 2])};
    }
    std::uint64_t emissionSum(std::size_t i, int c) const {
        const std::uint32_t w = VoxelizeStage::kWordEmission + 2 * static_cast<std::uint32_t>(c);
        return std::uint64_t{word(i, w)} | (std::uint64_t{word(i, w + 1)} << 32);
    }
};

Readback readBack(const VoxelizeStage& stage, const DenseVolume& volume) {
    Readback r;
    r.n = volume.resolution();
    r.albedo = volume.albedo.downloadValues<std::uint8_t>(GL_RGBA, GL_UNSIGNED_BYTE);
    r.normal = volume.normal.downloadValues<std::uint16_t>(GL_RGBA, GL_HALF_FLOAT);
    if (volume.emission)
        r.emission = volume.emission.downloadValues<std::uint16_t>(GL_RGBA, GL_HALF_FLOAT);
    r.sums = stage.accumulator().downloadValues<std::uint32_t>();
    r.words = stage.accumulatorWordsPerVoxel();
    return r;
}

using VoxelSet = std::set<std::tuple<int, int, int>>;

VoxelSet occupiedSet(const Readback& r, const VoxelGridMap& grid) {
    VoxelSet set;
    for (std::size_t i = 0; i < r.normal.size() / 4; ++i)
        if (r.occupied(i)) {
            const glm::ivec3 v = grid.voxelFromLinearIndex(i);
            set.insert({v.x, v.y, v.z});
        }
    return set;
}

VoxelSet cpuSet(const CpuVoxelization& cpu) {
    VoxelSet set;
    for (const CpuVoxel& v : cpu.voxels)
        set.insert({v.voxel.x, v.voxel.y, v.voxel.z});
    return set;
}

// "" when equal, else the voxels only one side has (at most 20 of each).
std::string setDifference(const VoxelSet& gpu, const VoxelSet& cpu) {
    std::string out;
    const auto list = [&](const VoxelSet& a, const VoxelSet& b, const char* what) {
        int shown = 0;
        for (const auto& v : a)
            if (!b.contains(v) && shown++ < 20)
                out += fmt::format("{} ({}, {}, {})\n", what, std::get<0>(v), std::get<1>(v),
                                   std::get<2>(v));
    };
    list(gpu, cpu, "GPU only");
    list(cpu, gpu, "CPU only");
    return out;
}

int subpixelBits() {
    GLint bits = 0;
    glGetIntegerv(GL_SUBPIXEL_BITS, &bits);
    return bits;
}

// The CPU reference for this device, with the margins that make exact comparison meaningful:
// no decision of the rule lies within float round-off of the other way.
CpuVoxelization reference(const Scene& scene, const VoxelGridMap& grid) {
    const CpuVoxelization cpu = voxelizeOnCpu(scene, grid, {.subpixelBits = subpixelBits()});
    EXPECT_GT(cpu.stats.minSnapMargin, 0.02) << "a vertex lies near a sub-pixel rounding tie";
    // The GPU's float depth at a pixel centre is a few ulp of N from the double one (about
    // 3e-5 voxels at N = 64); a triangle of a thousand fragments has a margin near 1e-4.
    EXPECT_GT(cpu.stats.minDepthMargin, 1e-4) << "a fragment's depth lies near a voxel face";
    EXPECT_GT(cpu.stats.minAxisMargin, 1e-3) << "a triangle is near a dominant-axis tie";
    return cpu;
}

Material colour(glm::vec4 c) {
    Material m;
    m.name = "colour";
    m.baseColorFactor = c;
    return m;
}

// One mesh per material index given: triangles (three points each), flat normals.
Mesh mesh(const std::vector<glm::vec3>& points, std::uint32_t material) {
    Mesh m;
    m.name = fmt::format("mesh{}", material);
    m.material = material;
    for (std::size_t i = 0; i < points.size(); ++i) {
        m.positions.push_back(points[i]);
        m.indices.push_back(static_cast<std::uint32_t>(i));
    }
    for (std::size_t t = 0; t + 2 < points.size(); t += 3) {
        const glm::vec3 n =
            glm::normalize(glm::cross(points[t + 1] - points[t], points[t + 2] - points[t]));
        for (int k = 0; k < 3; ++k)
            m.normals.push_back(n);
    }
    return m;
}

// Grid coordinates to world for an explicit grid over the unit cube.
std::vector<glm::vec3> toWorld(const VoxelGridMap& grid, const std::vector<glm::dvec3>& g) {
    std::vector<glm::vec3> out;
    for (const glm::dvec3& p : g)
        out.push_back(glm::vec3(grid.toWorld(p)));
    return out;
}

class Voxelize : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        test::glContext();
        s_stage = std::make_unique<VoxelizeStage>();
    }
    static void TearDownTestSuite() { s_stage.reset(); }

    struct Result {
        DenseVolume volume;
        Readback gpu;
    };
    static Result voxelize(const Scene& scene, const VoxelGridMap& grid,
                           VoxelizeStage* stage = nullptr) {
        const GpuScene gpuScene(scene);
        Result r{DenseVolume::allocate(grid, gpuScene.hasEmissiveMaterial(), kBudget), {}};
        VoxelizeStage& s = stage != nullptr ? *stage : *s_stage;
        s.run(gpuScene, r.volume);
        r.gpu = readBack(s, r.volume);
        return r;
    }

    // Exact voxel sets and counts; albedo and normal within their conversion errors.
    static void expectMatchesCpu(const Readback& gpu, const CpuVoxelization& cpu) {
        const VoxelSet gpuVoxels = occupiedSet(gpu, cpu.grid);
        ASSERT_EQ(gpuVoxels, cpuSet(cpu)) << setDifference(gpuVoxels, cpuSet(cpu));
        for (const CpuVoxel& v : cpu.voxels) {
            const std::size_t i = gpu.index(v.voxel);
            const std::string where =
                fmt::format("voxel ({}, {}, {})", v.voxel.x, v.voxel.y, v.voxel.z);
            EXPECT_EQ(gpu.count(i), v.count) << where;
            for (int c = 0; c < 4; ++c)
                EXPECT_NEAR(gpu.albedo[4 * i + static_cast<std::size_t>(c)] / 255.0, v.albedo[c],
                            1.0 / 255.0 + 1e-9)
                    << where << " channel " << c;
            const glm::vec4 n = gpu.normalAt(i);
            EXPECT_EQ(n.w, 1.0f) << where;
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(n[c], v.normal[c], 2e-3) << where << " channel " << c;
        }
    }

    static std::unique_ptr<VoxelizeStage> s_stage;
};

std::unique_ptr<VoxelizeStage> Voxelize::s_stage;

TEST_F(Voxelize, AxisAlignedQuadGivesTheCpuVoxelsAndItsColour) {
    const VoxelGridMap grid(glm::dvec3(0.0), 1.0 / 32.0, 32);
    // The quad in each axis plane in turn: x in [3.3, 27.7], y in [5.6, 21.2] at z = 13.37,
    // then rotated (x, y, z) -> (y, z, x) and again.
    for (int rotation = 0; rotation < 3; ++rotation) {
        const auto rotate = [&](glm::dvec3 p) {
            for (int r = 0; r < rotation; ++r)
                p = glm::dvec3(p.z, p.x, p.y);
            return p;
        };
        const std::vector<glm::vec3> c =
            toWorld(grid, {rotate({3.3, 5.6, 13.37}), rotate({27.7, 5.6, 13.37}),
                           rotate({27.7, 21.2, 13.37}), rotate({3.3, 21.2, 13.37})});
        Scene scene;
        scene.name = "quad";
        scene.materials.push_back(colour({0.2f, 0.4f, 0.6f, 1.0f}));
        scene.meshes.push_back(mesh({c[0], c[1], c[2], c[0], c[2], c[3]}, 0));
        const CpuVoxelization cpu = reference(scene, grid);
        EXPECT_EQ(cpu.voxels.size(), 25u * 15u);  // centres 3.5..27.5 by 6.5..20.5
        const Result r = voxelize(scene, grid);
        SCOPED_TRACE(fmt::format("rotation {}", rotation));
        expectMatchesCpu(r.gpu, cpu);
        glm::dvec3 axis(0.0);
        axis[(2 + rotation) % 3] = 1.0;
        for (const CpuVoxel& v : cpu.voxels) {
            const std::size_t i = r.gpu.index(v.voxel);
            EXPECT_EQ(r.gpu.albedo[4 * i], 51);  // 0.2, 0.4, 0.6 exactly in 1/255 units
            EXPECT_EQ(r.gpu.albedo[4 * i + 1], 102);
            EXPECT_EQ(r.gpu.albedo[4 * i + 2], 153);
            EXPECT_EQ(r.gpu.albedo[4 * i + 3], 255);
            EXPECT_EQ(glm::dvec3(glm::vec3(r.gpu.normalAt(i))), axis);
        }
    }
}

TEST_F(Voxelize, TiltedTriangleGivesExactlyTheCpuVoxels) {
    for (int n : {32, 64}) {
        SCOPED_TRACE(fmt::format("N = {}", n));
        const VoxelGridMap grid(glm::dvec3(0.0), 1.0 / n, n);
        Scene scene;
        scene.name = "tilted";
        scene.materials.push_back(colour({0.9f, 0.5f, 0.1f, 1.0f}));
        scene.meshes.push_back(
            mesh({{0.13f, 0.21f, 0.37f}, {0.91f, 0.33f, 0.52f}, {0.42f, 0.87f, 0.18f}}, 0));
        const CpuVoxelization cpu = reference(scene, grid);
        EXPECT_EQ(cpu.stats.edgeTies, 0u);
        ASSERT_GT(cpu.voxels.size(), 100u);
        const Result r = voxelize(scene, grid);
        expectMatchesCpu(r.gpu, cpu);
    }
}

// The scene with its meshes, triangles and each triangle's vertices permuted, every triangle
// with vertices of its own.
Scene shuffled(const Scene& scene, std::uint32_t seed) {
    std::mt19937 random(seed);
    Scene out = scene;
    out.meshes.clear();
    for (const Mesh& m : scene.meshes) {
        std::vector<std::size_t> order(m.triangleCount());
        std::iota(order.begin(), order.end(), 0);
        std::shuffle(order.begin(), order.end(), random);
        Mesh s;
        s.name = m.name;
        s.material = m.material;
        for (std::size_t t : order) {
            const auto rotation = static_cast<std::size_t>(random() % 3);
            for (std::size_t k = 0; k < 3; ++k) {
                const std::uint32_t v = m.indices[3 * t + (k + rotation) % 3];
                s.indices.push_back(static_cast<std::uint32_t>(s.positions.size()));
                s.positions.push_back(m.positions[v]);
                if (!m.normals.empty())
                    s.normals.push_back(m.normals[v]);
                if (!m.uvs.empty())
                    s.uvs.push_back(m.uvs[v]);
            }
        }
        out.meshes.push_back(std::move(s));
    }
    std::shuffle(out.meshes.begin(), out.meshes.end(), random);
    return out;
}

TEST_F(Voxelize, ShuffledCornellBoxGivesBitIdenticalVolumes) {
    const Scene box = test::cornellBoxWithVoxelEmission();
    const VoxelGridMap grid = VoxelGridMap::around(box.bounds(), 64);
    const Result a = voxelize(box, grid);
    const Result b = voxelize(shuffled(box, 12345), grid);
    ASSERT_FALSE(a.gpu.emission.empty());
    std::size_t occupied = 0, emissive = 0;
    for (std::size_t i = 0; i < a.gpu.normal.size() / 4; ++i) {
        occupied += a.gpu.occupied(i) ? 1 : 0;
        emissive += a.gpu.emissionAt(i).x > 0.0f ? 1 : 0;
    }
    EXPECT_GT(occupied, 10000u);
    EXPECT_GT(emissive, 50u);
    // Compared as whole arrays (EXPECT_EQ would print megabytes); the first difference named.
    const auto firstDifference = [](const auto& x, const auto& y) {
        const auto d = std::mismatch(x.begin(), x.end(), y.begin(), y.end());
        return d.first == x.end() ? std::string("none")
                                  : fmt::format("at element {}", d.first - x.begin());
    };
    EXPECT_TRUE(a.gpu.albedo == b.gpu.albedo) << firstDifference(a.gpu.albedo, b.gpu.albedo);
    EXPECT_TRUE(a.gpu.normal == b.gpu.normal) << firstDifference(a.gpu.normal, b.gpu.normal);
    EXPECT_TRUE(a.gpu.emission == b.gpu.emission)
        << firstDifference(a.gpu.emission, b.gpu.emission);
    EXPECT_TRUE(a.gpu.sums == b.gpu.sums) << firstDifference(a.gpu.sums, b.gpu.sums);
}

// Slabs (gpu/voxelize/voxelize.hpp): the accumulation buffer holding D z-slices at a time gives the
// same volume, bit for bit, as the whole grid in one buffer (D = N, the only layout before
// slabs), in both coverage modes, with emission, at 64^3 and 128^3.
TEST_F(Voxelize, SlabsGiveBitIdenticalVolumes) {
    Scene box = test::cornellBoxWithVoxelEmission();
    const auto firstDifference = [](const auto& x, const auto& y) {
        const auto d = std::mismatch(x.begin(), x.end(), y.begin(), y.end());
        return d.first == x.end() ? std::string("none")
                                  : fmt::format("at element {}", d.first - x.begin());
    };
    for (const VoxelizeMode mode : {VoxelizeMode::Thin, VoxelizeMode::Conservative})
        for (const auto& [n, depth] : {std::pair{64, 8}, std::pair{128, 32}}) {
            SCOPED_TRACE(fmt::format("{} at {}^3, slabs of {}", voxelizeModeName(mode), n, depth));
            const VoxelGridMap grid = VoxelGridMap::around(box.bounds(), n);
            VoxelizeStage whole(VoxelizeOptions{.mode = mode, .slabDepth = n});
            VoxelizeStage slabs(VoxelizeOptions{.mode = mode, .slabDepth = depth});
            const Result a = voxelize(box, grid, &whole);
            const Result b = voxelize(box, grid, &slabs);
            EXPECT_EQ(slabs.accumulatorBytesFor(n, true),
                      whole.accumulatorBytesFor(n, true) / static_cast<std::size_t>(n / depth));
            std::size_t occupied = 0;
            for (std::size_t i = 0; i < a.gpu.normal.size() / 4; ++i)
                occupied += a.gpu.occupied(i) ? 1 : 0;
            EXPECT_GT(occupied, static_cast<std::size_t>(n * n));
            EXPECT_TRUE(a.gpu.albedo == b.gpu.albedo)
                << firstDifference(a.gpu.albedo, b.gpu.albedo);
            EXPECT_TRUE(a.gpu.normal == b.gpu.normal)
                << firstDifference(a.gpu.normal, b.gpu.normal);
            ASSERT_FALSE(a.gpu.emission.empty());
            EXPECT_TRUE(a.gpu.emission == b.gpu.emission)
                << firstDifference(a.gpu.emission, b.gpu.emission);
        }
}

TEST_F(Voxelize, ShuffledSmoothTexturedSoupGivesBitIdenticalVolumes) {
    // Interpolated attributes (random vertex normals, uvs into a texture, blended alpha) on
    // random triangles: rotating a triangle's vertices must not change its fragments either.
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.05f, 0.95f), signedUnit(-1.0f, 1.0f);
    Scene scene;
    scene.name = "soup";
    Texture texture;
    texture.width = texture.height = 8;
    for (int i = 0; i < 8 * 8 * 4; ++i)
        texture.rgba8.push_back(static_cast<std::uint8_t>(random() % 256));
    scene.textures.push_back(texture);
    Material m = colour({0.9f, 0.8f, 0.7f, 0.6f});
    m.baseColorTexture.texture = 0;
    m.alphaMode = AlphaMode::Blend;
    scene.materials.push_back(m);
    Mesh soup;
    soup.name = "soup";
    for (int v = 0; v < 3 * 300; ++v) {
        soup.positions.push_back({unit(random), unit(random), unit(random)});
        soup.normals.push_back(
            glm::normalize(glm::vec3(signedUnit(random), signedUnit(random), signedUnit(random)) +
                           glm::vec3(0.0f, 0.0f, 0.01f)));
        soup.uvs.push_back({unit(random) * 3.0f, unit(random) * 3.0f});
        soup.indices.push_back(static_cast<std::uint32_t>(v));
    }
    scene.meshes.push_back(soup);
    const VoxelGridMap grid(glm::dvec3(0.0), 1.0 / 32.0, 32);
    const Result a = voxelize(scene, grid);
    const Result b = voxelize(shuffled(scene, 99), grid);
    EXPECT_GT(occupiedSet(a.gpu, grid).size(), 2000u);
    EXPECT_TRUE(a.gpu.albedo == b.gpu.albedo);
    EXPECT_TRUE(a.gpu.normal == b.gpu.normal);
    EXPECT_TRUE(a.gpu.sums == b.gpu.sums);
}

TEST_F(Voxelize, CornellBoxAgreesWithTheCpu) {
    // A whole scene, with near-ties the tests above avoid (walls on voxel faces, block faces
    // at any angle): on llvmpipe the sets and counts agree exactly (also at 16, 32 and 128);
    // another rasterizer may decide a few ties in float differently, hence the small allowance.
    const Scene box = test::cornellBoxWithVoxelEmission();
    const VoxelGridMap grid = VoxelGridMap::around(box.bounds(), 64);
    const Result r = voxelize(box, grid);
    const CpuVoxelization cpu = voxelizeOnCpu(box, grid, {.subpixelBits = subpixelBits()});
    const VoxelSet gpuVoxels = occupiedSet(r.gpu, grid), cpuVoxels = cpuSet(cpu);
    std::size_t differing = 0;
    for (const auto& v : gpuVoxels)
        differing += cpuVoxels.contains(v) ? 0 : 1;
    for (const auto& v : cpuVoxels)
        differing += gpuVoxels.contains(v) ? 0 : 1;
    EXPECT_LE(differing, cpuVoxels.size() / 1000) << setDifference(gpuVoxels, cpuVoxels);
    std::size_t countsDiffer = 0;
    double worstEmission = 0.0;
    for (const CpuVoxel& v : cpu.voxels) {
        const std::size_t i = r.gpu.index(v.voxel);
        countsDiffer += r.gpu.count(i) != v.count ? 1 : 0;
        for (int c = 0; c < 3; ++c)
            worstEmission =
                std::max(worstEmission,
                         std::abs(r.gpu.emissionAt(i)[c] - v.emission[c]) / (v.emission[c] + 1.0));
    }
    EXPECT_LE(countsDiffer, cpuVoxels.size() / 1000);
    EXPECT_LE(worstEmission, 1.0 / 1024.0);  // half precision
    if (differing > 0 || countsDiffer > 0)
        std::printf("Cornell box at 64^3: %zu voxels in one set only, %zu counts differ\n",
                    differing, countsDiffer);
}

TEST_F(Voxelize, OverlappingTrianglesGiveTheExactMean) {
    const VoxelGridMap grid(glm::dvec3(0.0), 1.0 / 32.0, 32);
    const std::vector<glm::vec3> t =
        toWorld(grid, {{3.31, 4.17, 9.43}, {25.73, 6.29, 9.43}, {8.61, 27.37, 9.43}});
    Scene scene;
    scene.name = "overlap";
    // 1/255 multiples whose means are whole: (150, 140, 50, 255).
    scene.materials.push_back(colour(glm::vec4(200.0f, 40.0f, 100.0f, 255.0f) / 255.0f));
    scene.materials.push_back(colour(glm::vec4(100.0f, 240.0f, 0.0f, 255.0f) / 255.0f));
    scene.meshes.push_back(mesh(t, 0));
    scene.meshes.push_back(mesh(t, 1));
    const CpuVoxelization cpu = reference(scene, grid);
    const Result r = voxelize(scene, grid);
    expectMatchesCpu(r.gpu, cpu);
    ASSERT_FALSE(cpu.voxels.empty());
    for (const CpuVoxel& v : cpu.voxels) {
        const std::size_t i = r.gpu.index(v.voxel);
        ASSERT_EQ(r.gpu.count(i), 2u);
        for (std::uint32_t c = 0; c < 4; ++c)
            EXPECT_EQ(r.gpu.word(i, VoxelizeStage::kWordAlbedo + c), v.albedoSum[c]);
        EXPECT_EQ(r.gpu.albedo[4 * i], 150);
        EXPECT_EQ(r.gpu.albedo[4 * i + 1], 140);
        EXPECT_EQ(r.gpu.albedo[4 * i + 2], 50);
        EXPECT_EQ(r.gpu.albedo[4 * i + 3], 255);
    }
}

TEST_F(Voxelize, HighEmissionAveragesWithoutOverflow) {
    const VoxelGridMap grid(glm::dvec3(0.0), 1.0 / 32.0, 32);
    // Four copies of an emissive (1e4) triangle, whose sums carry past 32 bits, and one black
    // triangle inside it: voxels with the black one hold (4 * 1e4 + 0) / 5 = 8000.
    const std::vector<glm::vec3> big =
        toWorld(grid, {{3.31, 4.17, 9.43}, {25.73, 6.29, 9.43}, {8.61, 27.37, 9.43}});
    const std::vector<glm::vec3> small =
        toWorld(grid, {{8.13, 8.29, 9.43}, {15.77, 9.41, 9.43}, {9.37, 16.61, 9.43}});
    Scene scene;
    scene.name = "emission";
    Material light = colour(glm::vec4(1.0f));
    light.emissiveStrength = 1e4f;
    light.emissiveFactor = glm::vec3(1.0f);
    scene.materials.push_back(light);
    scene.materials.push_back(colour({0.0f, 0.0f, 0.0f, 1.0f}));
    for (int copy = 0; copy < 4; ++copy)
        scene.meshes.push_back(mesh(big, 0));
    scene.meshes.push_back(mesh(small, 1));
    const CpuVoxelization cpu = reference(scene, grid);
    const Result r = voxelize(scene, grid);
    expectMatchesCpu(r.gpu, cpu);
    ASSERT_FALSE(r.gpu.emission.empty());
    std::size_t mixed = 0, pure = 0;
    for (const CpuVoxel& v : cpu.voxels) {
        const std::size_t i = r.gpu.index(v.voxel);
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(r.gpu.emissionSum(i, c), v.emissionSum[c]);
        const glm::vec3 e = r.gpu.emissionAt(i);
        if (v.count == 5) {
            ++mixed;
            EXPECT_EQ(e, glm::vec3(8000.0f));
        } else {
            ASSERT_EQ(v.count, 4u);
            ++pure;
            EXPECT_EQ(e, glm::vec3(1e4f));                                   // exact in half
            EXPECT_GT(r.gpu.word(i, VoxelizeStage::kWordEmission + 1), 0u);  // carried
        }
    }
    EXPECT_GT(mixed, 20u);
    EXPECT_GT(pure, 20u);
}

TEST_F(Voxelize, MaskBelowCutoffLeavesNoVoxels) {
    const VoxelGridMap grid(glm::dvec3(0.0), 1.0 / 32.0, 32);
    Scene scene;
    scene.name = "mask";
    Material m = colour({1.0f, 1.0f, 1.0f, 0.3f});
    m.alphaMode = AlphaMode::Mask;
    m.alphaCutoff = 0.5f;
    scene.materials.push_back(m);
    scene.meshes.push_back(
        mesh(toWorld(grid, {{3.31, 4.17, 9.43}, {25.73, 6.29, 9.43}, {8.61, 27.37, 9.43}}), 0));
    const Result r = voxelize(scene, grid);
    EXPECT_TRUE(occupiedSet(r.gpu, grid).empty());
    EXPECT_TRUE(
        std::all_of(r.gpu.sums.begin(), r.gpu.sums.end(), [](std::uint32_t w) { return w == 0; }));
    EXPECT_TRUE(std::all_of(r.gpu.albedo.begin(), r.gpu.albedo.end(),
                            [](std::uint8_t b) { return b == 0; }));
    // The same with the cutoff below alpha: voxels, fully opaque.
    scene.materials[0].alphaCutoff = 0.25f;
    const Result kept = voxelize(scene, grid);
    expectMatchesCpu(kept.gpu, reference(scene, grid));
}

TEST_F(Voxelize, TexturedQuadMatchesTheCpuWithinFilteringError) {
    const VoxelGridMap grid(glm::dvec3(0.0), 1.0 / 32.0, 32);
    Scene scene;
    scene.name = "textured";
    Texture texture;
    texture.width = 4;
    texture.height = 4;
    for (int i = 0; i < 16; ++i)
        for (int c = 0; c < 4; ++c)
            texture.rgba8.push_back(
                static_cast<std::uint8_t>(c == 3 ? 255 : (i * 37 + c * 91) % 256));
    scene.textures.push_back(texture);
    Material m = colour({1.0f, 0.8f, 0.6f, 1.0f});
    m.baseColorTexture.texture = 0;
    scene.materials.push_back(m);
    const std::vector<glm::vec3> c = toWorld(
        grid, {{3.3, 5.6, 13.37}, {27.7, 5.6, 13.37}, {27.7, 21.2, 13.37}, {3.3, 21.2, 13.37}});
    Mesh quad = mesh({c[0], c[1], c[2], c[0], c[2], c[3]}, 0);
    for (const glm::vec2 uv : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 0),
                               glm::vec2(1, 1), glm::vec2(0, 1)})
        quad.uvs.push_back(uv);
    scene.meshes.push_back(quad);
    const CpuVoxelization cpu = reference(scene, grid);
    const Result r = voxelize(scene, grid);
    const VoxelSet gpuVoxels = occupiedSet(r.gpu, grid);
    ASSERT_EQ(gpuVoxels, cpuSet(cpu)) << setDifference(gpuVoxels, cpuSet(cpu));
    // Bilinear weights and sRGB decoding have a few bits less on the GPU than in double.
    double worst = 0.0;
    for (const CpuVoxel& v : cpu.voxels) {
        const std::size_t i = r.gpu.index(v.voxel);
        for (int k = 0; k < 3; ++k)
            worst = std::max(
                worst,
                std::abs(r.gpu.albedo[4 * i + static_cast<std::size_t>(k)] / 255.0 - v.albedo[k]));
    }
    EXPECT_LE(worst, 3.0 / 255.0);
}

TEST_F(Voxelize, TimesItsStagesAndRestoresTheDrawState) {
    const VoxelGridMap grid(glm::dvec3(0.0), 1.0 / 16.0, 16);
    Scene scene;
    scene.name = "timed";
    scene.materials.push_back(colour(glm::vec4(1.0f)));
    scene.meshes.push_back(
        mesh(toWorld(grid, {{1.31, 2.17, 4.43}, {12.73, 3.29, 4.43}, {4.61, 13.37, 4.43}}), 0));
    const GpuScene gpuScene(scene);
    DenseVolume volume = DenseVolume::allocate(grid, false, kBudget);
    glViewport(1, 2, 3, 4);
    glEnable(GL_CULL_FACE);
    GpuTimer timer;
    s_stage->run(gpuScene, volume, &timer);
    timer.collect(true);
    std::vector<std::string> stages;
    for (const StageTiming& t : timer.results())
        stages.push_back(t.stage);
    EXPECT_EQ(stages, (std::vector<std::string>{"voxelize", "voxelize_resolve"}));
    GLint viewport[4] = {};
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(std::vector<GLint>(viewport, viewport + 4), (std::vector<GLint>{1, 2, 3, 4}));
    EXPECT_EQ(glIsEnabled(GL_CULL_FACE), GL_TRUE);
    glDisable(GL_CULL_FACE);
    EXPECT_EQ(s_stage->bytes(), VoxelizeStage::accumulatorBytes(16, false, 16) + 4);
}

TEST_F(Voxelize, BadSettingsThrowNamingTheProblem) {
    const auto expectError = [](const auto& f, const std::string& words) {
        try {
            f();
            ADD_FAILURE() << "no error; expected one about: " << words;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    };
    Scene scene;
    scene.name = "bad";
    scene.materials.push_back(colour(glm::vec4(1.0f)));
    scene.meshes.push_back(
        mesh({{0.13f, 0.21f, 0.37f}, {0.91f, 0.33f, 0.52f}, {0.42f, 0.87f, 0.18f}}, 0));
    const GpuScene gpuScene(scene);

    // N = 48: not a power of two, caught before any GPU work even for a hand-made volume.
    expectError([&] { s_stage->checkSettings(48, false); }, "not a power of two");
    const auto texture = [](GLenum format, int n) {
        return GlTexture(GlTextureDesc{.label = "test volume",
                                       .target = GL_TEXTURE_3D,
                                       .format = format,
                                       .width = n,
                                       .height = n,
                                       .depth = n});
    };
    DenseVolume odd{.grid = VoxelGridMap(glm::dvec3(0.0), 1.0 / 48.0, 48),
                    .albedo = texture(GL_RGBA8, 48),
                    .normal = texture(GL_RGBA16F, 48),
                    .emission = {},
                    .radiance = {}};
    expectError([&] { s_stage->run(gpuScene, odd); }, "resolution 48 is not a power of two");

    // A slab deeper than the device's shader storage limit allows (at 256^3 with emission the
    // whole grid is 896 MiB, against llvmpipe's 128 MiB), or beyond its 3D textures.
    GLint64 maxBlock = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
    GLint max3d = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
    int big = 2;
    while (VoxelizeStage::accumulatorBytes(big, true, big) <= static_cast<std::size_t>(maxBlock))
        big *= 2;
    const VoxelizeStage whole(VoxelizeOptions{.slabDepth = big});
    expectError([&] { whole.checkSettings(big, true); },
                big <= max3d ? "GL_MAX_SHADER_STORAGE_BLOCK_SIZE" : "3D texture limit");
    // Without a forced depth the same grid fits in slabs.
    if (big <= max3d && big <= 1024) {
        EXPECT_NO_THROW(s_stage->checkSettings(big, true));
        EXPECT_LT(s_stage->slabDepth(big, true), big);
        EXPECT_LE(s_stage->accumulatorBytesFor(big, true), static_cast<std::size_t>(maxBlock));
    }
    const VoxelizeStage odd3(VoxelizeOptions{.slabDepth = 3});
    expectError([&] { odd3.checkSettings(16, false); }, "slab_depth 3 is not a power of two");

    // Within the device, over the memory budget even for one z-slice: 64^2 * 32 bytes = 128 KiB
    // > 64 KiB. A budget of 1 MiB is met with slabs of 8 slices.
    VoxelizeStage small(VoxelizeOptions{.memoryBudgetBytes = std::size_t{64} << 10});
    const VoxelGridMap grid64(glm::dvec3(0.0), 1.0 / 64.0, 64);
    DenseVolume volume = DenseVolume::allocate(grid64, false, kBudget);
    expectError([&] { small.run(gpuScene, volume); }, "over the memory budget of 0.1 MiB");
    const VoxelizeStage oneMiB(VoxelizeOptions{.memoryBudgetBytes = std::size_t{1} << 20});
    EXPECT_EQ(oneMiB.slabDepth(64, false), 8);

    // An emissive scene needs the emission texture.
    Scene lit = scene;
    lit.materials[0].emissiveFactor = glm::vec3(1.0f);
    expectError([&] { s_stage->run(GpuScene(lit), volume); }, "no emission texture");
}

TEST(VoxelizeOptions, JsonRoundTripAndUnknownKeys) {
    const VoxelizeOptions o{.memoryBudgetBytes = 12345};
    EXPECT_EQ(o.toJson(), (nlohmann::json{{"memory_budget_bytes", 12345}}));
    EXPECT_EQ(VoxelizeOptions::fromJson(o.toJson()).memoryBudgetBytes, 12345u);
    EXPECT_EQ(VoxelizeOptions::fromJson(nlohmann::json::object()).memoryBudgetBytes,
              VoxelizeOptions{}.memoryBudgetBytes);
    EXPECT_THROW(VoxelizeOptions::fromJson({{"memory_budget", 1}}), Error);
    EXPECT_THROW(VoxelizeOptions::fromJson({{"memory_budget_bytes", -1}}), Error);
    EXPECT_THROW(VoxelizeOptions::fromJson({{"memory_budget_bytes", "big"}}), Error);
    const VoxelizeOptions slabs{.slabDepth = 16};
    EXPECT_EQ(slabs.toJson()["slab_depth"], 16);
    EXPECT_EQ(VoxelizeOptions::fromJson(slabs.toJson()).slabDepth, 16);
    EXPECT_THROW(VoxelizeOptions::fromJson({{"slab_depth", -2}}), Error);
}

}  // namespace
}  // namespace svogi
