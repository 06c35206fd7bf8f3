#include "gpu/octree/octree_filter.hpp"
#include "core/stage_names.hpp"

#include "gpu/platform/dispatch.hpp"

#include "core/error.hpp"
#include "core/reference/cpu_octree_bricks.hpp"
#include "core/setting_names.hpp"
#include "shaders/shared/bindings.h"
#include "shaders/shared/octree_types.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace svogi {

namespace {

/// A brick pool, or, where the device refuses its textures (llvmpipe: Sponza's pools at 2048^3
/// past 2.08 GB), the error with the settings that make the pools smaller, where there are any.
BrickPool allocatePool(const char* label, std::uint32_t bricksPerAxis, BrickFormat format,
                       bool anisotropic) {
    try {
        return BrickPool(label, bricksPerAxis, format);
    } catch (const Error& e) {
        std::string smaller;
        if (anisotropic)
            smaller =
                fmt::format("the isotropic pool alone ({})", settingName("filtering", "isotropic"));
        if (format != BrickFormat::Compact)
            smaller += fmt::format("{}the compact bricks ({})", smaller.empty() ? "" : " and ",
                                   settingName("brick-format", "compact"));
        throw Error(
            fmt::format("{}{}; a pool split into several textures is not built", e.message(),
                        smaller.empty() ? "" : fmt::format("; {} take fewer bytes", smaller)));
    }
}

// OctreeFilterParams in std140: 12 scalars of 4 bytes, packed.
static_assert(offsetof(OctreeFilterParams, directionalStride) == 10 * 4);
static_assert(sizeof(OctreeFilterParams) == 48);

#define SVOGI_FILTER_MEMBER(m) SVOGI_UNIFORM_MEMBER(OctreeFilterParams, "uFilter", m)
constexpr UniformBlockMember kOctreeFilterParamsMembers[] = {
    SVOGI_FILTER_MEMBER(firstLeafNode),
    SVOGI_FILTER_MEMBER(leafLevel),
    SVOGI_FILTER_MEMBER(tiles),
    SVOGI_FILTER_MEMBER(level),
    SVOGI_FILTER_MEMBER(firstNode),
    SVOGI_FILTER_MEMBER(nodeCount),
    SVOGI_FILTER_MEMBER(facing),
    SVOGI_FILTER_MEMBER(log2Resolution),
    SVOGI_FILTER_MEMBER(bricksPerAxis),
    SVOGI_FILTER_MEMBER(directionalBricksPerAxis),
    SVOGI_FILTER_MEMBER(directionalStride),
    SVOGI_FILTER_MEMBER(pad0),
};
#undef SVOGI_FILTER_MEMBER

std::vector<ShaderDefine> filterDefines(bool directional) {
    return {{"SVOGI_FILTER_DIRECTIONAL", directional ? "1" : "0"}};
}

// The bricks pass also writes the pools in their format.
std::vector<ShaderDefine> brickDefines(bool directional, BrickFormat format) {
    std::vector<ShaderDefine> defines = filterDefines(directional);
    defines.push_back({"SVOGI_BRICK_COMPACT", format == BrickFormat::Compact ? "1" : "0"});
    return defines;
}

}  // namespace

nlohmann::json OctreeFilterOptions::toJson() const {
    return {{"memory_budget_bytes", memoryBudgetBytes},
            {"anisotropic", anisotropic},
            {"brick_format", brickFormatName(brickFormat)},
            {"keep_values", keepValues}};
}

