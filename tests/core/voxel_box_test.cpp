// Voxel boxes (core/grid/voxel_box.hpp): the parent box holds exactly the parents of the box's
// voxels, and the box of a world box holds every voxel whose cell meets it.
#include "core/grid/voxel_box.hpp"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

using namespace svogi;

TEST(VoxelBox, ParentHoldsExactlyTheParentsOfItsVoxels) {
    for (const VoxelBox box : {VoxelBox{{0, 0, 0}, {8, 8, 8}}, VoxelBox{{3, 5, 1}, {4, 9, 2}},
                               VoxelBox{{1, 1, 1}, {2, 2, 2}}, VoxelBox{{6, 0, 3}, {7, 5, 8}}}) {
        std::set<std::tuple<int, int, int>> parents;
        for (int z = box.lo.z; z < box.hi.z; ++z)
            for (int y = box.lo.y; y < box.hi.y; ++y)
                for (int x = box.lo.x; x < box.hi.x; ++x)
                    parents.insert({x / 2, y / 2, z / 2});
        const VoxelBox p = box.parent();
        EXPECT_EQ(p.voxelCount(), parents.size());
        for (const auto& [x, y, z] : parents)
            EXPECT_TRUE(p.contains({x, y, z}));
    }
    EXPECT_TRUE(VoxelBox{}.parent().isEmpty());
    EXPECT_EQ(VoxelBox::whole(16).parent(), VoxelBox::whole(8));
}

TEST(VoxelBox, TheBoxOfABoundsHoldsEveryCellItMeets) {
    const VoxelGridMap grid({-1.0, -1.0, -1.0}, 0.125, 16);
    Bounds3f b;
    b.expand(glm::vec3(-0.3f, 0.1f, 0.55f));
    b.expand(glm::vec3(0.2f, 0.26f, 0.7f));
    const VoxelBox box = voxelBoxOf(grid, b, 0);
    for (int z = 0; z < 16; ++z)
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const glm::dvec3 lo = grid.voxelMin({x, y, z}), hi = grid.voxelMax({x, y, z});
                const bool meets = lo.x <= b.max.x && hi.x >= b.min.x && lo.y <= b.max.y &&
                                   hi.y >= b.min.y && lo.z <= b.max.z && hi.z >= b.min.z;
                if (meets) {
                    EXPECT_TRUE(box.contains({x, y, z})) << x << " " << y << " " << z;
                }
            }
    EXPECT_EQ(voxelBoxOf(grid, b, 1).size(), box.size() + glm::ivec3(2));
    Bounds3f away;
    away.expand(glm::vec3(5.0f));
    away.expand(glm::vec3(6.0f));
    EXPECT_TRUE(voxelBoxOf(grid, away).isEmpty());
    EXPECT_TRUE(voxelBoxOf(grid, Bounds3f{}).isEmpty());
}
