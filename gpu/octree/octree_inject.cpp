#include "gpu/octree/octree_inject.hpp"
#include "core/stage_names.hpp"

#include "gpu/platform/dispatch.hpp"

#include "core/error.hpp"
#include "shaders/shared/bindings.h"
#include "shaders/shared/octree_types.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace svogi {

OctreeInjectStage::OctreeInjectStage(const InjectLightOptions& options) : m_options(options) {
    SVOGI_CHECK(options.normalOffsetVoxels >= 0.0f && options.constantBiasTexels >= 0.0f &&
                    options.slopeBiasTexels >= 0.0f,
                "octree_inject: offsets and biases must be >= 0 (got {}, {}, {})",
                options.normalOffsetVoxels, options.constantBiasTexels, options.slopeBiasTexels);
}

nlohmann::json OctreeInjectStage::toJson() const {
    return {{"stage", "octree_inject"},
            {"options", m_options.toJson()},
            {"leaves", m_leafCount},
            {"bytes", bytes()}};
}

ShaderProgram& OctreeInjectStage::program(bool withEmission) {
    // Compiled on first use, like InjectLightStage: most scenes need only one of the two.
    ShaderProgram& p = m_programs[withEmission ? 1 : 0];
    if (!p) {
        std::vector<ShaderDefine> defines;
        if (withEmission)
            defines.push_back({"SVOGI_HAS_EMISSION", "1"});
        p = ShaderProgram::fromFiles(withEmission ? "octree_inject (emission)" : "octree_inject",
                                     {"octree_inject.comp.glsl"}, defines);
    }
    return p;
}

void OctreeInjectStage::run(const OctreeBuildStage& octree, const OctreeCellsStage& cells,
                            const OctreeLeavesStage& leaves, const VoxelGridMap& grid,
                            const ShadowMapStage& shadows, GpuTimer* timer,
                            const VoxelBox& region) {
    run(octree, cells, leaves, grid, shadows.lights(), &shadows, timer, region);
}

void OctreeInjectStage::run(const OctreeBuildStage& octree, const OctreeCellsStage& cells,
                            const OctreeLeavesStage& leaves, const VoxelGridMap& grid,
                            std::span<const GpuLight> lights, const ShadowMapStage* shadows,
                            GpuTimer* timer, const VoxelBox& region) {
    SVOGI_CHECK(octree.levelCount() >= 1, "octree_inject: the octree was not built");
    SVOGI_CHECK(grid.resolution() == (1 << (octree.levelCount() - 1)),
                "octree_inject: the grid has N = {}, the octree {} levels", grid.resolution(),
                octree.levelCount());
    const std::vector<std::uint32_t>& first = octree.levelFirstNode();
    const auto leafLevel = static_cast<std::size_t>(octree.levelCount() - 1);
    SVOGI_CHECK(leaves.firstLeafNode() == first[leafLevel] &&
                    leaves.leafCount() == first[leafLevel + 1] - first[leafLevel],
                "octree_inject: the leaves were not resolved from this octree");
    SVOGI_CHECK(cells.nodeCount() >= first[leafLevel + 1],
                "octree_inject: the neighbour stage covers {} nodes, the octree has {}",
                cells.nodeCount(), first[leafLevel + 1]);
    ShaderProgram& p = program(leaves.hasEmission());
    GpuTimer::Scope scope(timer, stage::kOctreeInject);

    m_leafCount = leaves.leafCount();
    // GL buffers need a size > 0; the buffer only grows, so re-injection reuses it.
    const std::size_t radianceBytes =
        std::max<std::size_t>(16, std::size_t(m_leafCount) * SVOGI_LEAF_RADIANCE_BYTES);
    SVOGI_CHECK(region.isEmpty() || (m_radiance && m_radiance.size() >= radianceBytes),
                "octree_inject: a region needs the radiance of a full run of this octree");
    if (!m_radiance || m_radiance.size() < radianceBytes)
        m_radiance = GlBuffer(GlBufferDesc{"octree_leaf_radiance", radianceBytes});
    const VoxelBox box = region.isEmpty() ? VoxelBox::whole(grid.resolution()) : region;
    VoxelLightingParams params{};
    params.regionLo = box.lo;
    params.regionHi = box.hi;
    params.leafCount = m_leafCount;
    params.firstLeafNode = leaves.firstLeafNode();
    // The same lighting set-up as InjectLightStage: voxel_lighting.glsl is the same code.
    prepareVoxelLighting(p, m_options, grid, lights, shadows, params, m_lighting, "octree_inject");

    // The leaf attributes and the cells may have just been written by their stages.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    leaves.albedo().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_ALBEDO_BINDING);
    leaves.normal().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_NORMAL_BINDING);
    if (leaves.hasEmission())
        leaves.emission().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_EMISSION_BINDING);
    cells.tileCells().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_TILE_CELL_BINDING);
    m_radiance.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_RADIANCE_BINDING);
    dispatch1d(p, m_leafCount);
    // Readers: the octree filter (SSBO) and downloads.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

}  // namespace svogi
