#include "gpu/octree/octree_neighbours.hpp"

#include "gpu/platform/dispatch.hpp"

#include "core/error.hpp"
#include "shaders/shared/octree_types.h"

#include <array>
#include <string>
#include <vector>

namespace svogi {

namespace {

std::vector<ShaderDefine> neighbourDefines(bool cellsPass) {
    return {{"SVOGI_NODE_CELL_BINDING", std::to_string(OctreeNeighboursStage::kNodeCellBinding)},
            {"SVOGI_NEIGHBOUR_BINDING", std::to_string(OctreeNeighboursStage::kNeighbourBinding)},
            {"SVOGI_NODE_CELLS_PASS", cellsPass ? "1" : "0"}};
}

}  // namespace

OctreeNeighboursStage::OctreeNeighboursStage(const OctreeNeighboursOptions& options)
    : m_options(options),
      m_cellsPass(ShaderProgram::fromFiles("octree_node_cells", {"octree_neighbours.comp.glsl"},
                                           neighbourDefines(true))),
      m_linksPass(ShaderProgram::fromFiles("octree_neighbours", {"octree_neighbours.comp.glsl"},
                                           neighbourDefines(false))) {}

nlohmann::json OctreeNeighboursStage::toJson() const {
    return {{"stage", "octree_neighbours"},
            {"options", m_options.toJson()},
            {"nodes", m_nodeCount},
            {"bytes", bytes()}};
}

void OctreeNeighboursStage::run(const OctreeBuildStage& octree, GpuTimer* timer) {
    SVOGI_CHECK(octree.levelCount() >= 1, "octree_neighbours: the octree was not built");
    GpuTimer::Scope scope(timer, "octree_neighbours");
    m_nodeCount = octree.tileCount() * SVOGI_TILE_NODES;
    const std::size_t cellBytes = std::size_t(m_nodeCount) * 4;
    if (!m_cells || m_cells.size() < cellBytes) {
        m_cells = GlBuffer(GlBufferDesc{"octree_node_cells", cellBytes});
        m_links = GlBuffer(GlBufferDesc{"octree_neighbour_links", cellBytes * kLinksPerNode});
    }
    m_cells.fillUint32(0xFFFFFFFFu);
    const std::array<std::uint32_t, 1> rootCell{0u};
    m_cells.uploadValues(std::span<const std::uint32_t>(rootCell));
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);

    octree.nodePool().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_POOL_BINDING);
    octree.info().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_OCTREE_INFO_BINDING);
    m_cells.bindBase(GL_SHADER_STORAGE_BUFFER, kNodeCellBinding);
    m_links.bindBase(GL_SHADER_STORAGE_BUFFER, kNeighbourBinding);
    const auto log2N = static_cast<unsigned>(octree.levelCount() - 1);
    const std::vector<std::uint32_t>& first = octree.levelFirstNode();
    for (ShaderProgram* pass : {&m_cellsPass, &m_linksPass}) {
        pass->setUniform("uLog2Resolution", log2N);
        for (unsigned level = 0; level <= log2N; ++level) {
            if (pass == &m_cellsPass && level == log2N)
                break;  // leaves have no children
            pass->setUniform("uLevel", level);
            pass->setUniform("uFirstNode", first[level]);
            pass->setUniform("uNodeCount", first[level + 1] - first[level]);
            dispatch1d(*pass, first[level + 1] - first[level]);
            // The next level's cells read what this level wrote.
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        }
    }
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
}

}  // namespace svogi
