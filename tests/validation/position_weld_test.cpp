// The position weld (validation/position_weld.hpp) and CGAL's solid set on meshes as exporters
// write them: a unit cube split into 24 vertices (4 per face, as glTF exporters split corners
// by normal) is closed once welded and has exactly the solid set of the 8-vertex cube, which is
// the set of voxel centres strictly inside [0, 1]^3 counted directly; the same cube with one
// face missing stays open; faces that become degenerate once welded are left out; and two
// closed shells that touch at a corner keep the solid set they had as indexed.
#include "validation/position_weld.hpp"
#include "validation/cgal_reference.hpp"

#include "core/error.hpp"
#include "core/reference/cpu_work_limits.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace svogi {
namespace {

// The cube [lo, lo + 1]^3's outward faces as corner quads (corner bit 0 = x, 1 = y, 2 = z).
constexpr int kQuads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                              {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};

glm::vec3 corner(int c, glm::vec3 lo) {
    return lo + glm::vec3((c & 1) ? 1.0f : 0.0f, (c & 2) ? 1.0f : 0.0f, (c & 4) ? 1.0f : 0.0f);
}

// The cube with its 8 corners shared by the faces, `faces` of the 6 faces written.
Mesh sharedCube(glm::vec3 lo = glm::vec3(0.0f), int faces = 6) {
    Mesh mesh;
    mesh.name = "cube";
    for (int c = 0; c < 8; ++c)
        mesh.positions.push_back(corner(c, lo));
    for (int f = 0; f < faces; ++f)
        for (int i : {0, 1, 2, 0, 2, 3})
            mesh.indices.push_back(static_cast<std::uint32_t>(kQuads[f][i]));
    return mesh;
}

// The same cube as an exporter writes it: each face its own 4 vertices.
Mesh splitCube(glm::vec3 lo = glm::vec3(0.0f), int faces = 6) {
    Mesh mesh;
    mesh.name = "cube";
    for (int f = 0; f < faces; ++f) {
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        for (int c : kQuads[f])
            mesh.positions.push_back(corner(c, lo));
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
            mesh.indices.push_back(base + i);
    }
    return mesh;
}

Scene sceneOf(std::vector<Mesh> meshes) {
    Scene scene;
    scene.name = "cube";
    scene.source = "cube.gltf";
    scene.materials.emplace_back();
    scene.meshes = std::move(meshes);
    return scene;
}

std::string solidError(const Scene& scene, const VoxelGridMap& map) {
    try {
        cgalSolidVoxels(scene, map);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(PositionWeld, SplitCubeWeldsToItsCornersInFirstVertexOrder) {
    const Mesh split = splitCube();
    ASSERT_EQ(split.positions.size(), 24u);
    const WeldedPositions w = weldEqualPositions(split.positions, CpuWorkLimits::defaults(), "t");
    ASSERT_EQ(w.positions.size(), 8u);
    ASSERT_EQ(w.indexOf.size(), 24u);
    for (std::size_t v = 0; v < split.positions.size(); ++v)
        EXPECT_EQ(w.positions[w.indexOf[v]], split.positions[v]) << v;
    // Face 0 is corners 0, 2, 3, 1: its vertices come first, in that order.
    EXPECT_EQ(w.positions[0], corner(0, glm::vec3(0.0f)));
    EXPECT_EQ(w.positions[1], corner(2, glm::vec3(0.0f)));
    EXPECT_EQ(w.indexOf[0], 0u);
    EXPECT_EQ(w.indexOf[3], 3u);
}

TEST(PositionWeld, OnlyBitEqualPositionsWeldWithSignedZerosEqual) {
    const float next = std::nextafter(1.0f, 2.0f);
    const std::vector<glm::vec3> positions = {
        {0.0f, 1.0f, 0.0f}, {-0.0f, 1.0f, -0.0f}, {0.0f, next, 0.0f}, {0.0f, 1.0f, 0.0f}};
    const WeldedPositions w = weldEqualPositions(positions, CpuWorkLimits::defaults(), "t");
    EXPECT_EQ(w.positions.size(), 2u);
    EXPECT_EQ(w.indexOf, (std::vector<std::uint32_t>{0, 0, 1, 0}));
}

TEST(PositionWeld, ItsMemoryIsCheckedFirst) {
    const std::vector<glm::vec3> positions(100, glm::vec3(1.0f));
    const CpuWorkLimits limits(1000, 0.0);  // 100 vertices need 2000 bytes
    try {
        weldEqualPositions(positions, limits, "CGAL solid set: mesh 'm'");
        FAIL() << "no CpuLimitError";
    } catch (const CpuLimitError& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "CGAL solid set: mesh 'm': the position weld of 100 vertices would need"),
                  std::string::npos)
            << e.what();
    }
}

TEST(SolidSetWeld, SplitCubeHasTheSolidSetOfTheSharedCube) {
    const Scene shared = sceneOf({sharedCube()});
    const Scene split = sceneOf({splitCube()});
    const VoxelGridMap map = VoxelGridMap::around(shared.bounds(), 16);
    SolidSetNotes sharedNotes, splitNotes;
    const std::vector<glm::ivec3> expected =
        cgalSolidVoxels(shared, map, nullptr, {}, &sharedNotes);
    const std::vector<glm::ivec3> welded = cgalSolidVoxels(split, map, nullptr, {}, &splitNotes);
    EXPECT_EQ(welded, expected);
    // Independently of CGAL: the voxels whose centre is strictly inside the unit cube.
    std::vector<glm::ivec3> inside;
    for (std::uint64_t index = 0; index < map.voxelCount(); ++index) {
        const glm::ivec3 v = map.voxelFromLinearIndex(index);
        const glm::dvec3 c = map.voxelCenter(v);
        if (glm::all(glm::greaterThan(c, glm::dvec3(0.0))) &&
            glm::all(glm::lessThan(c, glm::dvec3(1.0))))
            inside.push_back(v);
    }
    EXPECT_GT(inside.size(), 500u);
    EXPECT_EQ(welded, inside);
    EXPECT_TRUE(sharedNotes.weldedMeshes.empty());
    ASSERT_EQ(splitNotes.weldedMeshes.size(), 1u);
    EXPECT_EQ(splitNotes.weldedMeshes[0].mesh, "cube");
    EXPECT_EQ(splitNotes.weldedMeshes[0].vertices, 24u);
    EXPECT_EQ(splitNotes.weldedMeshes[0].positions, 8u);
    EXPECT_TRUE(splitNotes.reorientedMeshes.empty());
}

TEST(SolidSetWeld, SplitCubeWithoutAFaceStaysOpen) {
    const Scene open = sceneOf({splitCube(glm::vec3(0.0f), 5)});
    const VoxelGridMap map = VoxelGridMap::around(open.bounds(), 16);
    const std::string message = solidError(open, map);
    EXPECT_NE(message.find("mesh 'cube' of cube.gltf: open mesh: no solid reference (it has "
                           "border edges)"),
              std::string::npos)
        << message;
    EXPECT_EQ(solidError(sceneOf({sharedCube(glm::vec3(0.0f), 5)}), map), message);
}

// Holes whose rims touch at a corner once welded (as in elephant-with-holes.off): open and,
// welded, also non-manifold there. Border edges are the reason given.
TEST(SolidSetWeld, HolesTouchingAtACornerAreReportedAsBorderEdges) {
    Mesh mesh;
    mesh.name = "cube";
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {-1, 0, 0}, {0, 0, 1}};
    mesh.indices = {0, 1, 2, 3, 4, 5};
    const Scene scene = sceneOf({mesh});
    const std::string message = solidError(scene, VoxelGridMap::around(scene.bounds(), 8));
    EXPECT_NE(message.find("open mesh: no solid reference (it has border edges)"),
              std::string::npos)
        << message;
}

