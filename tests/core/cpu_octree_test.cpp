// CPU reference octree: handmade node pools for tiny inputs, the canonical walk's checks, and
// agreement of the walk with the builder's own cell sets on random inputs.
#include "core/reference/cpu_octree.hpp"
#include "core/error.hpp"
#include "shaders/shared/octree_types.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace svogi {
namespace {

constexpr std::uint32_t F = SVOGI_NODE_FLAG;

std::vector<std::uint32_t> words(std::size_t n,
                                 std::initializer_list<std::pair<int, unsigned>> set) {
    std::vector<std::uint32_t> w(n, 0u);
    for (const auto& [node, value] : set)
        w[static_cast<std::size_t>(node)] = value;
    return w;
}

TEST(CpuOctree, SingleVoxelGivesOneNodePerLevel) {
    const std::vector<glm::uvec3> voxels{{5, 2, 7}, {5, 2, 7}, {5, 2, 7}};
    const CpuOctree tree(voxels, 8);
    ASSERT_EQ(tree.levelCount(), 4);
    EXPECT_EQ(tree.nodesPerLevel(), (std::vector<std::uint32_t>{8, 8, 8, 8}));
    EXPECT_EQ(tree.tileCount(), 4u);
    const std::vector<glm::uvec3> expected[] = {{{0, 0, 0}}, {{1, 0, 1}}, {{2, 1, 3}}, {{5, 2, 7}}};
    for (int l = 0; l < 4; ++l)
        EXPECT_EQ(tree.occupiedCells(l), expected[l]) << "level " << l;
    // Root -> tile 1; level 1 cell (1,0,1) is octant 5 (node 13) -> tile 2; level 2 cell
    // (2,1,3) is octant 0 | 2 | 4 = 6 of its parent (node 22) -> tile 3; the leaf (5,2,7) is
    // octant 1 | 0 | 4 = 5 (node 29), flagged.
    EXPECT_EQ(tree.nodeChild(), words(32, {{0, 8}, {13, 16}, {22, 24}, {29, F}}));
}

TEST(CpuOctree, OppositeCornersGiveTwoBranchesFromTheRoot) {
    const std::vector<glm::uvec3> voxels{{3, 3, 3}, {0, 0, 0}};
    const CpuOctree tree(voxels, 4);
    ASSERT_EQ(tree.levelCount(), 3);
    EXPECT_EQ(tree.nodesPerLevel(), (std::vector<std::uint32_t>{8, 8, 16}));
    // Level 1: octants 0 (node 8) and 7 (node 15), tiles in Morton order of the parents.
    EXPECT_EQ(tree.nodeChild(), words(32, {{0, 8}, {8, 16}, {15, 24}, {16, F}, {31, F}}));
    EXPECT_EQ(tree.occupiedCells(1), (std::vector<glm::uvec3>{{0, 0, 0}, {1, 1, 1}}));
    EXPECT_EQ(tree.occupiedCells(2), (std::vector<glm::uvec3>{{0, 0, 0}, {3, 3, 3}}));
}

TEST(CpuOctree, EmptyInputAndResolutionOne) {
    const CpuOctree empty(std::vector<glm::uvec3>{}, 16);
    EXPECT_EQ(empty.levelCount(), 5);
    EXPECT_EQ(empty.nodeChild(), std::vector<std::uint32_t>(8, 0u));
    for (int l = 0; l < 5; ++l)
        EXPECT_TRUE(empty.occupiedCells(l).empty());
    const CpuOctree one(std::vector<glm::uvec3>{{0, 0, 0}}, 1);
    EXPECT_EQ(one.levelCount(), 1);
    EXPECT_EQ(one.nodeChild(), words(8, {{0, F}}));
    EXPECT_THROW(CpuOctree(std::vector<glm::uvec3>{{4, 0, 0}}, 4), Error);
    EXPECT_THROW(CpuOctree(std::vector<glm::uvec3>{}, 6), Error);
}

TEST(CpuOctree, CanonicalWalkMatchesTheBuilderOnRandomSets) {
    std::mt19937 rng(7);
    for (int n : {2, 8, 32, 64}) {
        std::uniform_int_distribution<unsigned> coord(0, static_cast<unsigned>(n - 1));
        std::vector<glm::uvec3> voxels(static_cast<std::size_t>(n) * 20);
        for (glm::uvec3& v : voxels)
            v = {coord(rng), coord(rng), coord(rng)};
        const CpuOctree tree(voxels, n);
        EXPECT_EQ(canonicalCells(tree.nodeChild(), tree.levelCount()), tree.cells()) << n;
        // Leaves are the distinct voxels; each interior level is the set of voxels >> shift and
        // the brick-support margin: for each cell c two levels down, even along the axes of e,
        // the parent of (c >> 1) - e.
        const int levels = tree.levelCount();
        for (int l = 0; l < levels; ++l) {
            std::vector<glm::uvec3> expected;
            for (const glm::uvec3& v : voxels) {
                expected.push_back(v >> static_cast<unsigned>(levels - 1 - l));
                if (l + 2 >= levels)
                    continue;
                const glm::uvec3 c = v >> static_cast<unsigned>(levels - 3 - l);
                for (unsigned e = 1; e < 8; ++e) {
                    const glm::uvec3 side(e & 1u, (e >> 1) & 1u, (e >> 2) & 1u);
                    const glm::uvec3 upper = c / 2u;
                    bool usable = true;
                    for (int a = 0; a < 3; ++a)
                        usable = usable && (side[a] == 0 || (c[a] % 2 == 0 && upper[a] > 0));
                    if (usable)
                        expected.push_back((upper - side) / 2u);
                }
            }
            sortCellsCanonically(expected);
            EXPECT_EQ(tree.occupiedCells(l), expected) << n << " level " << l;
            if (l > 0) {
                EXPECT_EQ(tree.nodeCount(l), 8 * tree.occupiedCells(l - 1).size());
            }
        }
        // The order voxels come in does not matter.
        std::shuffle(voxels.begin(), voxels.end(), rng);
        EXPECT_EQ(CpuOctree(voxels, n).nodeChild(), tree.nodeChild());
    }
}

TEST(CpuOctree, CanonicalWalkRejectsBrokenPools) {
    // Good: the two-corner tree of N = 4.
    const auto good = words(32, {{0, 8}, {8, 16}, {15, 24}, {16, F}, {31, F}});
    EXPECT_NO_THROW(canonicalCells(good, 3));
    auto twice = good;
    twice[15] = 16;  // both level-1 nodes share a tile
    EXPECT_THROW(canonicalCells(twice, 3), Error);
    auto unaligned = good;
    unaligned[8] = 17;
    EXPECT_THROW(canonicalCells(unaligned, 3), Error);
    auto outside = good;
    outside[8] = 32;
    EXPECT_THROW(canonicalCells(outside, 3), Error);
    auto flagLeft = good;
    flagLeft[8] |= F;
    EXPECT_THROW(canonicalCells(flagLeft, 3), Error);
    auto emptyTile = good;
    emptyTile[31] = 0;  // tile 3 has no occupied leaf: a node where no fragment fell
    EXPECT_THROW(canonicalCells(emptyTile, 3), Error);
    auto leafChild = good;
    leafChild[16] = 8;
    EXPECT_THROW(canonicalCells(leafChild, 3), Error);
    EXPECT_THROW(canonicalCells(std::vector<std::uint32_t>(4, 0u), 3), Error);
}

}  // namespace
}  // namespace svogi
