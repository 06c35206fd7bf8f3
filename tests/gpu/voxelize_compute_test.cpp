// The compute voxelizer (gpu/voxelize/voxelize_compute.hpp, VoxelizeMethod::Compute) against the
// CPU definitions of core/reference/conservative_voxelizer.hpp: thin mode equal to the 6-separating
// set and conservative mode equal to the exact set C, each outside its 1e-4-voxel tie band, on
// meshes and on awkward triangles (much larger than the grid, much smaller than a voxel, on a
// voxel plane, zero area); the large-triangle pass, slabs and the fragment list giving the same
// voxels and sums; attributes equal to the rasterizer's where both methods mark the same
// fragments; and a whole frame through it equal to the rasterizer's frame.
#include "core/compare/image_metrics.hpp"
#include "core/compare/voxel_set_metrics.hpp"
#include "core/io/scene_loader.hpp"
#include "core/reference/conservative_voxelizer.hpp"
#include "core/scene/cornell_box.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/octree/voxel_fragment_list.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "tests/gpu/gl_test_environment.hpp"
#include "tests/gpu/small_frame.hpp"
#include "tests/gpu/voxel_set_download.hpp"
#include "tests/test_meshes.hpp"
#include "tests/test_scenes.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace svogi {
namespace {

constexpr std::size_t kBudget = std::size_t{1} << 30;
using Indices = std::vector<std::uint64_t>;

VoxelizeOptions computeOptions(VoxelizeMode mode) {
    VoxelizeOptions o;
    o.mode = mode;
    o.method = VoxelizeMethod::Compute;
    return o;
}

Indices minus(const Indices& a, const Indices& b) {
    Indices out;
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}

struct DenseRun {
    Indices voxels;
    std::vector<std::uint8_t> albedo;   // RGBA8 per voxel
    std::vector<std::uint16_t> normal;  // RGBA16F per voxel
};

DenseRun voxelizeDense(const Scene& scene, const VoxelGridMap& grid, const VoxelizeOptions& o) {
    const GpuScene gpuScene(scene);
    DenseVolume volume = DenseVolume::allocate(grid, gpuScene.hasEmissiveMaterial(), kBudget);
    VoxelizeStage stage(o);
    stage.run(gpuScene, volume);
    DenseRun out;
    out.voxels = test::occupiedVoxels(volume);
    out.albedo = volume.albedo.downloadValues<std::uint8_t>(GL_RGBA, GL_UNSIGNED_BYTE);
    out.normal = volume.normal.downloadValues<std::uint16_t>(GL_RGBA, GL_HALF_FLOAT);
    return out;
}

// The GPU set equals `reference` outside `band`: every difference lies in the band.
void expectEqualOutsideBand(const Indices& gpu, const Indices& reference, const Indices& band,
                            const std::string& what) {
    const Indices extra = minus(minus(gpu, reference), band);
    const Indices missed = minus(minus(reference, gpu), band);
    std::printf("[compute] %s: reference %zu, GPU %zu, band %zu, extra %zu, missed %zu outside\n",
                what.c_str(), reference.size(), gpu.size(), band.size(), extra.size(),
                missed.size());
    EXPECT_TRUE(extra.empty()) << what << ": " << extra.size() << " extra voxels outside the band";
    EXPECT_TRUE(missed.empty()) << what << ": " << missed.size()
                                << " missed voxels outside the band";
}

void expectBothModesFollowTheirDefinitions(const Scene& scene, const VoxelGridMap& grid,
                                           const std::string& what) {
    const DenseRun thin = voxelizeDense(scene, grid, computeOptions(VoxelizeMode::Thin));
    expectEqualOutsideBand(thin.voxels, sixSeparatingVoxelSet(scene, grid),
                           sixSeparatingTieBand(scene, grid), what + " thin");
    const DenseRun conservative =
        voxelizeDense(scene, grid, computeOptions(VoxelizeMode::Conservative));
    expectEqualOutsideBand(conservative.voxels, conservativeVoxelSet(scene, grid).voxels,
                           conservativeTieBand(scene, grid), what + " conservative");
}

class ComputeVoxelize : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { test::glContext(); }
};

