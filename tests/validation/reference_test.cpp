// The CGAL and OpenVDB references (validation/) against each other, against a vertex-based
// sanity check that depends on neither, and against a hand-made cube whose voxel sets are
// known analytically. Prints the table of set sizes and times for docs/validation.md.

#include "validation/cgal_reference.hpp"
#include "validation/openvdb_reference.hpp"

#include "core/error.hpp"
#include "core/io/scene_loader.hpp"
#include "tests/test_meshes.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace svogi {
namespace {

using VoxelList = std::vector<glm::ivec3>;

bool isSubset(const VoxelList& small, const VoxelList& large) {
    return std::includes(large.begin(), large.end(), small.begin(), small.end(), voxelIndexLess);
}

bool isSorted(const VoxelList& voxels) {
    return std::adjacent_find(voxels.begin(), voxels.end(), [](const auto& a, const auto& b) {
               return !voxelIndexLess(a, b);
           }) == voxels.end();
}

bool containsVoxel(const VoxelList& voxels, const glm::ivec3& v) {
    return std::binary_search(voxels.begin(), voxels.end(), v, voxelIndexLess);
}

// Rows of the table printed at the end of the run.
std::vector<std::string>& tableRows() {
    static std::vector<std::string> rows;
    return rows;
}

class TablePrinter : public ::testing::Environment {
  public:
    void TearDown() override {
        if (tableRows().empty())
            return;
        std::printf(
            "\n| mesh | N | |C| | |inner| | |outer| | |solid| | CGAL C (s) | "
            "CGAL solid (s) | VDB field (s) | VDB refine (s) |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
        for (const std::string& row : tableRows())
            std::printf("%s\n", row.c_str());
        std::fflush(stdout);
    }
};
const auto* const kTablePrinter = ::testing::AddGlobalTestEnvironment(new TablePrinter);

class ReferenceOnMesh : public ::testing::TestWithParam<std::tuple<const char*, int>> {};

TEST_P(ReferenceOnMesh, CgalAndOpenVdbAgree) {
    const auto [name, resolution] = GetParam();
    const std::filesystem::path path = test::testMeshPath(name);
    SVOGI_SKIP_IF_MISSING_DATA(path);
    const Scene scene = loadScene(path);
    const VoxelGridMap map = VoxelGridMap::around(scene.bounds(), resolution);

    double conservativeSeconds = 0.0;
    const VoxelList c = cgalConservativeVoxels(scene, map, &conservativeSeconds);
    ASSERT_FALSE(c.empty());
    EXPECT_TRUE(isSorted(c));
    for (const glm::ivec3& v : c)
        ASSERT_TRUE(map.contains(v));

    // Independent of both references: a vertex lies in the closed box of the voxel holding it.
    size_t missingVertices = 0;
    for (const Mesh& mesh : scene.meshes)
        for (uint32_t index : mesh.indices)
            if (!containsVoxel(c, map.voxelOf(glm::dvec3(mesh.positions[index]))))
                ++missingVertices;
    EXPECT_EQ(missingVertices, 0u);

    const VdbBracket vdb = openvdbBracket(scene, map);
    EXPECT_TRUE(isSorted(vdb.inner));
    EXPECT_TRUE(isSorted(vdb.outer));
    EXPECT_TRUE(isSubset(vdb.inner, c)) << "{d <= h/2} is not inside C";
    EXPECT_TRUE(isSubset(c, vdb.outer)) << "C is not inside {d <= sqrt(3)/2 h}";
    EXPECT_EQ(vdb.refined.size(), c.size());
    EXPECT_TRUE(vdb.refined == c) << "the refined OpenVDB band differs from C";

    // The solid reference, where the mesh has an inside. Its voxels outside C have their whole
    // box inside the mesh, so their face neighbours are solid or in C, and none touches the
    // grid's boundary (the grid is padded).
    double solidSeconds = -1.0;
    std::string solidCount = "open";
    try {
        const VoxelList solid = cgalSolidVoxels(scene, map, &solidSeconds);
        solidCount = std::to_string(solid.size());
        EXPECT_FALSE(solid.empty());
        EXPECT_TRUE(isSorted(solid));
        const int n = map.resolution();
        for (const glm::ivec3& v : solid) {
            ASSERT_TRUE(glm::all(glm::greaterThan(v, glm::ivec3(0))) &&
                        glm::all(glm::lessThan(v, glm::ivec3(n - 1))))
                << "solid voxel on the grid boundary";
            if (containsVoxel(c, v))
                continue;
            for (int axis = 0; axis < 3; ++axis)
                for (int step : {-1, 1}) {
                    glm::ivec3 w = v;
                    w[axis] += step;
                    ASSERT_TRUE(containsVoxel(solid, w) || containsVoxel(c, w))
                        << "solid voxel " << v.x << "," << v.y << "," << v.z
                        << " has an outside neighbour";
                }
        }
    } catch (const Error& error) {
        EXPECT_NE(error.message().find("open mesh: no solid reference"), std::string::npos)
            << error.what();
        std::printf("%s: %s\n", name, error.what());
    }

    const std::string row = fmt::format(
        "| {} | {} | {} | {} | {} | {} | {:.3f} | {} | {:.3f} | {:.3f} |", name, resolution,
        c.size(), vdb.inner.size(), vdb.outer.size(), solidCount, conservativeSeconds,
        solidSeconds < 0.0 ? std::string("-") : fmt::format("{:.3f}", solidSeconds),
        vdb.fieldSeconds, vdb.refineSeconds);
    tableRows().push_back(row);
    std::printf("%s\n", row.c_str());
    RecordProperty("conservative", static_cast<int>(c.size()));
    RecordProperty("inner", static_cast<int>(vdb.inner.size()));
    RecordProperty("outer", static_cast<int>(vdb.outer.size()));
    RecordProperty("solid", solidCount);
    RecordProperty("cgal_conservative_s", fmt::format("{:.3f}", conservativeSeconds));
    RecordProperty("cgal_solid_s", fmt::format("{:.3f}", solidSeconds));
    RecordProperty("vdb_field_s", fmt::format("{:.3f}", vdb.fieldSeconds));
    RecordProperty("vdb_refine_s", fmt::format("{:.3f}", vdb.refineSeconds));
}

INSTANTIATE_TEST_SUITE_P(Meshes, ReferenceOnMesh, test::testMeshParameters(),
                         test::testMeshParameterName);

// A closed cube of side 2.5 h spanning grid coordinates [4.25, 6.75] on every axis of a 16^3
// grid with h = 1/4 (all coordinates exact in float): its surface meets the voxels 4..6 on
// each axis except the middle one, whose box [5, 6]^3 lies strictly inside; the centres
// i + 1/2 inside it are those of voxels 4..6.
Scene makeCube(const VoxelGridMap& map) {
    Scene scene;
    scene.name = "cube";
    scene.materials.emplace_back();
    Mesh mesh;
    mesh.name = "cube";
    const double lo = 4.25, hi = 6.75;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 g((corner & 1) ? hi : lo, (corner & 2) ? hi : lo, (corner & 4) ? hi : lo);
        mesh.positions.push_back(glm::vec3(map.toWorld(g)));
    }
    // Outward-facing quads (corner bit 0 = x, 1 = y, 2 = z), two triangles each.
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads)
        for (int index : {q[0], q[1], q[2], q[0], q[2], q[3]})
            mesh.indices.push_back(static_cast<uint32_t>(index));
    scene.meshes.push_back(mesh);
    return scene;
}

