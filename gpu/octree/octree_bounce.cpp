#include "gpu/octree/octree_bounce.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"
#include "gpu/octree/octree_sampling.hpp"
#include "gpu/platform/dispatch.hpp"
#include "gpu/volume/volume_sampling.hpp"
#include "shaders/shared/bindings.h"

#include <string>
#include <vector>

namespace svogi {

ShaderProgram& OctreeBounceStage::program() {
    if (!m_program) {
        const std::vector<ShaderDefine> defines = {{"SVOGI_VOLUME_OCTREE", "1"}};
        m_program =
            ShaderProgram::fromFiles("voxel_bounce.octree", {"voxel_bounce.comp.glsl"}, defines);
    }
    return m_program;
}

void OctreeBounceStage::run(OctreeVolume& volume, const GlBuffer& direct,
                            const ConeTraceOptions& cone, int bounces, GpuTimer* timer) {
    checkVoxelBounces(bounces);
    if (bounces == 1)
        return;
    const OctreeLeavesStage& leaves = volume.leaves();
    const std::uint32_t count = leaves.leafCount();
    const std::size_t bytes = std::max<std::size_t>(16, std::size_t(count) * 16);
    SVOGI_CHECK(direct.size() >= std::size_t(count) * 16,
                "voxel_bounce: the direct leaf radiance holds fewer than the {} leaves", count);
    if (!m_leafValues || m_leafValues.size() < bytes)
        m_leafValues = GlBuffer(GlBufferDesc{"voxel_bounce.leaf_values", bytes});
    ShaderProgram& p = program();
    for (int b = 1; b < bounces; ++b) {
        {
            GpuTimer::Scope scope(timer, stage::kVoxelBounce);
            setGatherConeUniforms(p, cone, volume.grid(), volume.levelCount());
            SVOGI_CHECK(bindForSampling(p, volume), "voxel_bounce: the octree is not filtered");
            p.setUniform("uLeafCount", count);
            p.setUniform("uFirstLeafNode", leaves.firstLeafNode());
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
            leaves.albedo().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_ALBEDO_BINDING);
            leaves.normal().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_NORMAL_BINDING);
            volume.cells().nodeCells().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_CELL_BINDING);
            direct.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_DIRECT_BINDING);
            m_leafValues.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_BOUNCED_BINDING);
            dispatch1d(p, count);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        }
        volume.filter(m_leafValues, timer);
    }
}

}  // namespace svogi