TEST_F(ComputeVoxelize, MeshesGiveTheSixSeparatingAndTheConservativeSets) {
    for (const char* name : {"bunny00", "fandisk"}) {
        const std::filesystem::path path = test::testMeshPath(name);
        SVOGI_SKIP_IF_MISSING_DATA(path);
        const Scene scene = loadScene(path);
        expectBothModesFollowTheirDefinitions(scene, VoxelGridMap::around(scene.bounds(), 32),
                                              fmt::format("{} at 32", name));
    }
}

TEST_F(ComputeVoxelize, AwkwardTrianglesFollowTheDefinitions) {
    const VoxelGridMap grid(glm::dvec3(0.0), 1.0, 16);
    // Much larger than the grid (most of it outside), slanted so that every axis matters.
    std::vector<glm::dvec3> points = {{-40.0, -30.0, 3.3}, {60.0, -20.0, 9.1}, {-10.0, 70.0, 12.7}};
    // Much smaller than a voxel, spread over the grid (some across voxel planes).
    for (int i = 0; i < 40; ++i) {
        const glm::dvec3 base(1.3 + 0.37 * i, 2.9 + 0.29 * i, 14.2 - 0.31 * i);
        points.push_back(base);
        points.push_back(base + glm::dvec3(0.011, 0.003, 0.002));
        points.push_back(base + glm::dvec3(-0.002, 0.009, 0.012));
    }
    // A face lying exactly on the voxel plane z = 8 (ties on both sides in conservative mode).
    points.insert(points.end(), {{2.0, 2.0, 8.0}, {9.0, 2.5, 8.0}, {4.0, 9.0, 8.0}});
    // Zero area: a segment and a point (conservative mode marks what they touch).
    points.insert(points.end(), {{1.5, 12.5, 3.5}, {6.5, 13.5, 5.5}, {11.5, 14.5, 7.5}});
    points.insert(points.end(), {{13.25, 1.75, 1.5}, {13.25, 1.75, 1.5}, {13.25, 1.75, 1.5}});
    expectBothModesFollowTheirDefinitions(test::gridTriangleScene(grid, points), grid,
                                          "awkward triangles");
}

TEST_F(ComputeVoxelize, LargeTrianglePassGivesTheSameSums) {
    // The Cornell box's walls are large; with a threshold of 0 every triangle goes to pass 1,
    // with an unreachable one every triangle stays in pass 0. The sums must be the same.
    const Scene scene = makeCornellBox();
    const GpuScene gpuScene(scene);
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 16);
    std::vector<std::vector<std::uint32_t>> sums;
    std::vector<std::uint32_t> large;
    for (const std::uint32_t columns : {0u, 64u, 0xFFFFFFFFu}) {
        VoxelizeOptions o = computeOptions(VoxelizeMode::Conservative);
        o.largeTriangleColumns = columns;
        VoxelizeStage stage(o);
        DenseVolume volume = DenseVolume::allocate(grid, gpuScene.hasEmissiveMaterial(), kBudget);
        stage.run(gpuScene, volume);
        sums.push_back(stage.accumulator().downloadValues<std::uint32_t>());
        large.push_back(stage.lastLargeTriangles());
    }
    std::printf("[compute] Cornell box at 16: %u, %u, %u of %u triangles in the large pass\n",
                large[0], large[1], large[2], gpuScene.triangleCount());
    EXPECT_EQ(large[0], gpuScene.triangleCount());
    EXPECT_GT(large[1], 0u);
    EXPECT_LT(large[1], large[0]);
    EXPECT_EQ(large[2], 0u);
    EXPECT_EQ(sums[0], sums[1]);
    EXPECT_EQ(sums[0], sums[2]);
    std::size_t occupied = 0;
    for (std::size_t i = 0; i < sums[0].size(); i += VoxelizeStage::kWordsPerVoxelWithEmission)
        occupied += sums[0][i] != 0 ? 1 : 0;
    EXPECT_GT(occupied, 100u);
}

TEST_F(ComputeVoxelize, SlabsGiveBitIdenticalVolumes) {
    const Scene scene = makeCornellBox();
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 16);
    VoxelizeOptions whole = computeOptions(VoxelizeMode::Thin);
    VoxelizeOptions slabs = whole;
    slabs.slabDepth = 4;
    const DenseRun a = voxelizeDense(scene, grid, whole);
    const DenseRun b = voxelizeDense(scene, grid, slabs);
    EXPECT_EQ(a.voxels, b.voxels);
    EXPECT_EQ(a.albedo, b.albedo);
    EXPECT_EQ(a.normal, b.normal);
}

