// Dynamic objects (core/scene/dynamic_objects.hpp): after a dynamic mesh moves, re-voxelizing only
// it into its own part of the volume gives what a full voxelization of the moved scene gives.
// Dense: the textures bit for bit, over several slabs (some skipped) and both voxelizers.
// Octree: the same fragment records (as a multiset), the same tree (canonical cells) and the
// same leaf attributes per cell, with the static leaves in the same slots after every move. A whole
// frame: the same image as a fresh pipeline over the moved scene, through both volumes and both
// update modes, with the stage plan saying what ran.
#include "core/scene/dynamic_objects.hpp"
#include "core/compare/image_metrics.hpp"
#include "core/error.hpp"
#include "core/reference/cpu_octree.hpp"
#include "core/scene/cornell_box.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/octree/octree_volume.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "shaders/shared/octree_types.h"
#include "tests/gpu/gl_test_environment.hpp"
#include "tests/gpu/small_frame.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace svogi {
namespace {

constexpr std::size_t kDynamicBudget = std::size_t{1} << 30;
const glm::vec3 kMove{0.06f, 0.02f, 0.025f};  // metres: a few voxels at 32^3, inside the box

// The Cornell box with its short block dynamic, and the mesh index of the block.
Scene sceneWithDynamicBlock(std::size_t* block) {
    Scene scene = makeCornellBox();
    const std::vector<std::string> names = {"short_block"};
    markDynamicMeshes(scene, names);
    *block = dynamicMeshIndices(scene).at(0);
    return scene;
}

struct DenseTexels {
    std::vector<std::uint8_t> albedo;
    std::vector<std::uint16_t> normal;
};

DenseTexels texelsOf(const DenseVolume& volume) {
    return {volume.albedo.downloadValues<std::uint8_t>(GL_RGBA, GL_UNSIGNED_BYTE),
            volume.normal.downloadValues<std::uint16_t>(GL_RGBA, GL_HALF_FLOAT)};
}

std::size_t differingTexels(const DenseTexels& a, const DenseTexels& b) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < a.albedo.size(); ++i)
        count += a.albedo[i] != b.albedo[i] ? 1 : 0;
    for (std::size_t i = 0; i < a.normal.size(); ++i)
        count += a.normal[i] != b.normal[i] ? 1 : 0;
    return count;
}

class DynamicObjects : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { test::glContext(); }
};

TEST_F(DynamicObjects, TheSceneUploadsStaticMeshesFirstAndDrawsEachMeshAsBefore) {
    std::size_t block = 0;
    const Scene scene = sceneWithDynamicBlock(&block);
    const GpuScene gpu(scene);
    const GpuScene::TriangleRange all = gpu.triangles(ScenePart::All);
    const GpuScene::TriangleRange statics = gpu.triangles(ScenePart::Static);
    const GpuScene::TriangleRange dynamic = gpu.triangles(ScenePart::Dynamic);
    EXPECT_EQ(all.count, scene.triangleCount());
    EXPECT_EQ(statics.first, 0u);
    EXPECT_EQ(dynamic.first, statics.count);
    EXPECT_EQ(dynamic.count, scene.meshes[block].triangleCount());
    EXPECT_EQ(gpu.meshTriangleCount(block), scene.meshes[block].triangleCount());
    const GpuScene plain(makeCornellBox());
    EXPECT_EQ(plain.triangles(ScenePart::Dynamic).count, 0u);
    EXPECT_EQ(plain.triangles(ScenePart::Static).count, plain.triangleCount());
}

