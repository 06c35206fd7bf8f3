#include "gpu/octree/octree_bricks.hpp"

#include "gpu/platform/dispatch.hpp"

#include "core/cpu_octree_bricks.hpp"
#include "core/error.hpp"
#include "shaders/shared/octree_types.h"

#include <algorithm>
#include <string>
#include <vector>

namespace svogi {

namespace {

std::vector<ShaderDefine> filterDefines() {
    return {{"SVOGI_LEAF_VALUE_BINDING", std::to_string(OctreeFilterStage::kLeafValueBinding)},
            {"SVOGI_NODE_VALUE_BINDING", std::to_string(OctreeFilterStage::kNodeValueBinding)},
            {"SVOGI_DIRECTIONAL_VALUE_BINDING",
             std::to_string(OctreeFilterStage::kDirectionalValueBinding)},
            {"SVOGI_NODE_CELL_BINDING", std::to_string(OctreeNeighboursStage::kNodeCellBinding)},
            {"SVOGI_NEIGHBOUR_BINDING", std::to_string(OctreeNeighboursStage::kNeighbourBinding)}};
}

// An RGBA16F pool of b^3 bricks (3b texels per axis), linear filtering.
GlTexture makeBrickPool(const char* label, std::uint32_t b) {
    const int size = static_cast<int>(3 * b);
    return GlTexture(GlTextureDesc{.label = label,
                                   .target = GL_TEXTURE_3D,
                                   .format = GL_RGBA16F,
                                   .width = size,
                                   .height = size,
                                   .depth = size});
}

}  // namespace

nlohmann::json OctreeFilterOptions::toJson() const {
    return {{"memory_budget_bytes", memoryBudgetBytes}, {"anisotropic", anisotropic}};
}

OctreeFilterStage::OctreeFilterStage(const OctreeFilterOptions& options)
    : m_options(options),
      m_values(ShaderProgram::fromFiles("octree_node_values", {"octree_node_values.comp.glsl"},
                                        filterDefines())),
      m_bricks(ShaderProgram::fromFiles("octree_bricks", {"octree_bricks.comp.glsl"},
                                        filterDefines())) {}

nlohmann::json OctreeFilterStage::toJson() const {
    return {{"stage", "octree_filter"},
            {"options", m_options.toJson()},
            {"bricks_per_axis", m_bricksPerAxis},
            {"directional_bricks_per_axis", m_directionalBricksPerAxis},
            {"bytes", bytes()}};
}

void OctreeFilterStage::run(const OctreeBuildStage& octree, const OctreeNeighboursStage& neighbours,
                            const GlBuffer& leafValues, GpuTimer* timer) {
    SVOGI_CHECK(octree.levelCount() >= 1, "octree_filter: the octree was not built");
    const std::uint32_t nodeCount = octree.tileCount() * SVOGI_TILE_NODES;
    SVOGI_CHECK(neighbours.nodeCount() == nodeCount,
                "octree_filter: neighbour links for {} nodes, the octree has {}",
                neighbours.nodeCount(), nodeCount);
    const std::vector<std::uint32_t>& first = octree.levelFirstNode();
    const auto log2N = static_cast<unsigned>(octree.levelCount() - 1);
    const std::uint32_t leafCount = first[log2N + 1] - first[log2N];
    SVOGI_CHECK(leafValues && leafValues.size() >= std::size_t(leafCount) * 16,
                "octree_filter: '{}' holds {} bytes, less than {} leaf values", leafValues.label(),
                leafValues.size(), leafCount);

    const std::uint32_t interior = first[log2N];
    const std::uint32_t b = brickPoolBricksPerAxis(nodeCount);
    const std::uint32_t bd =
        m_options.anisotropic && interior > 0 ? brickPoolBricksPerAxis(6 * interior) : 0;
    GLint max3d = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
    SVOGI_CHECK(3 * std::int64_t(std::max(b, bd)) <= max3d,
                "octree_filter: a brick pool of {}^3 texels for {} nodes exceeds "
                "GL_MAX_3D_TEXTURE_SIZE {}",
                3 * std::max(b, bd), nodeCount, max3d);
    const auto poolBytesOf = [](std::uint32_t bricks) {
        return std::size_t(27) * bricks * bricks * bricks * 8;
    };
    const std::size_t valueBytes = std::size_t(nodeCount) * 16;
    const std::size_t directionalBytes = std::size_t(6) * interior * 16;
    const std::size_t total =
        poolBytesOf(b) + valueBytes + (bd > 0 ? poolBytesOf(bd) + directionalBytes : 0);
    SVOGI_CHECK(total <= m_options.memoryBudgetBytes,
                "octree_filter: {} nodes need {} bytes, more than the budget of {} bytes",
                nodeCount, total, m_options.memoryBudgetBytes);
    GpuTimer::Scope scope(timer, "octree_filter");
    if (!m_nodeValues || m_nodeValues.size() < valueBytes)
        m_nodeValues = GlBuffer(GlBufferDesc{"octree_node_values", valueBytes});
    if (b != m_bricksPerAxis) {
        m_brickPool = makeBrickPool("octree_brick_pool", b);
        m_bricksPerAxis = b;
    }
    const std::size_t directionalBufferBytes = bd > 0 ? directionalBytes : 16;
    if (!m_directionalValues || m_directionalValues.size() < directionalBufferBytes)
        m_directionalValues =
            GlBuffer(GlBufferDesc{"octree_directional_values", directionalBufferBytes});
    if (bd != m_directionalBricksPerAxis) {
        m_directionalPool =
            bd > 0 ? makeBrickPool("octree_directional_brick_pool", bd) : GlTexture();
        m_directionalBricksPerAxis = bd;
    }
    m_interiorNodes = interior;
    // Unused nodes (1..7 of tile 0, the pool's tail) write no brick: their texels read 0.
    m_nodeValues.clearToZero();
    m_directionalValues.clearToZero();
    m_brickPool.clear(0, GL_RGBA, GL_FLOAT);
    if (bd > 0)
        m_directionalPool.clear(0, GL_RGBA, GL_FLOAT);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);

