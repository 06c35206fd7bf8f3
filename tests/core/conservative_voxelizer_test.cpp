// The CPU references of core/reference/conservative_voxelizer.hpp: the triangle-box SAT on hand
// cases (touching at a corner, an edge, a face; near misses by 1e-6; separations that only an
// edge-cross axis finds; zero-area triangles), the 6-separating rule (hand cases for each of
// its terms: an axis-aligned, a 45-degree and a (1, 1, 1) plane, ties on the diamond's
// boundary, the one-sided edge tests) and the tie band.
#include "core/reference/conservative_voxelizer.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace svogi {
namespace {

const glm::dvec3 kMin(0.0), kMax(1.0);

double separation(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return triangleBoxSeparation(a, b, c, kMin, kMax);
}

TEST(TriangleBoxOverlap, TouchingAtACornerCounts) {
    EXPECT_EQ(separation({1, 1, 1}, {3, 2, 2}, {2, 3, 2}), 0.0);
    EXPECT_TRUE(triangleOverlapsBox({1, 1, 1}, {3, 2, 2}, {2, 3, 2}, kMin, kMax));
    // Moved away by 1e-6 along x: out of C, inside the tie bracket.
    const glm::dvec3 d(1e-6, 0, 0);
    const double s =
        separation(glm::dvec3(1, 1, 1) + d, glm::dvec3(3, 2, 2) + d, glm::dvec3(2, 3, 2) + d);
    EXPECT_GT(s, 0.0);
    EXPECT_LE(s, 1e-6);
    EXPECT_FALSE(triangleOverlapsBox(glm::dvec3(1, 1, 1) + d, glm::dvec3(3, 2, 2) + d,
                                     glm::dvec3(2, 3, 2) + d, kMin, kMax));
    EXPECT_TRUE(triangleOverlapsBox(glm::dvec3(1, 1, 1) + d, glm::dvec3(3, 2, 2) + d,
                                    glm::dvec3(2, 3, 2) + d, kMin, kMax, kConservativeTieBracket));
}

TEST(TriangleBoxOverlap, TouchingAlongAnEdgeCounts) {
    // In the plane y + z = 2, which meets the box only on its edge y = z = 1.
    EXPECT_EQ(separation({-0.5, 1, 1}, {1.5, 1, 1}, {0.5, 1.5, 0.5}), 0.0);
    const double s = separation({-0.5, 1 + 1e-6, 1}, {1.5, 1 + 1e-6, 1}, {0.5, 1.5 + 1e-6, 0.5});
    EXPECT_GT(s, 0.0);
    EXPECT_LT(s, 1e-6);
}

TEST(TriangleBoxOverlap, FaceOnTheBoxFaceCountsOnBothSides) {
    const glm::dvec3 a(0.2, 0.2, 1), b(0.8, 0.2, 1), c(0.5, 0.8, 1);
    EXPECT_TRUE(triangleOverlapsBox(a, b, c, {0, 0, 0}, {1, 1, 1}));
    EXPECT_TRUE(triangleOverlapsBox(a, b, c, {0, 0, 1}, {1, 1, 2}));
    EXPECT_FALSE(triangleOverlapsBox(a, b, c, {0, 0, 2}, {1, 1, 3}));
    // A near miss by 1e-6: separation 1e-6 on the z axis.
    const glm::dvec3 up(0, 0, 1e-6);
    EXPECT_NEAR(separation(a + up, b + up, c + up), 1e-6, 1e-15);
}

TEST(TriangleBoxOverlap, SeparationIsTheGrowthThatMakesThemMeet) {
    EXPECT_DOUBLE_EQ(separation({1.5, 0, 0}, {1.5, 1, 0}, {1.5, 0, 1}), 0.5);
    EXPECT_LT(separation({-1, 0.5, -1}, {2, 0.5, -1}, {0.5, 0.5, 2}), 0.0);  // crosses the box
}

TEST(TriangleBoxOverlap, EdgeCrossAxesSeparateWhatBoxAxesDoNot) {
    // Bounding boxes overlap, and the plane axis alone does not separate (the triangle is
    // vertical), but the edge (1, -1, 0) x z separates: x + y >= 2.1 on the triangle.
    EXPECT_GT(separation({2.1, 0, 0.5}, {0, 2.1, 0.5}, {1.05, 1.05, 0.9}), 0.0);
    EXPECT_LT(separation({1.1, 0, 0.5}, {0, 1.1, 0.5}, {0.55, 0.55, 0.9}), 0.0);
}

TEST(TriangleBoxOverlap, ZeroAreaTrianglesAreTheirPointsOrSegments) {
    EXPECT_LT(separation({0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}), 0.0);
    EXPECT_EQ(separation({1, 1, 1}, {1, 1, 1}, {1, 1, 1}), 0.0);  // a corner
    EXPECT_DOUBLE_EQ(separation({1.25, 0.5, 0.5}, {1.25, 0.5, 0.5}, {1.25, 0.5, 0.5}), 0.25);
    // Segments: x + y = 1.1 crosses the box, x + y = 2.1 passes the corner (1, 1) at a
    // distance, though its bounding box overlaps the box.
    EXPECT_LT(separation({1.5, -0.4, 0.5}, {-0.4, 1.5, 0.5}, {0.55, 0.55, 0.5}), 0.0);
    EXPECT_GT(separation({2.1, 0, 0.5}, {0, 2.1, 0.5}, {1.05, 1.05, 0.5}), 0.0);
}

// The thin set of Schwarz and Seidel 2010 (see the header): voxel (0, 0, 0) has centre
// (1/2, 1/2, 1/2) and inner diamond |x - 1/2| + |y - 1/2| + |z - 1/2| <= 1/2.
TEST(SixSeparatingSet, AxisAlignedPlaneMeetsTheDiamondBetweenItsTopAndBottomCorners) {
    // A large triangle in the plane z = c: in the set for |c - 1/2| <= 1/2, ties included.
    const auto flat = [](double z, const glm::ivec3& v) {
        return inSixSeparatingSet({-5, -5, z}, {10, -5, z}, {-5, 10, z}, v);
    };
    EXPECT_TRUE(flat(0.5, {0, 0, 0}));
    EXPECT_TRUE(flat(0.9, {0, 0, 0}));
    EXPECT_TRUE(flat(0.0, {0, 0, 0}));  // the bottom corner
    EXPECT_TRUE(flat(1.0, {0, 0, 0}));  // the top corner: a face on a voxel plane marks both
    EXPECT_TRUE(flat(1.0, {0, 0, 1}));
    EXPECT_FALSE(flat(1.0 + 1.0 / 1048576.0, {0, 0, 0}));
    EXPECT_FALSE(flat(1.1, {0, 0, 0}));
    EXPECT_FALSE(flat(0.5, {0, 0, 1}));
}

TEST(SixSeparatingSet, FortyFiveDegreePlaneReachesHalfItsLargestNormalComponent) {
    // The plane x + z = k, n = (1, 0, 1) up to scale: the diamond reaches 1/2 |n|_inf, so
    // |1 - k| <= 1/2, where the box (conservative set) reaches 1/2 |n|_1: |1 - k| <= 1.
    const auto tilted = [](double k) {
        const glm::dvec3 a(k + 5, -5, -5), b(k + 5, 10, -5), c(k - 10, -5, 10);
        EXPECT_NEAR(a.x + a.z, k, 1e-12);
        EXPECT_NEAR(c.x + c.z, k, 1e-12);
        return std::pair{inSixSeparatingSet(a, b, c, {0, 0, 0}),
                         triangleOverlapsBox(a, b, c, kMin, kMax)};
    };
    EXPECT_EQ(tilted(1.0), std::pair(true, true));
    EXPECT_EQ(tilted(1.5), std::pair(true, true));  // along the diamond's upper +x edge
    EXPECT_EQ(tilted(0.5), std::pair(true, true));
    EXPECT_EQ(tilted(1.5 + 1.0 / 1048576.0), std::pair(false, true));
    EXPECT_EQ(tilted(0.49), std::pair(false, true));
    EXPECT_EQ(tilted(2.0), std::pair(false, true));  // the box's edge x = z = 1
    EXPECT_EQ(tilted(2.01), std::pair(false, false));
}

TEST(SixSeparatingSet, DiagonalPlaneReachesHalfAVoxelAlongEachAxis) {
    // The plane x + y + z = s, n = (1, 1, 1): the diamond's corners give s in [1, 2]; the box
    // reaches s in [0, 3].
    const auto diagonal = [](double s) {
        return inSixSeparatingSet({s, 0, 0}, {0, s, 0}, {0, 0, s}, {0, 0, 0});
    };
    EXPECT_TRUE(diagonal(1.5));
    EXPECT_TRUE(diagonal(2.0));
    EXPECT_TRUE(diagonal(1.0));
    EXPECT_FALSE(diagonal(2.01));
    EXPECT_FALSE(diagonal(0.99));
    EXPECT_TRUE(triangleOverlapsBox({2.5, 0, 0}, {0, 2.5, 0}, {0, 0, 2.5}, kMin, kMax));
    EXPECT_FALSE(diagonal(2.5));
}

TEST(SixSeparatingSet, EdgeThroughTheProjectedDiamondsCornerIsATie) {
    // In z = 1/2, the edge from (1.25, 0) to (1, 1/2) lies on 2x + y = 5/2, which the projected
    // diamond |x - 1/2| + |y - 1/2| <= 1/2 touches only at its corner (1, 1/2), itself a vertex
    // of the triangle; the triangle lies on the side 2x + y >= 5/2. Moved by 2^-20 along +y it
    // misses (its bounding box still meets the box), and a triangle whose edge stops 0.1 short
    // of the diamond (x + y >= 1.6) misses although it meets the box (C) at the corner (1, 1).
    const auto corner = [](double dy) {
        const glm::dvec3 d(0, dy, 0);
        return inSixSeparatingSet(glm::dvec3(1.25, 0, 0.5) + d, glm::dvec3(1, 0.5, 0.5) + d,
                                  glm::dvec3(3, 3, 0.5) + d, {0, 0, 0});
    };
    EXPECT_TRUE(corner(0.0));
    EXPECT_FALSE(corner(1.0 / 1048576.0));
    const glm::dvec3 a(1.6, 0, 0.5), b(2, 2, 0.5), c(0, 1.6, 0.5);
    EXPECT_TRUE(triangleOverlapsBox(a, b, c, kMin, kMax));
    EXPECT_FALSE(inSixSeparatingSet(a, b, c, {0, 0, 0}));
}

TEST(SixSeparatingSet, EdgeTestsAreOneSidedAndNeedTheBoundingBox) {
    // A triangle in z = 0.5 covering only the corner x, y >= 0.95 of the voxel's square: its
    // projection misses the diamond (x + y <= 1.5 there) beyond its vertex (0.95, 0.95), but
    // the diamond reaches the inner side of each of its three edges, and its bounding box meets
    // the box: the paper's test (no diamond axis) counts it.
    const glm::dvec3 a(0.95, 0.95, 0.5), b(3, 1, 0.5), c(1, 3, 0.5);
    EXPECT_TRUE(triangleOverlapsBox(a, b, c, kMin, kMax));
    EXPECT_TRUE(inSixSeparatingSet(a, b, c, {0, 0, 0}));
    // A wedge from (1.05, 1/2) opening along +x with slopes +-1/2: the diamond reaches the
    // inner side of both long edges (max of x/2 - y over it is 1/4 >= 1.05/2 - 1/2) and of the
    // closing edge x = 5, so only the bounding-box test (x >= 1.05 > 1) drops it. With its apex
    // at (1, 1/2), the diamond's corner, it is a tie and counts.
    const auto wedge = [](double apex) {
        const double l = 5.0 - apex;
        return inSixSeparatingSet({apex, 0.5, 0.5}, {5, 0.5 + 0.5 * l, 0.5},
                                  {5, 0.5 - 0.5 * l, 0.5}, {0, 0, 0});
    };
    EXPECT_FALSE(wedge(1.05));
    EXPECT_FALSE(
        triangleOverlapsBox({1.05, 0.5, 0.5}, {5, 2.475, 0.5}, {5, -1.475, 0.5}, kMin, kMax));
    EXPECT_TRUE(wedge(1.0));
    // The vertex order does not matter (the inner normals follow the orientation).
    EXPECT_TRUE(inSixSeparatingSet(a, c, b, {0, 0, 0}));
    EXPECT_TRUE(inSixSeparatingSet(b, a, c, {0, 0, 0}));
    // Zero area: in no thin set.
    EXPECT_FALSE(inSixSeparatingSet({0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, {0, 0, 0}));
    EXPECT_FALSE(inSixSeparatingSet({0, 0.5, 0.5}, {1, 0.5, 0.5}, {2, 0.5, 0.5}, {0, 0, 0}));
}

TEST(SixSeparatingSet, ToleranceRelaxesEachTestByThatDistance) {
    // The plane test: a flat triangle 0.003 above the diamond's top corner is out exactly, in
    // with a tolerance of 0.004 voxel, out again with 0.002.
    const auto flat = [](double z, double tolerance) {
        return inSixSeparatingSet({-5, -5, z}, {10, -5, z}, {-5, 10, z}, {0, 0, 0}, tolerance);
    };
    EXPECT_FALSE(flat(1.003, 0.0));
    EXPECT_TRUE(flat(1.003, 0.004));
    EXPECT_FALSE(flat(1.003, 0.002));
    // An edge test: a triangle in z = 1/2 on the side x + y >= s of its edge from (s, 0) to
    // (0, s). The projected diamond |x - 1/2| + |y - 1/2| <= 1/2 reaches x + y = 1.5 along a
    // whole side, so s = 1.5 is a tie and s = 1.5 + d misses it by d / sqrt(2).
    const auto corner = [](double d, double tolerance) {
        const double s = 1.5 + d;
        return inSixSeparatingSet({s, 0, 0.5}, {0, s, 0.5}, {s + 5, s + 5, 0.5}, {0, 0, 0},
                                  tolerance);
    };
    EXPECT_TRUE(corner(0.0, 0.0));  // the tie counts
    EXPECT_FALSE(corner(0.004, 0.0));
    EXPECT_TRUE(corner(0.004, 0.004 / std::sqrt(2.0) + 1e-9));
    EXPECT_FALSE(corner(0.004, 0.004 / std::sqrt(2.0) - 1e-6));
    // The snapping tolerance is sqrt(6) / 512 voxel.
    EXPECT_NEAR(kThinSnapTolerance, 0.0047841, 1e-6);
}

Scene quadScene(const VoxelGridMap& grid, double z) {
    Scene scene;
    scene.materials.push_back(Material{});
    Mesh mesh;
    for (const glm::dvec3 g : {glm::dvec3(1.25, 1.25, z), glm::dvec3(6.75, 1.25, z),
                               glm::dvec3(6.75, 6.75, z), glm::dvec3(1.25, 6.75, z)})
        mesh.positions.push_back(glm::vec3(grid.toWorld(g)));
    mesh.indices = {0, 1, 2, 0, 2, 3};
    scene.meshes.push_back(mesh);
    return scene;
}

TEST(ConservativeVoxelSet, QuadThroughOneLayerOrOnAPlane) {
    const VoxelGridMap grid(glm::dvec3(0.0), 0.125, 8);
    // Through the middle of layer 4: 6 x 6 voxels of that layer in C and in the 6-separating
    // set; exactly on the plane z = 4: both layers 3 and 4 in C (ties count on both sides).
    const Scene middle = quadScene(grid, 4.5);
    const ConservativeVoxelization c = conservativeVoxelSet(middle, grid);
    EXPECT_EQ(c.voxels.size(), 36u);
    EXPECT_EQ(c.triangles, 2u);
    EXPECT_EQ(sixSeparatingVoxelSet(middle, grid), c.voxels);
    EXPECT_EQ(conservativeVoxelSet(quadScene(grid, 4.0), grid).voxels.size(), 72u);
    // Just above the plane, by 1e-6 voxel: layer 3 leaves C but stays in the bracket (the
    // coordinates are the float ones, so 4 + 2^-19 ~ 4 + 1.9e-6).
    const ConservativeVoxelization near =
        conservativeVoxelSet(quadScene(grid, 4.0 + 1.0 / 524288.0), grid);
    EXPECT_EQ(near.voxels.size(), 36u);
    EXPECT_EQ(near.bracket.size(), 36u);
}

TEST(ConservativeTieBand, HoldsTheVoxelsATriangleTouchesOrNearlyTouches) {
    const VoxelGridMap grid(glm::dvec3(0.0), 0.125, 8);
    // Through the middle of layer 4: the quad's diagonal, shared by its two triangles, passes
    // through the voxel edges x = y = k (k = 2..6), so each triangle touches (separation 0) the
    // voxels (k - 1, k, 4) or (k, k - 1, 4) on the other triangle's side; every other voxel is
    // crossed deeply (a quarter voxel or more) or missed by a quarter voxel or more.
    std::vector<std::uint64_t> diagonal;
    for (int k = 2; k <= 6; ++k) {
        diagonal.push_back(grid.linearIndex({k, k - 1, 4}));
        diagonal.push_back(grid.linearIndex({k - 1, k, 4}));
    }
    std::sort(diagonal.begin(), diagonal.end());
    EXPECT_EQ(conservativeTieBand(quadScene(grid, 4.5), grid), diagonal);
    // Just above z = 4 by 2^-19: layer 3 is missed and layer 4 crossed by that much, so both
    // layers (under the quad: 6 x 6 voxels each) are in the band, and only the diagonal's
    // exact touches with a zero bracket.
    const Scene near = quadScene(grid, 4.0 + 1.0 / 524288.0);
    EXPECT_EQ(conservativeTieBand(near, grid).size(), 72u);
    EXPECT_EQ(conservativeTieBand(near, grid, 0.0), diagonal);
    EXPECT_EQ(conservativeTieBand(near, grid, 1e-7), diagonal);
    EXPECT_THROW(conservativeTieBand(near, grid, -1.0), Error);
    EXPECT_THROW(conservativeTieBand(near, grid, std::numeric_limits<double>::quiet_NaN()), Error);
}

}  // namespace
}  // namespace svogi