TEST_F(ComputeVoxelize, ConservativeAttributesEqualTheRasterizers) {
    // In conservative mode both methods give each triangle the same voxels (up to ties), so a
    // voxel averages the same fragments; the Cornell box's faces are flat and of one colour
    // each, so albedo and normal must agree wherever the sets do.
    const Scene scene = makeCornellBox();
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 32);
    VoxelizeOptions raster;
    raster.mode = VoxelizeMode::Conservative;
    const DenseRun r = voxelizeDense(scene, grid, raster);
    const DenseRun c = voxelizeDense(scene, grid, computeOptions(VoxelizeMode::Conservative));
    const Indices band = conservativeTieBand(scene, grid);
    EXPECT_TRUE(minus(minus(r.voxels, c.voxels), band).empty());
    EXPECT_TRUE(minus(minus(c.voxels, r.voxels), band).empty());
    Indices common;
    std::set_intersection(r.voxels.begin(), r.voxels.end(), c.voxels.begin(), c.voxels.end(),
                          std::back_inserter(common));
    common = minus(common, band);
    ASSERT_GT(common.size(), 1000u);
    int albedoDiff = 0;
    float normalDiff = 0.0f;
    for (const std::uint64_t v : common) {
        for (int k = 0; k < 4; ++k) {
            albedoDiff =
                std::max(albedoDiff, std::abs(int(r.albedo[4 * v + k]) - int(c.albedo[4 * v + k])));
            normalDiff = std::max(normalDiff, std::abs(glm::unpackHalf1x16(r.normal[4 * v + k]) -
                                                       glm::unpackHalf1x16(c.normal[4 * v + k])));
        }
    }
    std::printf("[compute] Cornell box at 32: %zu common voxels, albedo %d/255, normal %.5f\n",
                common.size(), albedoDiff, static_cast<double>(normalDiff));
    EXPECT_LE(albedoDiff, 1);
    EXPECT_LE(normalDiff, 2e-3f);
}

TEST_F(ComputeVoxelize, FragmentListHoldsTheDenseSetAndRegrowsOnOverflow) {
    const Scene scene = makeCornellBox();
    const GpuScene gpuScene(scene);
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 16);
    const DenseRun dense = voxelizeDense(scene, grid, computeOptions(VoxelizeMode::Conservative));
    VoxelFragmentListOptions o;
    o.mode = VoxelizeMode::Conservative;
    o.method = VoxelizeMethod::Compute;
    o.initialCapacity = 1;  // the first pass overflows; the second holds them all
    VoxelFragmentListStage stage(o);
    stage.run(gpuScene, grid);
    EXPECT_EQ(stage.passes(), 2);
    EXPECT_GT(stage.fragmentCount(), 1u);
    EXPECT_EQ(test::fragmentVoxels(stage, grid), dense.voxels);
}

TEST_F(ComputeVoxelize, AFrameThroughTheComputeVoxelizerMatchesTheRasterizers) {
    // Conservative mode: the same voxels and attributes, so the same image up to the few tie
    // voxels and float round-off.
    const Scene scene = makeCornellBox();
    for (const VolumeKind volume : {VolumeKind::Dense, VolumeKind::Octree}) {
        RenderOptions o = test::smallFrameOptions(volume);
        o.voxelize = VoxelizeMode::Conservative;
        RenderPipeline raster(scene, o);
        raster.renderFrame();
        o.voxelizer = VoxelizeMethod::Compute;
        RenderPipeline compute(scene, o);
        compute.renderFrame();
        const Image a = raster.readImage(), b = compute.readImage();
        const double difference = relativeMeanAbsoluteDifference(b, a);
        std::printf("[compute] %s frame: mean relative difference %.2e\n", toString(volume),
                    difference);
        EXPECT_GT(meanRgb(a).x, 0.0);
        EXPECT_LT(difference, 1e-3) << toString(volume);
        EXPECT_EQ(compute.report()["options"]["voxelizer"], "compute");
    }
}

}  // namespace
}  // namespace svogi