    octree.nodePool().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_POOL_BINDING);
    octree.info().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_OCTREE_INFO_BINDING);
    neighbours.nodeCells().bindBase(GL_SHADER_STORAGE_BUFFER,
                                    OctreeNeighboursStage::kNodeCellBinding);
    neighbours.links().bindBase(GL_SHADER_STORAGE_BUFFER, OctreeNeighboursStage::kNeighbourBinding);
    leafValues.bindBase(GL_SHADER_STORAGE_BUFFER, kLeafValueBinding);
    m_nodeValues.bindBase(GL_SHADER_STORAGE_BUFFER, kNodeValueBinding);
    m_directionalValues.bindBase(GL_SHADER_STORAGE_BUFFER, kDirectionalValueBinding);

    const int directions = bd > 0 ? 6 : 0;
    m_values.setUniform("uInteriorNodes", interior);
    for (unsigned level = log2N + 1; level-- > 0;) {
        const std::uint32_t count = first[level + 1] - first[level];
        m_values.setUniform("uFirstNode", first[level]);
        m_values.setUniform("uNodeCount", count);
        m_values.setUniform("uLeafLevel", level == log2N ? 1u : 0u);
        m_values.setUniform("uChildrenAreLeaves", level + 1 == log2N ? 1u : 0u);
        for (int d = -1; d < (level < log2N ? directions : 0); ++d) {
            m_values.setUniform("uDirection", d);
            dispatch1d(m_values, count);
        }
        // The level above reads these values.
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }

    m_bricks.setUniform("uLog2Resolution", log2N);
    m_bricks.setUniform("uInteriorNodes", interior);
    for (int d = -1; d < directions; ++d) {
        const GlTexture& pool = d < 0 ? m_brickPool : m_directionalPool;
        pool.bindImage(kBrickPoolUnit, 0, GL_WRITE_ONLY);
        m_bricks.setUniform("uDirection", d);
        m_bricks.setUniform("uBricksPerAxis", d < 0 ? b : bd);
        for (unsigned level = 0; level <= (d < 0 ? log2N : log2N - 1); ++level) {
            m_bricks.setUniform("uLevel", level);
            m_bricks.setUniform("uFirstNode", first[level]);
            m_bricks.setUniform("uNodeCount", first[level + 1] - first[level]);
            dispatch1d(m_bricks, first[level + 1] - first[level]);
        }
    }
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                    GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

}  // namespace svogi
