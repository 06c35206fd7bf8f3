// CPU references of the octree's node cells, node values and brick samples:
// handmade cases, and agreement with the dense mip chain on random sparse voxel sets.
#include "core/reference/cpu_octree_bricks.hpp"
#include "core/reference/cpu_octree.hpp"
#include "core/reference/volume_filter.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <vector>

namespace svogi {
namespace {

TEST(CpuOctreeBricks, NodeCellsListTheOccupiedCells) {
    const std::vector<glm::uvec3> voxels{{0, 0, 0}, {1, 0, 0}, {3, 3, 3}};
    const CpuOctree tree(voxels, 4);
    const std::vector<OctreeNodeCell> cells = octreeNodeCells(tree.nodeChild(), 3);
    for (int level = 0; level < 3; ++level) {
        std::vector<glm::uvec3> reached;
        for (std::size_t node = 0; node < cells.size(); ++node)
            if (cells[node].level == level &&
                (level == 0 ||
                 octreeFindNode(tree.nodeChild(), cells[node].cell, level, 3) == node))
                reached.push_back(cells[node].cell);
        // Level l's nodes are the children of level l-1's occupied cells.
        const std::size_t expected = level == 0 ? 1 : 8 * tree.occupiedCells(level - 1).size();
        EXPECT_EQ(reached.size(), expected) << "level " << level;
    }
}

TEST(CpuOctreeBricks, BrickSamplesAreTheChildCellsAndTheirUpperNeighbours) {
    const std::vector<glm::uvec3> voxels{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 3, 3}};
    const CpuOctree tree(voxels, 4);
    const auto& pool = tree.nodeChild();
    std::vector<glm::vec4> values(pool.size(), glm::vec4(0.0f));
    for (const glm::uvec3& v : voxels)
        values[octreeFindNode(pool, v, 2, 3)] = glm::vec4(float(v.x + 1), 0.0f, 0.0f, 1.0f);
    // Level-1 node (0, 0, 0): its children at samples 0 and 1, the +x neighbour's first child
    // (voxel (2, 0, 0)) at sample 2.
    EXPECT_EQ(octreeBrickSample(pool, values, 3, {0, 0, 0}, 1, {0, 0, 0}).x, 1.0f);
    EXPECT_EQ(octreeBrickSample(pool, values, 3, {0, 0, 0}, 1, {1, 0, 0}).x, 2.0f);
    EXPECT_EQ(octreeBrickSample(pool, values, 3, {0, 0, 0}, 1, {2, 0, 0}).x, 3.0f);
    EXPECT_EQ(octreeBrickSample(pool, values, 3, {0, 0, 0}, 1, {2, 2, 0}), glm::vec4(0.0f));
    // Outside the grid: 0.
    EXPECT_EQ(octreeBrickSample(pool, values, 3, {1, 1, 1}, 1, {2, 2, 2}), glm::vec4(0.0f));
    EXPECT_EQ(octreeBrickSample(pool, values, 3, {1, 1, 1}, 1, {1, 1, 1}).x, 4.0f);
    // The virtual parent of the root: the root's value at sample 0, nothing else.
    const glm::vec4 root(0.25f, 0.5f, 0.75f, 1.0f);
    values[0] = root;
    EXPECT_EQ(octreeBrickSample(pool, values, 3, {0, 0, 0}, -1, {0, 0, 0}), root);
    EXPECT_EQ(octreeBrickSample(pool, values, 3, {0, 0, 0}, -1, {1, 0, 0}), glm::vec4(0.0f));
    EXPECT_ANY_THROW(octreeBrickSample(pool, values, 3, {0, 0, 0}, 2, {0, 0, 0}));
}

TEST(CpuOctreeBricks, NodeValuesAndBricksEqualTheDenseMipChain) {
    std::mt19937 rng(7);
    for (int n : {4, 16}) {
        const int levels = std::countr_zero(static_cast<unsigned>(n)) + 1;
        std::uniform_int_distribution<unsigned> coord(0, static_cast<unsigned>(n) - 1);
        std::uniform_real_distribution<float> value(0.0f, 1.0f);
        std::vector<glm::uvec3> voxels;
        std::vector<glm::vec4> dense(std::size_t(n) * n * n, glm::vec4(0.0f));
        for (int i = 0; i < n * 2; ++i) {
            const glm::uvec3 v(coord(rng), coord(rng), coord(rng));
            voxels.push_back(v);
            const float a = value(rng);
            dense[v.x + std::size_t(n) * (v.y + std::size_t(n) * v.z)] =
                glm::vec4(value(rng) * a, value(rng) * a, value(rng) * a, a);
        }
        const CpuOctree tree(voxels, n);
        const auto& first = tree.levelFirstNode();
        const std::vector<OctreeNodeCell> cells = octreeNodeCells(tree.nodeChild(), levels);
        std::vector<glm::vec4> leafValues(first[std::size_t(levels)] -
                                          first[std::size_t(levels) - 1]);
        for (std::uint32_t node = first[std::size_t(levels) - 1]; node < first.back(); ++node) {
            const glm::uvec3 c = cells[node].cell;
            leafValues[node - first[std::size_t(levels) - 1]] =
                dense[c.x + std::size_t(n) * (c.y + std::size_t(n) * c.z)];
        }
        const std::vector<glm::vec4> values = octreeNodeValues(tree.nodeChild(), first, leafValues);
        const auto chain = buildMipChain(dense, n);
        for (std::size_t node = 0; node < cells.size(); ++node) {
            const int level = cells[node].level;
            if (level < 0)
                continue;
            const int size = 1 << level;
            const auto& mip = chain[std::size_t(levels - 1 - level)];
            const glm::uvec3 c = cells[node].cell;
            // Same sums in the same order: bit-identical.
            EXPECT_EQ(values[node], mip[c.x + std::size_t(size) * (c.y + std::size_t(size) * c.z)]);
            if (level + 1 >= levels)
                continue;
            // The brick of a node: the child level's texels, copied (bit-identical).
            const auto& childMip = chain[std::size_t(levels - 2 - level)];
            for (int s = 0; s < 27; ++s) {
                const glm::ivec3 sample(s % 3, (s / 3) % 3, s / 9);
                EXPECT_EQ(octreeBrickSample(tree.nodeChild(), values, levels, c, level, sample),
                          denseBrickSample(childMip, 2 * size, c, sample));
            }
        }
        // The root's virtual parent holds the coarsest level's one texel.
        EXPECT_EQ(octreeBrickSample(tree.nodeChild(), values, levels, {0, 0, 0}, -1, {0, 0, 0}),
                  chain.back()[0]);
    }
}

TEST(CpuOctreeBricks, BrickPoolIsTheSmallestCube) {
    EXPECT_EQ(brickPoolBricksPerAxis(0), 1u);
    EXPECT_EQ(brickPoolBricksPerAxis(8), 2u);
    EXPECT_EQ(brickPoolBricksPerAxis(9), 3u);
    EXPECT_EQ(brickPoolBricksPerAxis(27), 3u);
}

}  // namespace
}  // namespace svogi
