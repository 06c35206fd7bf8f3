// Triangle strips and fans: triangleListIndices against the formulas of glTF 2.0, 3.7.2.1
// written out by hand, and loadGltf on strip and fan files whose triangles must all face +z
// (counter-clockwise seen from +z) and cover the known area.

#include "core/io/gltf_topology.hpp"
#include "core/io/scene_loader.hpp"
#include "gltf_test_builder.hpp"

#include <gtest/gtest.h>

namespace svogi {
namespace {

using namespace test;

using Indices = std::vector<uint32_t>;

TEST(GltfTopology, TrianglesAreKeptAsTheyAre) {
    EXPECT_EQ(triangleListIndices(4, {0, 1, 2, 2, 1, 3}), (Indices{0, 1, 2, 2, 1, 3}));
}

TEST(GltfTopology, StripTriangleIFollowsTheSpecsWindingRule) {
    // p_i = {v_i, v_(i+1+i%2), v_(i+2-i%2)}: {10,11,12}, {11,13,12}, {12,13,14}, {13,15,14}.
    EXPECT_EQ(triangleListIndices(5, {10, 11, 12, 13, 14, 15}),
              (Indices{10, 11, 12, 11, 13, 12, 12, 13, 14, 13, 15, 14}));
}

TEST(GltfTopology, FanTriangleIIsNextTwoAndTheFirst) {
    // p_i = {v_(i+1), v_(i+2), v_0}.
    EXPECT_EQ(triangleListIndices(6, {7, 8, 9, 10, 11}), (Indices{8, 9, 7, 9, 10, 7, 10, 11, 7}));
}

TEST(GltfTopology, StitchingTrianglesOfAStripAreLeftOut) {
    // Two strips {0,1,2,3} and {4,5,6,7} joined by repeating 3 and 4.
    EXPECT_EQ(triangleListIndices(5, {0, 1, 2, 3, 3, 4, 4, 5, 6, 7}),
              (Indices{0, 1, 2, 1, 3, 2, 4, 5, 6, 5, 7, 6}));
}

TEST(GltfTopology, FewerThanThreeVerticesAndNonTriangleModesGiveNoTriangles) {
    EXPECT_TRUE(triangleListIndices(5, {0, 1}).empty());
    EXPECT_TRUE(triangleListIndices(6, {}).empty());
    for (const int mode : {0, 1, 2, 3, 7, -1})
        EXPECT_TRUE(triangleListIndices(mode, {0, 1, 2, 3}).empty()) << mode;
    EXPECT_TRUE(isTriangleMode(5) && isTriangleMode(6) && isTriangleMode(4));
    EXPECT_FALSE(isTriangleMode(3));
    EXPECT_EQ(gltfModeName(6), "TRIANGLE_FAN");
    EXPECT_EQ(gltfModeName(9), "unknown mode 9");
}

// Every triangle's geometric normal is +z, and the areas add up to `area`.
void expectFacingPlusZ(const Mesh& m, float area) {
    ASSERT_EQ(m.indices.size() % 3, 0u);
    float total = 0.0f;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                        c = m.positions[m.indices[t + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        EXPECT_GT(n.z, 0.0f) << "triangle " << t / 3 << " faces away";
        EXPECT_NEAR(n.x, 0.0f, 1e-6f);
        EXPECT_NEAR(n.y, 0.0f, 1e-6f);
        total += 0.5f * glm::length(n);
    }
    EXPECT_NEAR(total, area, 1e-5f);
}

TEST(LoadGltf, NonIndexedStripBecomesCounterClockwiseTriangles) {
    // A 3x1 band of unit squares as one strip, top and bottom vertices in turn: 8 vertices,
    // 6 triangles, area 3.
    GltfBuilder b =
        triangleScene({0, 1, 0, 0, 0, 0, 1, 1, 0, 1, 0, 0, 2, 1, 0, 2, 0, 0, 3, 1, 0, 3, 0, 0}, {});
    b.doc["meshes"][0]["primitives"][0]["mode"] = 5;
    const TempDir dir;
    const Scene s = loadGltf(b.writeDataUri(dir, "strip.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].indices.size(), 18u);
    expectFacingPlusZ(s.meshes[0], 3.0f);
}

TEST(LoadGltf, IndexedFanBecomesCounterClockwiseTriangles) {
    // A unit square as a fan around its centre (vertex 4), the rim counter-clockwise and
    // closed by repeating its first vertex: 4 triangles of area 1/4.
    GltfBuilder b =
        triangleScene({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5f, 0.5f, 0}, {4, 0, 1, 2, 3, 0});
    b.doc["meshes"][0]["primitives"][0]["mode"] = 6;
    const TempDir dir;
    const Scene s = loadGltf(b.writeDataUri(dir, "fan.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].indices, (Indices{0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4}));
    expectFacingPlusZ(s.meshes[0], 1.0f);
}

TEST(LoadGltf, MirroredStripStillFacesItsNormals) {
    // Under a mirror the strip's triangles turn, as triangles do (3.7.4): seen from +z they
    // are clockwise after x -> -x, so the loader swaps them back to counter-clockwise.
    GltfBuilder b = triangleScene({0, 1, 0, 0, 0, 0, 1, 1, 0, 1, 0, 0}, {});
    b.doc["meshes"][0]["primitives"][0]["mode"] = 5;
    b.doc["nodes"][0]["scale"] = {-1, 1, 1};
    const TempDir dir;
    const Scene s = loadGltf(b.writeDataUri(dir, "mirror-strip.gltf"));
    expectFacingPlusZ(s.meshes[0], 1.0f);
}

TEST(LoadGltf, AllPointAndLinePrimitivesAreRefusedNamingTheirModes) {
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
    json prim = b.doc["meshes"][0]["primitives"][0];
    prim["mode"] = 0;
    json strip = prim;
    strip["mode"] = 3;
    b.doc["meshes"][0]["primitives"] = json::array({prim, strip});
    const TempDir dir;
    const fs::path path = b.writeDataUri(dir, "points.gltf");
    CapturedLog log;
    expectError([&] { loadGltf(path); },
                {path.string(), "no triangles", "2 primitives are all POINTS or LINE_STRIP"});
    EXPECT_EQ(log.linesWith("it is skipped"), 2u) << log.text();
}

}  // namespace
}  // namespace svogi
