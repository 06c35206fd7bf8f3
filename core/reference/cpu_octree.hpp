#pragma once
// CPU reference of the GPU octree build (gpu/octree/octree_build.hpp): the same node pool layout
// (shaders/shared/octree_types.h, docs/octree.md) built from the same voxel positions, so that
// tests can compare the GPU's octree with it level by level.
//
// Layout rules (shared with the GPU):
//  - tiles of 8 nodes; tile 0 holds the root at node 0 (nodes 1..7 unused); child c of a tile
//    covers octant c = x | y << 1 | z << 2 of its parent;
//  - L = log2(N) + 1 levels; level l's nodes are the contiguous range
//    [levelFirstNode[l], levelFirstNode[l + 1]) (level 0 is tile 0: [0, 8));
//  - nodeChild[node]: first node of the child tile (a multiple of 8), 0 = none. An interior
//    node (levels 0 .. L-2) has a tile exactly when a voxel lies inside it, or when a node its
//    children's bricks need must exist: the brick-support margin (docs/octree.md, "Which nodes
//    get a brick"): for every occupied cell c of level l + 2 even along the axes of a set e,
//    the node (c >> 1) - e of level l + 1 exists, so its parent of level l has a tile;
//  - leaves (level L-1) keep the build's flag bit (SVOGI_NODE_FLAG) when a voxel lies inside
//    them: a leaf never gets a tile, so without it the pool could not tell an occupied leaf
//    from its empty siblings. Interior nodes have no flag bit after the build.
// The CPU allocates the tiles of each level in Morton order of their parent cells; the GPU
// allocates them in whatever order its atomic counter serves them, so pools are compared
// canonically (canonicalCells), not word by word.

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace svogi {

/// Per level, the occupied cells (in that level's grid of 2^l cells per axis) in canonical
/// order: row-major by (z, y, x), as VoxelGridMap::linearIndex orders voxels.
using OctreeCells = std::vector<std::vector<glm::uvec3>>;

/// Sorts cells into the canonical order and removes duplicates.
void sortCellsCanonically(std::vector<glm::uvec3>& cells);

/// Walks any node pool in the layout above from the root and returns each level's occupied
/// cells (canonical order), so that pools whose tiles were allocated in different orders can be
/// compared. Checks on the way, throwing svogi::Error naming the node: child pointers are
/// multiples of 8 and inside the pool, no node is reached twice, no interior node keeps a flag
/// bit, no leaf has a child, and every tile of leaves reached has at least one occupied leaf (no
/// leaf tile in empty space; interior tiles may be all empty: the brick-support margin). An empty
/// pool is an error; levelCount in 1..SVOGI_MAX_LEVELS.
OctreeCells canonicalCells(std::span<const std::uint32_t> nodeChild, int levelCount);

class CpuOctree {
  public:
    /// The octree of `voxels` (duplicates allowed: one entry per fragment is fine) in an N^3
    /// grid, N = resolution a power of two in 1..2048. Throws svogi::Error for a bad resolution
    /// or a voxel outside the grid.
    CpuOctree(std::span<const glm::uvec3> voxels, int resolution);

    int resolution() const { return m_resolution; }
    /// log2(N) + 1.
    int levelCount() const { return static_cast<int>(m_levelFirstNode.size()) - 1; }
    /// Nodes of level l's range, 8 per tile (level 0: 8, tile 0).
    std::uint32_t nodeCount(int level) const;
    /// Nodes of every level (what OctreeBuildStage::nodesPerLevel reports).
    std::vector<std::uint32_t> nodesPerLevel() const;
    /// levelFirstNode[0 .. levelCount()] (levelCount() + 1 entries).
    const std::vector<std::uint32_t>& levelFirstNode() const { return m_levelFirstNode; }
    /// Tiles allocated, tile 0 included.
    std::uint32_t tileCount() const { return m_levelFirstNode.back() / 8u; }
    /// The cells of a level whose nodes have a tile (interior levels: the occupied cells and the
    /// brick-support margin) or are occupied (the leaf level), canonical order.
    const std::vector<glm::uvec3>& occupiedCells(int level) const;
    /// All levels' cells as occupiedCells gives them (compare with canonicalCells of a GPU pool).
    const OctreeCells& cells() const { return m_cells; }
    /// The node pool words, tileCount() * 8 of them.
    const std::vector<std::uint32_t>& nodeChild() const { return m_nodeChild; }

  private:
    int m_resolution = 1;
    std::vector<std::uint32_t> m_levelFirstNode;
    std::vector<std::uint32_t> m_nodeChild;
    OctreeCells m_cells;
};

}  // namespace svogi
