#include "core/grid/voxel_grid_map.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <random>

using svogi::Bounds3f;
using svogi::VoxelGridMap;

TEST(VoxelGridMap, AroundBoundsIsACubeWithOneVoxelOfPadding) {
    Bounds3f b;
    b.expand(glm::vec3(-1.0f, 0.0f, 2.0f));
    b.expand(glm::vec3(3.0f, 1.0f, 4.0f));  // longest axis: x, 4 m
    const VoxelGridMap map = VoxelGridMap::around(b, 16, 1);
    EXPECT_DOUBLE_EQ(map.voxelSize(), 4.0 / 14.0);
    EXPECT_DOUBLE_EQ(map.extent(), 16.0 * 4.0 / 14.0);
    // Centred on the bounds' centre (1, 0.5, 3).
    const glm::dvec3 centre = map.origin() + 0.5 * map.extent();
    EXPECT_NEAR(centre.x, 1.0, 1e-12);
    EXPECT_NEAR(centre.y, 0.5, 1e-12);
    EXPECT_NEAR(centre.z, 3.0, 1e-12);
    // Exactly one empty voxel between the bounds and the cube along the longest axis.
    EXPECT_EQ(map.voxelOf(glm::dvec3(b.min) + 1e-9).x, 1);
    EXPECT_EQ(map.voxelOf(glm::dvec3(b.max) - 1e-9).x, 14);
    EXPECT_EQ(map.voxelCount(), 4096u);
}

TEST(VoxelGridMap, FacesBelongToTheVoxelAbove) {
    // Powers of two make every face exactly representable, so ties are real ties.
    const VoxelGridMap map(glm::dvec3(-1.0, -1.0, -1.0), 0.25, 8);
    EXPECT_EQ(map.voxelOf({-1.0, -1.0, -1.0}), glm::ivec3(0, 0, 0));
    EXPECT_EQ(map.voxelOf({-0.75, -0.5, 0.0}), glm::ivec3(1, 2, 4));
    EXPECT_EQ(map.voxelOf({-0.75 - 1e-12, -0.5, 0.0}), glm::ivec3(0, 2, 4));
    // The far face of the grid is outside it (half-open), the point just before is inside.
    EXPECT_EQ(map.voxelOf({1.0, 0.0, 0.0}).x, 8);
    EXPECT_FALSE(map.contains(map.voxelOf({1.0, 0.0, 0.0})));
    EXPECT_TRUE(map.contains(map.voxelOf({1.0 - 1e-12, 0.0, 0.0})));
    EXPECT_FALSE(map.contains(map.voxelOf({-1.0 - 1e-12, 0.0, 0.0})));
    EXPECT_EQ(map.voxelOf({-1.0 - 1e-12, 0.0, 0.0}).x, -1);
}

TEST(VoxelGridMap, WorldToVoxelAndBackRoundTrips) {
    const VoxelGridMap map(glm::dvec3(0.3, -2.1, 5.7), 0.0371, 64);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> coord(0, 63);
    std::uniform_real_distribution<double> inside(0.0, 1.0);
    for (int n = 0; n < 2000; ++n) {
        const glm::ivec3 v(coord(rng), coord(rng), coord(rng));
        // Every point strictly inside the voxel's box maps back to the voxel.
        const glm::dvec3 f(0.001 + 0.998 * inside(rng), 0.001 + 0.998 * inside(rng),
                           0.001 + 0.998 * inside(rng));
        const glm::dvec3 p = map.voxelMin(v) + f * map.voxelSize();
        ASSERT_EQ(map.voxelOf(p), v);
        ASSERT_EQ(map.voxelOf(map.voxelCenter(v)), v);
        ASSERT_EQ(map.voxelFromLinearIndex(map.linearIndex(v)), v);
    }
    EXPECT_EQ(map.linearIndex({1, 2, 3}), 1u + 64u * (2u + 64u * 3u));
    const glm::dvec3 g = map.toGrid(map.toWorld({1.5, 2.25, 63.75}));
    EXPECT_NEAR(g.x, 1.5, 1e-9);
    EXPECT_NEAR(g.y, 2.25, 1e-9);
    EXPECT_NEAR(g.z, 63.75, 1e-9);
}

TEST(VoxelGridMap, FarAwayPointsDoNotOverflow) {
    const VoxelGridMap map(glm::dvec3(0.0), 1e-6, 16);
    const glm::ivec3 v = map.voxelOf({1e30, -1e30, 0.0});
    EXPECT_FALSE(map.contains(v));
    EXPECT_GT(v.x, 16);
    EXPECT_LT(v.y, 0);
}

TEST(VoxelGridMap, RejectsDegenerateInput) {
    Bounds3f point;
    point.expand(glm::vec3(1.0f));
    EXPECT_THROW(VoxelGridMap::around(point, 16), svogi::Error);
    EXPECT_THROW(VoxelGridMap::around(Bounds3f{}, 16), svogi::Error);
    Bounds3f unit;
    unit.expand(glm::vec3(0.0f));
    unit.expand(glm::vec3(1.0f));
    EXPECT_THROW(VoxelGridMap::around(unit, 2, 1), svogi::Error);
    EXPECT_THROW(VoxelGridMap(glm::dvec3(0.0), 0.0, 8), svogi::Error);
    EXPECT_THROW(VoxelGridMap(glm::dvec3(0.0), 1.0, 0), svogi::Error);
    const VoxelGridMap map(glm::dvec3(0.0), 1.0, 4);
    EXPECT_THROW(map.linearIndex({4, 0, 0}), svogi::Error);
    EXPECT_THROW(map.voxelFromLinearIndex(64), svogi::Error);
}

TEST(VoxelGridMap, FlatSceneGetsACube) {
    // A plane has zero thickness; the cube still spans its longest side.
    Bounds3f plane;
    plane.expand(glm::vec3(0.0f, 0.0f, 0.0f));
    plane.expand(glm::vec3(2.0f, 0.0f, 1.0f));
    const VoxelGridMap map = VoxelGridMap::around(plane, 10, 1);
    EXPECT_DOUBLE_EQ(map.voxelSize(), 0.25);
    // y = 0 is the centre of the cube, on the face between voxels 4 and 5: voxel 5.
    EXPECT_EQ(map.voxelOf({1.0, 0.0, 0.5}), glm::ivec3(5, 5, 5));
}
