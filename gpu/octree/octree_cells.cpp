#include "gpu/octree/octree_cells.hpp"
#include "core/stage_names.hpp"

#include "gpu/platform/dispatch.hpp"

#include "core/error.hpp"
#include "core/reference/voxel_fragments.hpp"
#include "shaders/shared/bindings.h"
#include "shaders/shared/octree_types.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace svogi {

namespace {

// OctreeLevelParams in std140: 4 scalars of 4 bytes, packed.
static_assert(offsetof(OctreeLevelParams, log2Resolution) == 12);
static_assert(sizeof(OctreeLevelParams) == 16);

#define SVOGI_LEVEL_MEMBER(m) SVOGI_UNIFORM_MEMBER(OctreeLevelParams, "uLevelPass", m)
constexpr UniformBlockMember kOctreeLevelParamsMembers[] = {
    SVOGI_LEVEL_MEMBER(level),
    SVOGI_LEVEL_MEMBER(firstNode),
    SVOGI_LEVEL_MEMBER(nodeCount),
    SVOGI_LEVEL_MEMBER(log2Resolution),
};
#undef SVOGI_LEVEL_MEMBER

}  // namespace

OctreeCellsStage::OctreeCellsStage()
    : m_cellsPass(ShaderProgram::fromFiles("octree_node_cells", {"octree_node_cells.comp.glsl"})),
      m_brickPass(
          ShaderProgram::fromFiles("octree_brick_pointers", {"octree_brick_pointers.comp.glsl"})),
      m_counter(GlBufferDesc{"octree_brick_counter", 16}),
      m_params("octree_cells.params", SVOGI_OCTREE_LEVEL_PARAMS_BINDING, "OctreeLevelBlock",
               kOctreeLevelParamsMembers) {
    m_params.check(m_cellsPass);
    m_params.check(m_brickPass);
}

std::vector<std::uint32_t> OctreeCellsStage::downloadNodeCells(std::uint32_t firstNode,
                                                               std::uint32_t count) const {
    SVOGI_CHECK(std::uint64_t(firstNode) + count <= m_nodeCount,
                "octree_cells: nodes {} to {} of {}", firstNode, std::uint64_t(firstNode) + count,
                m_nodeCount);
    std::vector<std::uint32_t> cells(count, 0xFFFFFFFFu);
    if (count == 0)
        return cells;
    const std::uint32_t firstTile = firstNode / SVOGI_TILE_NODES;
    const std::uint32_t lastTile = (firstNode + count - 1) / SVOGI_TILE_NODES;
    const std::vector<std::uint32_t> tiles =
        m_cells.downloadValues<std::uint32_t>(firstTile, lastTile - firstTile + 1);
    for (std::uint32_t k = 0; k < count; ++k) {
        const std::uint32_t node = firstNode + k, tile = node / SVOGI_TILE_NODES;
        const std::uint32_t parent = tiles[tile - firstTile];
        if (parent == 0xFFFFFFFFu || (tile == 0 && node != 0))
            continue;
        const glm::uvec3 octant = glm::uvec3(node, node >> 1, node >> 2) & 1u;
        cells[k] = packVoxelPosition(2u * unpackVoxelPosition(parent) + octant);
    }
    return cells;
}

nlohmann::json OctreeCellsStage::toJson() const {
    return {{"stage", "octree_cells"},
            {"nodes", m_nodeCount},
            {"bricks", m_brickCount},
            {"directional_bricks", m_directionalBrickCount},
            {"bytes", bytes()}};
}

void OctreeCellsStage::run(const OctreeBuildStage& octree, GpuTimer* timer) {
    SVOGI_CHECK(octree.levelCount() >= 1, "octree_cells: the octree was not built");
    GpuTimer::Scope scope(timer, stage::kOctreeCells);
    m_nodeCount = octree.tileCount() * SVOGI_TILE_NODES;
    const std::size_t cellBytes = std::size_t(octree.tileCount()) * 4;
    if (!m_cells || m_cells.size() < cellBytes)
        m_cells = GlBuffer(GlBufferDesc{"octree_tile_cells", cellBytes});
    m_cells.fillUint32(0xFFFFFFFFu);
    // Tile 0: the root's virtual parent, cell 0, so that the root's cell is 2 x 0 + octant 0.
    const std::array<std::uint32_t, 1> rootCell{0u};
    m_cells.uploadValues(std::span<const std::uint32_t>(rootCell));
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);

    octree.nodePool().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_POOL_BINDING);
    octree.info().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_OCTREE_INFO_BINDING);
    m_cells.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_TILE_CELL_BINDING);
    const auto log2N = static_cast<unsigned>(octree.levelCount() - 1);
    const std::vector<std::uint32_t>& first = octree.levelFirstNode();
    for (unsigned level = 0; level < log2N; ++level) {  // leaves have no children
        m_params.set({level, first[level], first[level + 1] - first[level], log2N});
        dispatch1d(m_cellsPass, first[level + 1] - first[level]);
        // The next level's cells read what this level wrote.
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }

    // Brick pointers, level by level (the virtual brick 0 first), for the nodes above the leaves.
    const std::size_t pointerBytes = std::max<std::size_t>(std::size_t(first[log2N]) * 4, 4);
    if (!m_nodeBricks || m_nodeBricks.size() < pointerBytes)
        m_nodeBricks = GlBuffer(GlBufferDesc{"octree_node_bricks", pointerBytes});
    m_nodeBricks.clearToZero();
    // Words: the counter, then its value after the directional levels (<= L - 3).
    const std::array<std::uint32_t, 2> start{1u, 1u};
    m_counter.uploadValues(std::span<const std::uint32_t>(start));
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    m_nodeBricks.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_BRICK_BINDING);
    m_counter.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_BRICK_COUNTER_BINDING);
    for (unsigned level = 0; level < log2N; ++level) {
        m_params.set({level, first[level], first[level + 1] - first[level], log2N});
        dispatch1d(m_brickPass, first[level + 1] - first[level]);
        if (level + 2 == log2N) {  // the last directional level, L - 3
            glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
            glCopyNamedBufferSubData(m_counter.id(), m_counter.id(), 0, 4, 4);
        }
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    // The pools are sized from these: one read-back, in the static part of the build.
    const std::vector<std::uint32_t> counts = m_counter.downloadValues<std::uint32_t>(0, 2);
    m_brickCount = counts[0];
    // Level L - 3 exists from 3 levels on; with 2, only the virtual brick (the root, mip 1) is
    // directional; with 1 level there is no level above the leaves.
    m_directionalBrickCount = log2N >= 2 ? counts[1] : (log2N >= 1 ? 1u : 0u);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
}

}  // namespace svogi