OctreeFilterStage::OctreeFilterStage(const OctreeFilterOptions& options)
    : m_options(options),
      m_params("octree_filter.params", SVOGI_OCTREE_FILTER_PARAMS_BINDING, "OctreeFilterBlock",
               kOctreeFilterParamsMembers) {
    // The directional work is a compile-time variant: llvmpipe runs the isotropic programs at
    // half the cost when they do not carry the directional code behind a uniform branch.
    for (const bool directional : {false, true}) {
        if (directional && !options.anisotropic)
            break;
        const int v = directional ? 1 : 0;
        m_values[v] = ShaderProgram::fromFiles(
            directional ? "octree_node_values.directional" : "octree_node_values",
            {"octree_node_values.comp.glsl"}, filterDefines(directional));
        m_bricks[v] = ShaderProgram::fromFiles(
            directional ? "octree_bricks.directional" : "octree_bricks",
            {"octree_bricks.comp.glsl"}, brickDefines(directional, options.brickFormat));
        m_params.check(m_values[v]);
        m_params.check(m_bricks[v]);
    }
}

nlohmann::json OctreeFilterStage::toJson() const {
    return {{"stage", "octree_filter"},
            {"options", m_options.toJson()},
            {"bricks_per_axis", m_bricksPerAxis},
            {"directional_bricks_per_axis", m_directionalBricksPerAxis},
            {"bytes", bytes()}};
}

