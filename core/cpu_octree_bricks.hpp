#pragma once
// CPU references of the octree's per-node rules after the build (docs/octree.md, "Leaves,
// neighbour links, bricks and filtering"): each node's cell, the 6 same-level neighbour links
// (gpu/octree/octree_neighbours.hpp), the bottom-up node values and the 3x3x3 brick samples
// (gpu/octree/octree_bricks.hpp). They work on any node pool in the layout of
// shaders/shared/octree_types.h (a CpuOctree's or one downloaded from the GPU), so a test can
// run the rule on the GPU's own pool, and compare canonically (by cell) with another pool.
// No GL.

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace svogi {

/// "No node": a link to a cell outside the grid or without a node.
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

/// The neighbour links, 6 per node in the order +x, -x, +y, -y, +z, -z: the node of the
/// adjacent same-level cell, kOctreeNoNode outside the grid, without a node, or for an
/// unreached node.
std::vector<std::uint32_t> octreeNeighbourLinks(std::span<const std::uint32_t> nodeChild,
                                                int levelCount);

/// A node's neighbours by cell: bit d set when link d exists.
struct CanonicalNeighbours {
    glm::uvec3 cell{0u};
    std::uint32_t mask = 0;
    bool operator==(const CanonicalNeighbours&) const = default;
};

/// Per level, every reached node's neighbour mask, sorted canonically by cell (z, y, x), so
/// that pools allocated in different orders compare equal. Checks each link on the way: it
/// must name a node of the same level whose cell is the adjacent one (else svogi::Error).
std::vector<std::vector<CanonicalNeighbours>> canonicalNeighbours(
    std::span<const std::uint32_t> nodeChild, int levelCount, std::span<const std::uint32_t> links);

/// Bottom-up node values: a leaf node's value is leafValues[node - levelFirstNode[L-1]]; an
/// interior node's is the mean of its 8 children (octant order, summed in float, times 1/8:
/// the order of downsampleVolume), a node without a tile 0. So each level's values equal the
/// dense mip chain's texels of the same cells. Returns one value per node of the pool.
std::vector<glm::vec4> octreeNodeValues(std::span<const std::uint32_t> nodeChild,
                                        std::span<const std::uint32_t> levelFirstNode,
                                        std::span<const glm::vec4> leafValues);

/// Bricks per axis of the brick pool: the smallest B with B^3 >= nodeCount (at least 1).
std::uint32_t brickPoolBricksPerAxis(std::uint32_t nodeCount);

/// Brick sample (i, j, k) in {0, 1, 2}^3 of the node of `cell` at `level`: the mean of the
/// same-level cells whose centres surround the point cell + (i, j, k) / 2 (in cell units):
/// per axis {c - 1, c}, {c} or {c, c + 1} for 0, 1, 2, so 1, 2, 4 or 8 cells; cells outside the
/// grid or without a node count 0. Summed over the cells in (z, y, x) order (x fastest), so two
/// bricks sharing the point compute the same float bit for bit.
glm::vec4 octreeBrickSample(std::span<const std::uint32_t> nodeChild,
                            std::span<const glm::vec4> nodeValues, int levelCount,
                            const glm::uvec3& cell, int level, const glm::ivec3& sample);

/// The same sample from a dense level (n^3 texels, i + n (j + n k)): the trilinear
/// interpolation at the point with zero outside the grid, which at these points is the mean
/// above.
glm::vec4 denseBrickSample(std::span<const glm::vec4> level, int n, const glm::uvec3& cell,
                           const glm::ivec3& sample);

}  // namespace svogi