// Corners written twice at one position, and a face through two such copies: zero area once
// welded, so left out as a repeated index is (the closed cube's set is unchanged).
TEST(SolidSetWeld, FacesDegenerateOnceWeldedAreLeftOut) {
    Mesh mesh = splitCube();
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.push_back(corner(0, glm::vec3(0.0f)));
    mesh.positions.push_back(corner(0, glm::vec3(0.0f)));
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, 5});
    const Scene scene = sceneOf({mesh});
    const VoxelGridMap map = VoxelGridMap::around(scene.bounds(), 16);
    SolidSetNotes notes;
    EXPECT_EQ(cgalSolidVoxels(scene, map, nullptr, {}, &notes),
              cgalSolidVoxels(sceneOf({sharedCube()}), map));
    ASSERT_EQ(notes.weldedMeshes.size(), 1u);
    EXPECT_EQ(notes.weldedMeshes[0].vertices, 26u);
    EXPECT_EQ(notes.weldedMeshes[0].positions, 8u);
}

// Two shared-vertex cubes in one mesh that touch at one corner: closed and manifold as indexed,
// and welded that corner is non-manifold. The soup as indexed is used, as before the weld.
TEST(SolidSetWeld, ShellsTouchingAtACornerKeepTheirSolidSetAsIndexed) {
    Mesh mesh = sharedCube();
    const Mesh second = sharedCube(glm::vec3(1.0f));
    for (std::uint32_t index : second.indices)
        mesh.indices.push_back(index + 8);
    mesh.positions.insert(mesh.positions.end(), second.positions.begin(), second.positions.end());
    const Scene touching = sceneOf({mesh});
    const VoxelGridMap map = VoxelGridMap::around(touching.bounds(), 16);
    SolidSetNotes notes;
    const std::vector<glm::ivec3> voxels = cgalSolidVoxels(touching, map, nullptr, {}, &notes);
    EXPECT_EQ(voxels, cgalSolidVoxels(sceneOf({sharedCube(), second}), map));
    EXPECT_GT(voxels.size(), 100u);
    // The weld joins the corner (16 -> 15 positions), yet no weld is noted: the soup as
    // indexed gave the set.
    EXPECT_EQ(weldEqualPositions(mesh.positions, CpuWorkLimits::defaults(), "t").positions.size(),
              15u);
    EXPECT_TRUE(notes.weldedMeshes.empty());
}

}  // namespace
}  // namespace svogi
