// auditGeometry and checkGeometry (core/scene/geometry_audit.hpp): each kind of degenerate triangle
// counts, thin or tiny triangles that float32 positions hold do not, duplicates are found in
// any vertex order and across meshes, and a scene of only degenerate triangles is refused.
#include "core/scene/geometry_audit.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace svogi {
namespace {

Mesh meshOf(std::vector<glm::vec3> positions, std::vector<uint32_t> indices) {
    Mesh m;
    m.positions = std::move(positions);
    m.indices = std::move(indices);
    return m;
}

Scene sceneOf(std::vector<Mesh> meshes) {
    Scene s;
    s.name = "audit";
    s.source = "/data/audit.obj";
    s.materials.push_back({.name = "white"});
    s.meshes = std::move(meshes);
    return s;
}

const glm::vec3 kA{0, 0, 0}, kB{1, 0, 0}, kC{0, 1, 0}, kD{0, 0, 1};

TEST(GeometryAudit, EachDegenerateKindCounts) {
    // Collinear: the midpoint of a-b, exactly representable.
    const Scene s = sceneOf({meshOf({kA, kB, kC, {0.5f, 0, 0}, {2, 0, 0}},
                                    {0, 1, 2,      // a surface
                                     0, 0, 2,      // repeated index
                                     0, 2, 2,      // repeated index, other place
                                     0, 1, 3,      // collinear (a, b, their midpoint)
                                     0, 4, 1})});  // collinear, the middle vertex last
    const GeometryAudit a = auditGeometry(s);
    EXPECT_EQ(a.triangles, 5u);
    EXPECT_EQ(a.degenerate, 4u);
    EXPECT_EQ(a.repeatedIndex, 2u);
    EXPECT_EQ(a.duplicate, 0u);
    EXPECT_FALSE(a.allDegenerate());
}

TEST(GeometryAudit, CoincidentVerticesAreDegenerate) {
    // Distinct indices, equal positions (an OBJ that repeats a `v` line), and -0 equal to +0.
    EXPECT_TRUE(isDegenerateTriangle(kA, kB, kB));
    EXPECT_TRUE(isDegenerateTriangle(kC, kC, kC));
    EXPECT_TRUE(isDegenerateTriangle({-0.0f, 0, 0}, kB, kA));
}

TEST(GeometryAudit, CollinearWithinOneFloatStepIsDegenerate) {
    // At 1000 m floats are 2^-14 m (6.1e-5 m) apart: a vertex one step off the line through
    // two others 1 m apart cannot be told from a point on it.
    const float step = std::nextafter(0.0f + 1000.0f, 2000.0f) - 1000.0f;
    EXPECT_TRUE(isDegenerateTriangle({1000, 1000, 0}, {1001, 1000, 0}, {1000.5f, 1000 + step, 0}));
    // Four steps off is a (very thin) surface.
    EXPECT_FALSE(
        isDegenerateTriangle({1000, 1000, 0}, {1001, 1000, 0}, {1000.5f, 1000 + 4 * step, 0}));
}

TEST(GeometryAudit, ThinAndTinyTrianglesAreSurfaces) {
    // A sliver 1 m long and 0.1 mm high: floats near 1 are 1.2e-7 apart.
    EXPECT_FALSE(isDegenerateTriangle(kA, kB, {0.5f, 1e-4f, 0}));
    // A needle: one edge of 10 um, the others 10 m (floats near 10 are 9.5e-7 apart).
    EXPECT_FALSE(isDegenerateTriangle(kA, {1e-5f, 0, 0}, {0, 10, 0}));
    // A triangle 1 nm across near the origin (the test is relative to where it lies).
    EXPECT_FALSE(isDegenerateTriangle(1e-9f * kA, 1e-9f * kB, 1e-9f * kC));
    const Scene s = sceneOf({meshOf({kA, kB, {0.5f, 1e-4f, 0}}, {0, 1, 2})});
    EXPECT_EQ(auditGeometry(s).degenerate, 0u);
}

TEST(GeometryAudit, DuplicatesInAnyOrderAndAcrossMeshes) {
    const Scene s = sceneOf({
        meshOf({kA, kB, kC, kD}, {0, 1, 2,    // the original
                                  1, 2, 0,    // rotated
                                  2, 1, 0,    // reversed (the other side of the same surface)
                                  0, 1, 3}),  // another triangle sharing an edge: not a duplicate
        meshOf({kC, kA, kB}, {0, 1, 2}),      // the same positions in another mesh
    });
    const GeometryAudit a = auditGeometry(s);
    EXPECT_EQ(a.triangles, 5u);
    EXPECT_EQ(a.degenerate, 0u);
    EXPECT_EQ(a.duplicate, 3u);
}

TEST(GeometryAudit, DegenerateTrianglesAreNotAlsoDuplicates) {
    const Scene s = sceneOf({meshOf({kA, kB, kC}, {0, 1, 2, 0, 0, 1, 0, 0, 1})});
    const GeometryAudit a = auditGeometry(s);
    EXPECT_EQ(a.degenerate, 2u);
    EXPECT_EQ(a.duplicate, 0u);
}

TEST(GeometryAudit, AllDegenerateSceneIsRefusedNamingTheFile) {
    const Scene s = sceneOf({meshOf({kA, kB}, {0, 0, 1})});
    const GeometryAudit a = auditGeometry(s);
    EXPECT_TRUE(a.allDegenerate());
    try {
        checkGeometry(s, a);
        FAIL() << "an all-degenerate scene was accepted";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("/data/audit.obj"), std::string::npos) << what;
        EXPECT_NE(what.find("all 1 triangles are degenerate"), std::string::npos) << what;
    }
    // One surface is enough to render.
    const Scene some = sceneOf({meshOf({kA, kB, kC}, {0, 0, 1, 0, 1, 2})});
    EXPECT_NO_THROW(checkGeometry(some, auditGeometry(some)));
}

}  // namespace
}  // namespace svogi

namespace svogi {
namespace {

// Exact repeats are left out of what is drawn: the same indices in the same cyclic order
// (rotated), not the other winding, and every first occurrence is kept in its place.
TEST(GeometryAudit, IndicesWithoutRepeatsDropsOnlyExactRepeats) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.indices = {0, 1, 2,   // kept
                 1, 2, 0,   // the same triangle rotated: a repeat
                 0, 1, 2,   // a repeat
                 2, 1, 0,   // the other winding: kept
                 0, 1, 3,   // another triangle: kept
                 3, 0, 1};  // it rotated: a repeat
    std::size_t repeats = 99;
    const std::vector<std::uint32_t> kept = indicesWithoutRepeats(m, repeats);
    EXPECT_EQ(repeats, 3u);
    EXPECT_EQ(kept, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 0, 0, 1, 3}));

    // One face written 5,001 times (the command-level fuzz's slow finding) is drawn once.
    Mesh many;
    many.positions = m.positions;
    for (int k = 0; k < 5001; ++k)
        many.indices.insert(many.indices.end(), {0, 1, 2});
    EXPECT_EQ(indicesWithoutRepeats(many, repeats).size(), 3u);
    EXPECT_EQ(repeats, 5000u);
}

}  // namespace
}  // namespace svogi
