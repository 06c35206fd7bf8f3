#pragma once
// Stage "octree_neighbours": per node, its cell and its 6 same-level neighbour links
// (docs/octree.md, "Leaves, neighbour links, bricks and filtering"; CPU reference
// core/cpu_octree_bricks.hpp). Two passes, level by level (the level ranges are the build's,
// already read back, so there is no read-back here):
//  1. cells (top-down, l = 0 .. L-2): every node with a child tile writes its children's cells
//     (2 cell + octant); the root's cell is 0, nodes 1..7 of tile 0 keep "no cell";
//  2. links (every level): for +x, -x, +y, -y, +z, -z, the node of the adjacent cell found by
//     descending from the root, or 0xFFFFFFFF when that cell is outside the grid or has no node
//     (its parent has no tile). Empty sibling nodes are nodes: they get links and are linked.
//
// Options (OctreeNeighboursOptions): none beyond toJson (an empty object), kept for the stage
// pattern.
//
// Inputs:  the OctreeBuildStage (node pool, level ranges).
// Outputs: nodeCells(): uint per node (tileCount() * 8), the cell as x | y << 10 | z << 20 in
//          its level's grid, 0xFFFFFFFF for the unused nodes 1..7;
//          links(): 6 uint per node, node * 6 + d for d = +x, -x, +y, -y, +z, -z.

#include "gpu/octree/octree_build.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>

namespace svogi {

struct OctreeNeighboursOptions {
    nlohmann::json toJson() const { return nlohmann::json::object(); }
};

class OctreeNeighboursStage {
  public:
    /// SSBO bindings (the node pool and info use 5 and 6).
    static constexpr unsigned kNodeCellBinding = 11;
    static constexpr unsigned kNeighbourBinding = 12;
    /// Link words per node.
    static constexpr std::uint32_t kLinksPerNode = 6;

    explicit OctreeNeighboursStage(const OctreeNeighboursOptions& options = {});

    /// Computes the cells and links of `octree` (timed as "octree_neighbours").
    void run(const OctreeBuildStage& octree, GpuTimer* timer = nullptr);

    const OctreeNeighboursOptions& options() const { return m_options; }
    /// Nodes covered: the built tiles times 8.
    std::uint32_t nodeCount() const { return m_nodeCount; }
    const GlBuffer& nodeCells() const { return m_cells; }
    const GlBuffer& links() const { return m_links; }
    std::size_t bytes() const { return m_cells.size() + m_links.size(); }
    /// {stage, options, nodes, bytes}.
    nlohmann::json toJson() const;

  private:
    OctreeNeighboursOptions m_options;
    ShaderProgram m_cellsPass;
    ShaderProgram m_linksPass;
    GlBuffer m_cells;
    GlBuffer m_links;
    std::uint32_t m_nodeCount = 0;
};

}  // namespace svogi