TEST_F(DynamicObjects, DenseUpdateEqualsAFullVoxelizationOfTheMovedScene) {
    struct Case {
        VoxelizeMode mode;
        VoxelizeMethod method;
        int slabDepth;
    };
    for (const Case c : {Case{VoxelizeMode::Thin, VoxelizeMethod::Raster, 4},
                         Case{VoxelizeMode::Conservative, VoxelizeMethod::Compute, 0}}) {
        SCOPED_TRACE(fmt::format("{} {} slab depth {}", voxelizeModeName(c.mode),
                                 voxelizeMethodName(c.method), c.slabDepth));
        std::size_t block = 0;
        Scene scene = sceneWithDynamicBlock(&block);
        const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 32);
        VoxelizeOptions o;
        o.mode = c.mode;
        o.method = c.method;
        o.slabDepth = c.slabDepth;
        GpuScene gpu(scene);
        DenseVolume volume = DenseVolume::allocate(grid, false, kDynamicBudget);
        VoxelizeStage stage(o);
        stage.run(gpu, volume, nullptr, VoxelizeUpdate::KeepStatic);
        EXPECT_EQ(stage.staticSumsBytes(), VoxelizeStage::accumulatorBytes(32, false, 32));

        // Two moves, each updating only the slabs the block left and entered.
        for (int move = 1; move <= 2; ++move) {
            Bounds3f region = scene.meshes[block].bounds();
            translateMesh(scene.meshes[block], kMove);
            region.expand(scene.meshes[block].bounds());
            gpu.updatePositions(scene, block);
            const VoxelBox box = voxelBoxOf(grid, region, 1);
            stage.run(gpu, volume, nullptr, VoxelizeUpdate::Dynamic, box);
            EXPECT_EQ(stage.lastResolvedVoxels(), box.voxelCount());
            EXPECT_LT(box.voxelCount(), VoxelBox::whole(32).voxelCount() / 8);
            if (c.slabDepth > 0) {
                EXPECT_LT(stage.lastSlabs(), 32 / c.slabDepth) << "some slabs are skipped";
            }

            const GpuScene moved(scene);
            DenseVolume reference = DenseVolume::allocate(grid, false, kDynamicBudget);
            VoxelizeStage full(o);
            full.run(moved, reference);
            const DenseTexels a = texelsOf(volume), b = texelsOf(reference);
            EXPECT_EQ(differingTexels(a, b), 0u) << "move " << move;
            // The block did move: the volume differs from the one before the move.
            EXPECT_GT(std::count_if(b.albedo.begin(), b.albedo.end(),
                                    [](std::uint8_t v) { return v != 0; }),
                      0);
        }
    }
}

// Per occupied leaf, by cell: its albedo and normal words.
std::map<std::uint32_t, std::pair<std::uint32_t, std::uint32_t>> leavesByCell(
    const OctreeVolume& octree) {
    const OctreeLeavesStage& leaves = octree.leaves();
    const std::vector<std::uint32_t> pool =
        octree.octree().nodePool().downloadValues<std::uint32_t>(leaves.firstLeafNode(),
                                                                 leaves.leafCount());
    const std::vector<std::uint32_t> cells =
        octree.cells().downloadNodeCells(leaves.firstLeafNode(), leaves.leafCount());
    const std::vector<std::uint32_t> albedo = leaves.albedo().downloadValues<std::uint32_t>();
    const std::vector<std::uint32_t> normal = leaves.normal().downloadValues<std::uint32_t>();
    std::map<std::uint32_t, std::pair<std::uint32_t, std::uint32_t>> out;
    for (std::size_t i = 0; i < pool.size(); ++i)
        if ((pool[i] & SVOGI_NODE_FLAG) != 0)
            out[cells[i]] = {albedo[i], normal[i]};
    return out;
}

std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> sortedFragments(
    const OctreeVolume& octree) {
    const VoxelFragmentListStage& list = octree.fragments();
    const std::vector<std::uint32_t> words = list.fragments().downloadValues<std::uint32_t>(
        0, std::size_t(list.fragmentCount()) * list.wordsPerFragment());
    std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> records;
    for (std::size_t i = 0; i < list.fragmentCount(); ++i) {
        const std::size_t w = i * list.wordsPerFragment();
        records.emplace_back(words[w], words[w + 1], words[w + 2]);
    }
    std::sort(records.begin(), records.end());
    return records;
}