VoxelList voxelsWhere(const VoxelGridMap& map, auto predicate) {
    VoxelList voxels;
    for (uint64_t index = 0; index < map.voxelCount(); ++index) {
        const glm::ivec3 v = map.voxelFromLinearIndex(index);
        if (predicate(v))
            voxels.push_back(v);
    }
    return voxels;
}

TEST(CgalReference, CubeGivesTheAnalyticVoxelSets) {
    const VoxelGridMap map(glm::dvec3(-1.0), 0.25, 16);
    const Scene cube = makeCube(map);
    const auto inBlock = [](const glm::ivec3& v, int lo, int hi) {
        return glm::all(glm::greaterThanEqual(v, glm::ivec3(lo))) &&
               glm::all(glm::lessThanEqual(v, glm::ivec3(hi)));
    };
    const VoxelList expectedSurface = voxelsWhere(
        map, [&](const glm::ivec3& v) { return inBlock(v, 4, 6) && v != glm::ivec3(5); });
    const VoxelList expectedSolid =
        voxelsWhere(map, [&](const glm::ivec3& v) { return inBlock(v, 4, 6); });
    EXPECT_EQ(expectedSurface.size(), 26u);
    EXPECT_TRUE(cgalConservativeVoxels(cube, map) == expectedSurface);
    EXPECT_TRUE(cgalSolidVoxels(cube, map) == expectedSolid);

    // OpenVDB: the inner band is C here (every voxel of C has its centre within h/4 of a face);
    // the outer band adds the 9 voxels in front of each face, at distance 3h/4.
    const VdbBracket vdb = openvdbBracket(cube, map);
    EXPECT_TRUE(vdb.inner == expectedSurface);
    EXPECT_EQ(vdb.outer.size(), 26u + 6u * 9u);
    EXPECT_TRUE(vdb.refined == expectedSurface);
}

