#pragma once
// Stage "octree_cells": per tile, its parent's cell (each node's cell follows from it), and per
// node above the leaves its brick pointer
// (docs/octree.md, "Bricks and filtering"; CPU reference core/reference/cpu_octree_bricks.hpp). Two
// passes, level by level (the level ranges are the build's, already read back):
//  1. cells, top-down: every node with a child tile writes its own cell as the tile's entry, so
//     that a node's cell is 2 x its tile's entry + its octant (shaders/include/
//     octree_tile_cells.glsl); tile 0 holds the root's virtual parent's cell 0, and its nodes
//     1..7 have no cell. The filter finds each node's upper neighbours by them, and light
//     injection places each leaf. Per tile rather than per node: 4 bytes a tile instead of 32
//     (Sponza at 1024^3: 14 MiB instead of 113), and the entries are parent cells, which need 10
//     bits per axis up to a 2048^3 grid;
//  2. brick pointers (octree_brick_pointers.comp.glsl): a node of level <= L - 2 gets a brick
//     when its brick's window (its children and its upper neighbours' first children) holds
//     anything, so empty nodes just below geometry get one (octreeNeedsBrick); indices from an
//     atomic counter, level after level; one read-back of the count sizes the pools.
// Why no stored neighbour links (Crassin and Green's 6 per node): only the brick pass read them,
// for the nodes above the leaves, and the 7 upper neighbours a brick needs (3 faces, 4 diagonals)
// cost a short descent each there; 6 links per node were 24 bytes per node (5.5 MB for the
// bunny in the Cornell box at 128^3, which would be 18% of the compact octree).
// The stage has no options.
//
// Inputs:  the OctreeBuildStage (node pool, level ranges).
// Outputs: tileCells(): uint per tile (tileCount()), its parent's cell as x | y << 10 | z << 20
//          in the parent's level's grid, 0 for tile 0, 0xFFFFFFFF for a tile no parent reached;
//          nodeBricks(): uint per node of levels <= L - 2, its brick index, 0 for none;
//          brickCount(), directionalBrickCount(): the pools' sizes.

#include "gpu/octree/octree_build.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"

#include "shaders/shared/octree_level_params.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace svogi {

class OctreeCellsStage {
  public:
    OctreeCellsStage();

    /// Computes the cells and brick pointers of `octree` (timed as "octree_cells").
    void run(const OctreeBuildStage& octree, GpuTimer* timer = nullptr);

    /// Nodes covered: the built tiles times 8.
    std::uint32_t nodeCount() const { return m_nodeCount; }
    const GlBuffer& tileCells() const { return m_cells; }
    /// The cells of nodes [firstNode, firstNode + count), each packed as x | y << 10 | z << 20 in
    /// its level's grid (0xFFFFFFFF for a node without a cell), expanded on the CPU from the
    /// tiles' entries (a download; for tests and tools; N <= 1024).
    std::vector<std::uint32_t> downloadNodeCells(std::uint32_t firstNode,
                                                 std::uint32_t count) const;
    /// Brick pointer per node above the leaf level (shaders/shared/octree_types.h).
    const GlBuffer& nodeBricks() const { return m_nodeBricks; }
    /// Bricks the pool needs, the virtual brick 0 included.
    std::uint32_t brickCount() const { return m_brickCount; }
    /// Bricks of the levels above the leaves' mip (indices below this): the directional ones.
    std::uint32_t directionalBrickCount() const { return m_directionalBrickCount; }
    std::size_t bytes() const { return m_cells.size() + m_nodeBricks.size(); }
    /// {stage, nodes, bricks, directional_bricks, bytes}.
    nlohmann::json toJson() const;

  private:
    ShaderProgram m_cellsPass;
    ShaderProgram m_brickPass;
    GlBuffer m_cells;
    GlBuffer m_nodeBricks;
    GlBuffer m_counter;
    UniformBlock<OctreeLevelParams> m_params;  // set before each level's dispatch
    std::uint32_t m_brickCount = 0;
    std::uint32_t m_directionalBrickCount = 0;
    std::uint32_t m_nodeCount = 0;
};

}  // namespace svogi
