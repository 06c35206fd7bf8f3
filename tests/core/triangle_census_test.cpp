// core/scene/triangle_census.hpp: the degenerate classes and the repeated triangles are counted as
// their definitions say, the soup without repeats keeps the first of each, and a union-over-
// triangles set computed from it equals the set of the full soup.
#include "core/scene/triangle_census.hpp"
#include "core/reference/conservative_voxelizer.hpp"
#include "core/reference/cpu_work_limits.hpp"

#include <gtest/gtest.h>

namespace svogi {
namespace {

Scene sceneOf(std::vector<glm::vec3> positions, std::vector<std::uint32_t> indices) {
    Scene scene;
    scene.name = "soup";
    scene.materials.resize(1);
    Mesh mesh;
    mesh.name = "soup";
    mesh.positions = std::move(positions);
    mesh.indices = std::move(indices);
    scene.meshes.push_back(std::move(mesh));
    return scene;
}

TEST(TriangleCensus, CountsEachDegenerateClassAndTheRepeats) {
    // 0..3: a tetrahedron's corners; 4 repeats corner 3's position; 5, 6 lie on the edge 0-1.
    const Scene scene = sceneOf(
        {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}, {0.25f, 0, 0}, {0.5f, 0, 0}},
        {0, 1, 2,    // proper
         0, 0, 3,    // repeated index
         3, 4, 4,    // repeated index
         0, 5, 6,    // collinear
         3, 4, 3,    // repeated index
         0, 1, 2,    // repeats the first
         1, 2, 0,    // a rotation: not a repeat
         0, 0, 3,    // repeats the second
         4, 3, 1});  // positions 3 = 4: collinear (a segment)
    const TriangleCensus c = triangleCensus(scene);
    EXPECT_EQ(c.triangles, 9u);
    EXPECT_EQ(c.repeatedIndex, 4u);
    EXPECT_EQ(c.collinear, 2u);
    EXPECT_EQ(c.coincident, 0u);
    EXPECT_EQ(c.duplicates, 3u);  // (3, 4, 3) repeats the positions of (3, 4, 4) too
    EXPECT_EQ(c.degenerate(), 6u);

    const Scene point = sceneOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 2, 2}, {2, 2, 2}, {2, 2, 2}},
                                {0, 1, 2, 3, 4, 5});
    EXPECT_EQ(triangleCensus(point).coincident, 1u);
    EXPECT_EQ(triangleCensus(point).collinear, 0u);
}

TEST(TriangleCensus, WithoutRepeatsKeepsTheFirstAndGivesTheSameSets) {
    // One large triangle across the grid, written 50 times, between two others; a second mesh
    // repeats it once more.
    std::vector<std::uint32_t> indices = {3, 4, 5};
    for (int i = 0; i < 50; ++i)
        indices.insert(indices.end(), {0, 1, 2});
    indices.insert(indices.end(), {2, 1, 0});
    Scene scene =
        sceneOf({{-1, 0, 0}, {1, 0.3f, 0.2f}, {0, 1, 1}, {0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0.05f}},
                indices);
    Mesh copy = scene.meshes[0];
    copy.name = "copy";
    copy.indices = {0, 1, 2};
    scene.meshes.push_back(copy);

    const UniqueTriangles unique = withoutRepeatedTriangles(scene);
    EXPECT_EQ(unique.census.duplicates, 50u);
    ASSERT_EQ(unique.scene.meshes.size(), 1u);  // the second mesh had only a repeat
    EXPECT_EQ(unique.scene.meshes[0].indices,
              (std::vector<std::uint32_t>{3, 4, 5, 0, 1, 2, 2, 1, 0}));

    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 16);
    EXPECT_EQ(sixSeparatingVoxelSet(unique.scene, grid), sixSeparatingVoxelSet(scene, grid));
    EXPECT_EQ(conservativeTieBand(unique.scene, grid), conservativeTieBand(scene, grid));
    EXPECT_EQ(conservativeVoxelSet(unique.scene, grid).voxels,
              conservativeVoxelSet(scene, grid).voxels);
}

TEST(CpuWorkLimits, RefusesOverBudgetAndStopsAtTheDeadline) {
    const CpuWorkLimits limits(std::uint64_t{1} << 20, 0.0);
    limits.requireMemory("a small list", 1000, "test");
    try {
        limits.requireMemory("a big mask", std::uint64_t{3} << 20, "one byte per voxel");
        FAIL() << "no refusal";
    } catch (const CpuLimitError& e) {
        EXPECT_STREQ(e.what(),
                     "a big mask would need 3 MiB (one byte per voxel): over the CPU memory "
                     "budget of 1 MiB (CPU memory budget)");
    }
    limits.checkTime("no deadline");

    const CpuWorkLimits soon(std::uint64_t{1} << 20, 1e-6);
    while (!soon.timeExceeded()) {
    }
    EXPECT_THROW(soon.checkTime("the stage"), CpuLimitError);
    // The bit-mask sets check their mask before allocating it.
    const Scene one = sceneOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2});
    const VoxelGridMap big = VoxelGridMap::around(one.bounds(), 1024);  // 128 MiB of bits
    try {
        sixSeparatingVoxelSet(one, big, true, 0.0, limits);
        FAIL() << "no refusal";
    } catch (const CpuLimitError& e) {
        EXPECT_NE(std::string(e.what()).find("6-separating set: the 1024^3 voxel mask"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace svogi