// CGAL's *-shuffled meshes: closed, manifold, faces oriented at random. The inside is the same
// as the consistently oriented cube's, so the reference orients the soup and says it did.
TEST(CgalReference, InconsistentlyOrientedClosedMeshIsReoriented) {
    const VoxelGridMap map(glm::dvec3(-1.0), 0.25, 16);
    const Scene cube = makeCube(map);
    Scene shuffled = cube;
    std::vector<uint32_t>& indices = shuffled.meshes[0].indices;
    for (size_t t = 0; t < indices.size() / 3; t += 2)  // flip every other triangle
        std::swap(indices[3 * t + 1], indices[3 * t + 2]);
    SolidSetNotes notes;
    EXPECT_TRUE(cgalSolidVoxels(shuffled, map, nullptr, {}, &notes) == cgalSolidVoxels(cube, map));
    EXPECT_EQ(notes.reorientedMeshes, std::vector<std::string>{"cube"});
    // All faces inward is consistent: nothing to re-orient, and the same inside.
    Scene inverted = cube;
    for (size_t t = 0; t < inverted.meshes[0].indices.size() / 3; ++t)
        std::swap(inverted.meshes[0].indices[3 * t + 1], inverted.meshes[0].indices[3 * t + 2]);
    notes = {};
    EXPECT_TRUE(cgalSolidVoxels(inverted, map, nullptr, {}, &notes) == cgalSolidVoxels(cube, map));
    EXPECT_TRUE(notes.reorientedMeshes.empty());
}

// Two cubes that share one edge (four faces on it): closed, but not manifold however it is
// oriented, so it has no well-defined inside and stays refused.
TEST(CgalReference, NonManifoldClosedSoupIsRefused) {
    const VoxelGridMap map(glm::dvec3(-1.0), 0.25, 16);
    Scene scene = makeCube(map);
    Mesh& mesh = scene.meshes[0];
    const Mesh first = mesh;
    // The second cube is the first moved by its edge length along +x and +y, so its edge
    // (x lo, y lo) is the first cube's edge (x hi, y hi): corners 0 and 4 of the second are
    // corners 3 and 7 of the first.
    const glm::vec3 shift = first.positions[3] - first.positions[0];
    std::vector<uint32_t> remap(8);
    for (uint32_t c = 0; c < 8; ++c) {
        if (c == 0 || c == 4) {
            remap[c] = c + 3;
            continue;
        }
        remap[c] = static_cast<uint32_t>(mesh.positions.size());
        mesh.positions.push_back(first.positions[c] + shift);
    }
    for (uint32_t index : first.indices)
        mesh.indices.push_back(remap[index]);
    try {
        cgalSolidVoxels(scene, map);
        FAIL() << "a non-manifold soup gave a solid set";
    } catch (const Error& error) {
        EXPECT_NE(error.message().find("not a manifold polygon mesh"), std::string::npos)
            << error.message();
    }
}

TEST(CgalReference, OpenMeshHasNoSolidReference) {
    const VoxelGridMap map(glm::dvec3(-1.0), 0.25, 16);
    Scene cube = makeCube(map);
    cube.meshes[0].indices.resize(cube.meshes[0].indices.size() - 3);  // drop one triangle
    try {
        cgalSolidVoxels(cube, map);
        FAIL() << "an open mesh gave a solid set";
    } catch (const Error& error) {
        EXPECT_NE(error.message().find("open mesh: no solid reference"), std::string::npos);
        EXPECT_NE(error.message().find("'cube'"), std::string::npos);
    }
}

}  // namespace
}  // namespace svogi