TEST_F(DynamicObjects, OctreeUpdateEqualsAFullBuildOfTheMovedScene) {
    std::size_t block = 0;
    Scene scene = sceneWithDynamicBlock(&block);
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 32);
    GpuScene gpu(scene);
    OctreeVolume octree(grid);
    octree.build(gpu);
    ASSERT_TRUE(octree.hasDynamicPart());
    const std::uint32_t staticFragments = octree.staticFragmentCount();
    EXPECT_GT(staticFragments, 0u);
    EXPECT_LT(staticFragments, octree.fragments().fragmentCount());

    // The static leaves stay where they are: leaf slots 0 .. staticLeafCount() - 1 hold the
    // same cells after every move (the static octree is restored, not rebuilt).
    const auto staticLeafCells = [&] {
        return octree.cells().downloadNodeCells(octree.leaves().firstLeafNode(),
                                                octree.staticLeafCount());
    };
    const std::vector<std::uint32_t> staticCells = staticLeafCells();
    ASSERT_GT(octree.staticLeafCount(), 0u);
    EXPECT_LT(octree.staticLeafCount(), octree.leaves().leafCount());
    EXPECT_GT(octree.staticPartBytes(), 0u);

    for (int move = 1; move <= 2; ++move) {
        translateMesh(scene.meshes[block], kMove);
        gpu.updatePositions(scene, block);
        octree.updateDynamic(gpu);
        EXPECT_EQ(octree.staticFragmentCount(), staticFragments);
        EXPECT_EQ(staticLeafCells(), staticCells) << "move " << move;

        const GpuScene moved(scene);
        OctreeVolumeOptions keep;
        keep.keepFragments = true;
        OctreeVolume reference(grid, keep);
        reference.build(moved);
        EXPECT_EQ(sortedFragments(octree), sortedFragments(reference)) << "move " << move;
        const auto cellsOf = [](const OctreeVolume& v) {
            const std::vector<std::uint32_t> pool =
                v.octree().nodePool().downloadValues<std::uint32_t>(0, v.octree().tileCount() * 8u);
            return canonicalCells(pool, v.levelCount());
        };
        EXPECT_EQ(cellsOf(octree), cellsOf(reference)) << "move " << move;
        const auto leaves = leavesByCell(octree);
        EXPECT_EQ(leaves, leavesByCell(reference)) << "move " << move;
        EXPECT_GT(leaves.size(), 100u);
    }
    // An update without a dynamic part is refused.
    const GpuScene plain(makeCornellBox());
    OctreeVolume still(grid);
    still.build(plain);
    EXPECT_THROW(still.updateDynamic(plain), Error);
}

TEST_F(DynamicObjects, AFrameAfterAMoveEqualsAFreshFrameOfTheMovedScene) {
    for (const VolumeKind volume : {VolumeKind::Dense, VolumeKind::Octree}) {
        for (const DynamicUpdate update : {DynamicUpdate::Partial, DynamicUpdate::Full}) {
            SCOPED_TRACE(fmt::format("{} {}", toString(volume), toString(update)));
            std::size_t block = 0;
            const Scene scene = sceneWithDynamicBlock(&block);
            RenderOptions o = test::smallFrameOptions(volume);
            o.dynamicUpdate = update;
            RenderPipeline pipeline(scene, o);
            pipeline.renderFrame();
            const Image before = pipeline.readImage();
            pipeline.setDynamicOffset(kMove);
            EXPECT_EQ(pipeline.dynamicOffset(block), kMove);
            pipeline.renderFrame();
            const Image after = pipeline.readImage();

            const char* voxelStage =
                volume == VolumeKind::Dense ? "voxelize" : "voxelize_fragments";
            const StageDecision& d = pipeline.decision(voxelStage);
            EXPECT_TRUE(d.ran);
            const bool partial = d.detail.find("dynamic meshes only") != std::string::npos;
            EXPECT_EQ(partial, update == DynamicUpdate::Partial) << d.detail;
            EXPECT_TRUE(
                pipeline.decision(volume == VolumeKind::Dense ? "inject_light" : "octree_inject")
                    .ran);

            RenderPipeline fresh(pipeline.scene(), o);
            fresh.renderFrame();
            const double moved = relativeMeanAbsoluteDifference(after, fresh.readImage());
            std::printf(
                "[dynamic] %s %s: after the move %.2e from a fresh frame, %.2e from the "
                "frame before\n",
                toString(volume), toString(update), moved,
                relativeMeanAbsoluteDifference(after, before));
            EXPECT_LT(moved, 1e-5);
            EXPECT_GT(relativeMeanAbsoluteDifference(after, before), 1e-3) << "the block moved";

            // A frame without a move voxelizes nothing.
            pipeline.renderFrame();
            EXPECT_FALSE(pipeline.decision(voxelStage).ran);
        }
    }
}

TEST_F(DynamicObjects, OnlyDynamicMeshesMove) {
    std::size_t block = 0;
    const Scene scene = sceneWithDynamicBlock(&block);
    RenderOptions o;
    o.resolution = 16;
    o.width = o.height = 16;
    RenderPipeline pipeline(scene, o);
    std::size_t tall = 0;
    for (std::size_t i = 0; i < scene.meshes.size(); ++i)
        if (scene.meshes[i].name == "tall_block")
            tall = i;
    try {
        pipeline.translateDynamic(tall, kMove);
        ADD_FAILURE() << "a static mesh moved";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("tall_block"), std::string::npos) << e.what();
    }
    EXPECT_THROW(pipeline.translateDynamic(block, glm::vec3(NAN)), Error);
    EXPECT_THROW(pipeline.translateDynamic(scene.meshes.size(), kMove), Error);
}

}  // namespace
}  // namespace svogi
