// The octree's first two stages chained on the GPU: the voxelizer's fragment list feeds the
// build, and the result is compared with the CPU reference octree built from the CPU's own
// fragment list of the same scene (independent of every GPU stage).
#include "core/grid/voxel_grid_map.hpp"
#include "core/io/scene_loader.hpp"
#include "core/reference/cpu_octree.hpp"
#include "core/reference/voxel_fragments.hpp"
#include "core/scene/cornell_box.hpp"
#include "gl_test_environment.hpp"
#include "gpu/octree/octree_build.hpp"
#include "gpu/octree/voxel_fragment_list.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "tests/test_meshes.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace svogi;

namespace {

void expectGpuOctreeMatchesCpu(const Scene& scene, int resolution) {
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), resolution);
    const GpuScene gpuScene(scene);
    VoxelFragmentListStage fragments;
    fragments.run(gpuScene, grid);
    OctreeBuildStage build;
    build.run(fragments.fragments(), fragments.fragmentCount(), fragments.wordsPerFragment(),
              resolution);

    std::vector<glm::uvec3> voxels;
    for (const VoxelFragment& f : cpuVoxelFragments(scene, grid))
        voxels.push_back(f.voxel);
    ASSERT_EQ(fragments.fragmentCount(), voxels.size());
    const CpuOctree reference(voxels, resolution);

    ASSERT_EQ(build.levelCount(), reference.levelCount());
    EXPECT_EQ(build.nodesPerLevel(), reference.nodesPerLevel());
    const std::vector<std::uint32_t> pool =
        build.nodePool().downloadValues<std::uint32_t>(0, build.tileCount() * 8u);
    const OctreeCells gpuCells = canonicalCells(pool, build.levelCount());
    for (int level = 0; level < reference.levelCount(); ++level)
        EXPECT_EQ(gpuCells[static_cast<std::size_t>(level)], reference.occupiedCells(level))
            << "level " << level;
}

}  // namespace

TEST(OctreePipeline, CornellBoxFromGpuFragmentsMatchesTheCpuOctree) {
    expectGpuOctreeMatchesCpu(makeCornellBox(), 32);
    expectGpuOctreeMatchesCpu(makeCornellBox(), 64);
}

TEST(OctreePipeline, BunnyFromGpuFragmentsMatchesTheCpuOctree) {
    const std::filesystem::path bunny = test::testMeshPath("bunny00");
    SVOGI_SKIP_IF_MISSING_DATA(bunny);
    expectGpuOctreeMatchesCpu(loadScene(bunny), 64);
}
