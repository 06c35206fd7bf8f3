#include "gpu/octree/octree_bounce.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"
#include "gpu/octree/octree_sampling.hpp"
#include "gpu/platform/dispatch.hpp"
#include "gpu/volume/volume_sampling.hpp"
#include "shaders/shared/bindings.h"
#include "shaders/shared/octree_types.h"

#include <string>
#include <vector>

namespace svogi {

OctreeBounceStage::OctreeBounceStage()
    : m_sampling("voxel_bounce.octree.sampling"), m_params("voxel_bounce.octree.params") {}

ShaderProgram& OctreeBounceStage::program() {
    if (!m_program) {
        // Kept only once its blocks checked out: a failed check is thrown again next time.
        const std::vector<ShaderDefine> defines = {{"SVOGI_VOLUME_OCTREE", "1"}};
        ShaderProgram built =
            ShaderProgram::fromFiles("voxel_bounce.octree", {"voxel_bounce.comp.glsl"}, defines);
        m_sampling.check(built);
        m_params.check(built);
        m_program = std::move(built);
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
    const std::size_t bytes =
        std::max<std::size_t>(16, std::size_t(count) * SVOGI_LEAF_RADIANCE_BYTES);
    SVOGI_CHECK(direct.size() >= std::size_t(count) * SVOGI_LEAF_RADIANCE_BYTES,
                "voxel_bounce: the direct leaf radiance holds fewer than the {} leaves", count);
    if (!m_leafValues || m_leafValues.size() < bytes)
        m_leafValues = GlBuffer(GlBufferDesc{"voxel_bounce.leaf_values", bytes});
    ShaderProgram& p = program();
    for (int b = 1; b < bounces; ++b) {
        {
            GpuTimer::Scope scope(timer, stage::kVoxelBounce);
            VoxelBounceParams params = gatherConeParams(cone, volume.grid());
            params.leafCount = count;
            params.firstLeafNode = leaves.firstLeafNode();
            m_params.set(params);
            VolumeSamplingParams sampling =
                coneMarchParams(volume.grid(), volume.levelCount(), cone.stepFactor,
                                cone.emptySpaceSkipping, false);
            SVOGI_CHECK(bindForSampling(volume, sampling),
                        "voxel_bounce: the octree is not filtered");
            m_sampling.set(sampling);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
            leaves.albedo().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_ALBEDO_BINDING);
            leaves.normal().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_NORMAL_BINDING);
            volume.cells().tileCells().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_TILE_CELL_BINDING);
            direct.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_DIRECT_BINDING);
            m_leafValues.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_BOUNCED_BINDING);
            dispatch1d(p, count);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        }
        volume.filter(m_leafValues, timer);
    }
}

}  // namespace svogi