void OctreeFilterStage::run(const OctreeBuildStage& octree, const OctreeCellsStage& cells,
                            const GlBuffer& leafValues, GpuTimer* timer,
                            const GlBuffer* leafNormals) {
    SVOGI_CHECK(octree.levelCount() >= 1, "octree_filter: the octree was not built");
    const std::uint32_t tiles = octree.tileCount();
    SVOGI_CHECK(cells.nodeCount() == tiles * SVOGI_TILE_NODES,
                "octree_filter: node cells for {} nodes, the octree has {}", cells.nodeCount(),
                tiles * SVOGI_TILE_NODES);
    const std::vector<std::uint32_t>& first = octree.levelFirstNode();
    const auto leafLevel = static_cast<unsigned>(octree.levelCount() - 1);
    const std::uint32_t leafCount = first[leafLevel + 1] - first[leafLevel];
    SVOGI_CHECK(
        leafValues && leafValues.size() >= std::size_t(leafCount) * SVOGI_LEAF_RADIANCE_BYTES,
        "octree_filter: '{}' holds {} bytes, less than {} leaf values", leafValues.label(),
        leafValues.size(), leafCount);

    // The bricks the neighbour stage allotted (brick 0 the root's virtual parent); the
    // directional ones are the first directionalBrickCount(), those of levels <= L - 3.
    const std::uint32_t brickCount = std::max(cells.brickCount(), 1u);
    const std::uint32_t directionalStride =
        m_options.anisotropic ? cells.directionalBrickCount() : 0;
    const std::uint32_t b = brickPoolBricksPerAxis(brickCount);
    const std::uint32_t bd =
        directionalStride > 0 ? brickPoolBricksPerAxis(6 * directionalStride) : 0;
    GLint max3d = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
    SVOGI_CHECK(3 * std::int64_t(std::max(b, bd)) <= max3d,
                "octree_filter: a brick pool of {}^3 texels for {} bricks exceeds "
                "GL_MAX_3D_TEXTURE_SIZE {}",
                3 * std::max(b, bd), brickCount, max3d);
    const std::size_t texelBytes = brickTexelBytes(m_options.brickFormat);
    const auto poolBytesOf = [texelBytes](std::uint32_t bricks) {
        return std::size_t(27) * bricks * bricks * bricks * texelBytes;
    };
    const std::size_t valueBytes = std::size_t(tiles) * 16;
    const std::size_t directionalBytes = std::size_t(6) * tiles * 16;
    const std::size_t total =
        poolBytesOf(b) + valueBytes + (bd > 0 ? poolBytesOf(bd) + directionalBytes : 0);
    SVOGI_CHECK(total <= m_options.memoryBudgetBytes,
                "octree_filter: {} tiles need {} bytes, more than the budget of {} bytes", tiles,
                total, m_options.memoryBudgetBytes);
    GpuTimer::Scope scope(timer, stage::kOctreeFilter);
    if (!m_nodeValues || m_nodeValues.size() < valueBytes)
        m_nodeValues = GlBuffer(GlBufferDesc{"octree_node_values", valueBytes});
    if (b != m_bricksPerAxis) {
        m_brickPool =
            allocatePool("octree_brick_pool", b, m_options.brickFormat, m_options.anisotropic);
        m_bricksPerAxis = b;
    }
    const std::size_t directionalBufferBytes = bd > 0 ? directionalBytes : 16;
    if (!m_directionalValues || m_directionalValues.size() < directionalBufferBytes)
        m_directionalValues =
            GlBuffer(GlBufferDesc{"octree_directional_values", directionalBufferBytes});
    if (bd != m_directionalBricksPerAxis) {
        m_directionalPool = bd > 0 ? allocatePool("octree_directional_brick_pool", bd,
                                                  m_options.brickFormat, m_options.anisotropic)
                                   : BrickPool();
        m_directionalBricksPerAxis = bd;
    }
    m_tiles = tiles;
    m_directionalStride = directionalStride;
    // Texels no pass writes (the virtual brick's 26, the pool's tail) read 0.
    m_brickPool.clear();
    if (bd > 0)
        m_directionalPool.clear();
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);

    octree.nodePool().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_POOL_BINDING);
    octree.info().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_OCTREE_INFO_BINDING);
    cells.tileCells().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_TILE_CELL_BINDING);
    cells.nodeBricks().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_BRICK_BINDING);
    leafValues.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_VALUE_BINDING);
    m_nodeValues.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_VALUE_BINDING);
    m_directionalValues.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_DIRECTIONAL_VALUE_BINDING);
    OctreeFilterParams params{};
    params.firstLeafNode = first[leafLevel];
    params.leafLevel = leafLevel;
    params.tiles = tiles;

    // Node values, bottom-up from the level above the leaves; each level reads the one below.
    // One dispatch per level: the isotropic value and the 6 directional ones together.
    const bool directional = bd > 0;
    ShaderProgram& values = m_values[directional ? 1 : 0];
    const bool facing = directional && leafNormals != nullptr;
    params.facing = facing ? 1 : 0;
    if (facing)
        leafNormals->bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_NORMAL_BINDING);
    for (unsigned level = leafLevel; level-- > 0;) {
        const std::uint32_t count = first[level + 1] - first[level];
        params.firstNode = first[level];
        params.nodeCount = count;
        params.level = static_cast<std::int32_t>(level);
        m_params.set(params);
        dispatch1d(values, count);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }

    // Bricks, one dispatch per level (levels are independent of each other): the isotropic
    // ones hold the levels below the root down to the leaves (nodes up to L - 2), the
    // directional ones the levels above the leaves (nodes up to L - 3).
    m_brickPool.bindImages(kBrickPoolUnit, kBrickOpacityUnit);
    if (directional)
        m_directionalPool.bindImages(kDirectionalPoolUnit, kDirectionalOpacityUnit);
    for (int level = -1; level <= static_cast<int>(leafLevel) - 1; ++level) {
        const std::uint32_t count =
            level < 0 ? 1u : first[std::size_t(level) + 1] - first[std::size_t(level)];
        ShaderProgram& bricks =
            m_bricks[directional && level <= static_cast<int>(leafLevel) - 2 ? 1 : 0];
        params.log2Resolution = leafLevel;
        params.directionalStride = directionalStride;
        params.bricksPerAxis = b;
        params.directionalBricksPerAxis = std::max(bd, 1u);
        params.level = level;
        params.firstNode = level < 0 ? 0u : first[std::size_t(level)];
        params.nodeCount = count;
        m_params.set(params);
        dispatch1d(bricks, count);
    }
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                    GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    m_peakBytes = bytes();
    if (!m_options.keepValues) {
        // Scratch: the next run makes them again (a relight writes every value).
        m_nodeValues = GlBuffer();
        m_directionalValues = GlBuffer();
    }
}

}  // namespace svogi
