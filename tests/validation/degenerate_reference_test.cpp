// The CGAL and OpenVDB references on degenerate soups and under the CPU work limits
// (core/reference/cpu_work_limits.hpp): a closed mesh with a repeated-index face has the solid set
// of the mesh without it (CGAL's orient_polygon_soup used to loop on such a face until memory ran
// out), and a structure over the budget or work past the deadline ends in a CpuLimitError
// naming it.
#include "validation/cgal_reference.hpp"
#include "validation/openvdb_reference.hpp"
#include "validation/surface_attribute_reference.hpp"

#include "core/reference/cpu_work_limits.hpp"

#include <gtest/gtest.h>

#include <string>

namespace svogi {
namespace {

Scene tetrahedron(std::vector<std::uint32_t> extraFaces = {}) {
    Scene scene;
    scene.name = "tetrahedron";
    scene.materials.resize(1);
    Mesh mesh;
    mesh.name = "tetrahedron";
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    mesh.indices = {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2};
    mesh.indices.insert(mesh.indices.end(), extraFaces.begin(), extraFaces.end());
    scene.meshes.push_back(std::move(mesh));
    return scene;
}

std::string messageOf(const std::function<void()>& work) {
    try {
        work();
    } catch (const CpuLimitError& e) {
        return e.what();
    }
    return "(no CpuLimitError)";
}

TEST(DegenerateReference, RepeatedIndexFaceLeavesTheSolidSetOfTheClosedMesh) {
    const Scene plain = tetrahedron();
    const Scene withDegenerate = tetrahedron({0, 0, 3, 1, 2, 2});
    const VoxelGridMap grid = VoxelGridMap::around(plain.bounds(), 16);
    const CpuWorkLimits limits(std::uint64_t{256} << 20, 30.0);
    const std::vector<glm::ivec3> expected =
        cgalSolidVoxels(plain, grid, nullptr, {}, nullptr, limits);
    ASSERT_GT(expected.size(), 50u);
    EXPECT_EQ(cgalSolidVoxels(withDegenerate, grid, nullptr, {}, nullptr, limits), expected);
    // The conservative set keeps the rule for zero-area triangles: their edges (here on the
    // tetrahedron's own edges, so nothing new).
    EXPECT_EQ(cgalConservativeVoxels(withDegenerate, grid, nullptr, {}, limits),
              cgalConservativeVoxels(plain, grid, nullptr, {}, limits));
}

// OpenVDB's refined band tests degenerate triangles through a segment tree and a point list;
// it must still be C, with many distinct degenerate triangles of each kind.
TEST(DegenerateReference, RefinedBandIsCWithManyDegenerateTriangles) {
    Scene scene;
    scene.name = "degenerate soup";
    scene.materials.resize(1);
    Mesh mesh;
    mesh.name = "soup";
    mesh.positions = {{0.013f, 0.021f, 0.034f}, {0.97f, 0.11f, 0.29f}, {0.23f, 0.91f, 0.77f}};
    mesh.indices = {0, 1, 2};
    for (std::uint32_t i = 0; i < 200; ++i) {
        const float t = 0.1f + 0.004f * static_cast<float>(i);
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        // A segment (two coincident corners), a collinear triple, and a point.
        mesh.positions.push_back({t, 0.8f - t, 0.31f + 0.5f * t});
        mesh.positions.push_back({0.9f - t, t, 0.62f});
        mesh.positions.push_back({t, 0.3f, 0.2f});
        mesh.positions.push_back({t + 0.1f, 0.3f, 0.2f});
        mesh.positions.push_back({t + 0.05f, 0.3f, 0.2f});
        mesh.positions.push_back({0.5f, t, 0.9f - 0.5f * t});
        mesh.indices.insert(mesh.indices.end(), {base, base, base + 1, base + 2, base + 3, base + 4,
                                                 base + 5, base + 5, base + 5});
    }
    scene.meshes.push_back(std::move(mesh));
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 32);
    const std::vector<glm::ivec3> c = cgalConservativeVoxels(scene, grid);
    const VdbBracket bracket = openvdbBracket(scene, grid);
    EXPECT_GT(c.size(), 1000u);
    EXPECT_EQ(bracket.refined, c);
}

TEST(DegenerateReference, OverBudgetStructuresAreNamedBeforeTheyAreBuilt) {
    const Scene scene = tetrahedron();
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 128);  // 2 MiB byte masks
    const CpuWorkLimits limits(std::uint64_t{1} << 20, 0.0);
    EXPECT_NE(messageOf([&] {
                  cgalConservativeVoxels(scene, grid, nullptr, {}, limits);
              }).find("CGAL conservative set: the 128^3 voxel mask would need 2 MiB"),
              std::string::npos);
    EXPECT_NE(messageOf([&] {
                  cgalSolidVoxels(scene, grid, nullptr, {}, nullptr, limits);
              }).find("CGAL solid set: the 128^3 voxel mask would need 2 MiB"),
              std::string::npos);
    EXPECT_NE(messageOf([&] {
                  openvdbBracket(scene, grid, limits);
              }).find("OpenVDB distance bracket: the distance field's narrow band"),
              std::string::npos);
    // A large triangle soup: CGAL's solid structures are refused per mesh.
    Scene many = tetrahedron();
    for (int i = 0; i < 2000; ++i)
        many.meshes[0].indices.insert(many.meshes[0].indices.end(), {0, 2, 1});
    const VoxelGridMap small = VoxelGridMap::around(scene.bounds(), 8);
    EXPECT_NE(messageOf([&] { cgalSolidVoxels(many, small, nullptr, {}, nullptr, limits); })
                  .find("CGAL's soup, orientation maps, surface mesh and AABB tree of mesh "
                        "'tetrahedron' (2004 triangles"),
              std::string::npos);
}

TEST(DegenerateReference, WorkPastTheDeadlineStopsWithTheStage) {
    const Scene scene = tetrahedron();
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 32);
    const CpuWorkLimits limits(std::uint64_t{256} << 20, 1e-6);
    while (!limits.timeExceeded()) {
    }
    EXPECT_NE(messageOf([&] {
                  openvdbBracket(scene, grid, limits);
              }).find("reached in OpenVDB distance bracket"),
              std::string::npos);
    EXPECT_NE(messageOf([&] {
                  cgalSolidVoxels(scene, grid, nullptr, {}, nullptr, limits);
              }).find("reached in CGAL solid set"),
              std::string::npos);
    std::vector<std::uint64_t> voxels(5000);
    for (std::size_t i = 0; i < voxels.size(); ++i)
        voxels[i] = i;
    EXPECT_NE(messageOf([&] {
                  closestSurfaceAttributes(scene, grid, voxels, {}, limits);
              }).find("reached in surface attribute reference"),
              std::string::npos);
}

}  // namespace
}  // namespace svogi
