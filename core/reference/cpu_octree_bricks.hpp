#pragma once
// CPU references of the octree's per-node rules after the build (docs/octree.md, "Leaves,
// node cells, bricks and filtering"): each node's cell (gpu/octree/octree_cells.hpp), the
// bottom-up node values and the 3x3x3 brick samples (gpu/octree/octree_filter.hpp). They work on
// any node pool in the layout of shaders/shared/octree_types.h (a CpuOctree's or one downloaded
// from the GPU), so a test can run the rule on the GPU's own pool, and compare canonically (by
// cell) with another pool. No GL.

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace svogi {

/// "No node": a cell outside the grid or without a node.
inline constexpr std::uint32_t kOctreeNoNode = 0xFFFFFFFFu;

/// A node's level and cell (in that level's grid of 2^level cells per axis); level -1 for a
/// node not reached from the root (nodes 1..7 of tile 0).
struct OctreeNodeCell {
    int level = -1;
    glm::uvec3 cell{0u};
};

/// Every node's cell, walking the pool from the root (nodeChild.size() entries).
std::vector<OctreeNodeCell> octreeNodeCells(std::span<const std::uint32_t> nodeChild,
                                            int levelCount);

/// The node of `cell` at `level`, descending from the root; kOctreeNoNode when a node on the
/// way has no child tile.
std::uint32_t octreeFindNode(std::span<const std::uint32_t> nodeChild, const glm::uvec3& cell,
                             int level, int levelCount);

/// Bottom-up node values: a leaf node's value is leafValues[node - levelFirstNode[L-1]]; an
/// interior node's is isotropicParent of its 8 children (core/reference/volume_filter.hpp, the rule
/// of downsampleVolume), a node without a tile 0. So each level's values equal the dense mip
/// chain's texels of the same cells. Returns one value per node of the pool.
std::vector<glm::vec4> octreeNodeValues(std::span<const std::uint32_t> nodeChild,
                                        std::span<const std::uint32_t> levelFirstNode,
                                        std::span<const glm::vec4> leafValues);

/// Bricks per axis of the brick pool: the smallest B with B^3 >= brickCount (at least 1).
std::uint32_t brickPoolBricksPerAxis(std::uint32_t brickCount);

/// Brick sample (i, j, k) in {0, 1, 2}^3 of the node of `cell` at `level` (level -1: the
/// virtual parent of the root, cell 0, whose brick holds the root's value at sample 0): the value
/// of the child-level cell 2 cell + (i, j, k), i.e. the node's own 8 children at samples 0 and 1,
/// and the first children of its +x, +y, +z, and diagonal neighbours at sample 2 (Crassin's
/// brick border). A cell outside the grid or without a node counts 0. Samples are copies, no
/// arithmetic: the brick's trilinear interpolation is the child level's dense trilinear function
/// over the lattice of child-cell centres 2 cell + 1/2 .. 2 cell + 5/2.
glm::vec4 octreeBrickSample(std::span<const std::uint32_t> nodeChild,
                            std::span<const glm::vec4> nodeValues, int levelCount,
                            const glm::uvec3& cell, int level, const glm::ivec3& sample);

/// The same sample from the dense level of the child cells (n^3 texels, i + n (j + n k)): its
/// texel 2 cell + (i, j, k), 0 outside the grid.
glm::vec4 denseBrickSample(std::span<const glm::vec4> childLevel, int n, const glm::uvec3& cell,
                           const glm::ivec3& sample);

}  // namespace svogi
