// The solid set of a soup that CGAL can orient but that intersects itself: a triangle written
// twice is made by orient_polygon_soup into a closed, zero-volume pillow, on which
// orient_to_bound_a_volume (whose precondition is a surface free of self-intersections)
// crashed (the CLI fuzz, seed 11: tests/fuzz/regressions/cli/obj_duplicate_face_pillow_validate).
// It is refused with the reason; a closed, consistently oriented mesh is unaffected.
#include "validation/cgal_reference.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace svogi {
namespace {

Scene soup(std::vector<glm::vec3> positions, std::vector<std::uint32_t> indices) {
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

std::string solidError(const Scene& scene) {
    try {
        (void)cgalSolidVoxels(scene, VoxelGridMap::around(scene.bounds(), 16));
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(SelfIntersectingSolid, ATriangleWrittenTwiceIsRefusedNotCrashed) {
    const Scene twice = soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 0, 1, 2});
    const std::string error = solidError(twice);
    EXPECT_NE(error.find("no solid reference"), std::string::npos) << error;
    EXPECT_NE(error.find("intersect each other"), std::string::npos) << error;
}

TEST(SelfIntersectingSolid, AnInconsistentlyOrientedClosedMeshIsStillOriented) {
    // A tetrahedron with one face flipped: re-oriented, free of self-intersections, so it has
    // the solid set of the consistent one.
    const std::vector<glm::vec3> corners = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const Scene consistent = soup(corners, {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2});
    const Scene flipped = soup(corners, {0, 1, 2, 0, 1, 3, 1, 2, 3, 0, 3, 2});
    const VoxelGridMap grid = VoxelGridMap::around(consistent.bounds(), 16);
    SolidSetNotes notes;
    const std::vector<glm::ivec3> expected = cgalSolidVoxels(consistent, grid);
    EXPECT_FALSE(expected.empty());
    EXPECT_EQ(cgalSolidVoxels(flipped, grid, nullptr, {}, &notes), expected);
    EXPECT_EQ(notes.reorientedMeshes.size(), 1u);
}

}  // namespace svogi
