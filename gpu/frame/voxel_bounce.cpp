#include "gpu/frame/voxel_bounce.hpp"

#include "core/error.hpp"
#include "gpu/frame/volume_sampling.hpp"
#include "gpu/platform/dispatch.hpp"

#include <glm/gtc/constants.hpp>

#include <string>

namespace svogi {

namespace {

float radians(float degrees) {
    return degrees * glm::pi<float>() / 180.0f;
}

GlTexture levelZeroLike(const GlTexture& radiance, const char* label) {
    const glm::ivec3 size = radiance.levelSize(0);
    return GlTexture(GlTextureDesc{.label = label,
                                   .target = GL_TEXTURE_3D,
                                   .format = GL_RGBA16F,
                                   .width = size.x,
                                   .height = size.y,
                                   .depth = size.z,
                                   .levels = 1,
                                   .minFilter = GL_NEAREST,
                                   .magFilter = GL_NEAREST});
}

void copyLevelZero(const GlTexture& from, const GlTexture& to) {
    const glm::ivec3 size = from.levelSize(0);
    glCopyImageSubData(from.id(), GL_TEXTURE_3D, 0, 0, 0, 0, to.id(), GL_TEXTURE_3D, 0, 0, 0, 0,
                       size.x, size.y, size.z);
}

void checkBounces(int bounces) {
    SVOGI_CHECK(bounces >= 1 && bounces <= VoxelBounceStage::kMaxBounces,
                "--bounces {}: the voxels take 1 to {} bounces of light", bounces,
                VoxelBounceStage::kMaxBounces);
}

}  // namespace

ShaderProgram& VoxelBounceStage::program(bool dense) {
    ShaderProgram& p = m_programs[dense ? 0 : 1];
    if (!p) {
        std::vector<ShaderDefine> defines;
        if (dense) {
            defines.push_back({"SVOGI_VOLUME_DENSE", "1"});
        } else {
            defines = {
                {"SVOGI_VOLUME_OCTREE", "1"},
                {"SVOGI_LEAF_ALBEDO_BINDING", std::to_string(OctreeLeavesStage::kAlbedoBinding)},
                {"SVOGI_LEAF_NORMAL_BINDING", std::to_string(OctreeLeavesStage::kNormalBinding)},
                {"SVOGI_NODE_CELL_BINDING",
                 std::to_string(OctreeNeighboursStage::kNodeCellBinding)},
                {"SVOGI_LEAF_DIRECT_BINDING", std::to_string(kDirectBinding)},
                {"SVOGI_LEAF_BOUNCED_BINDING", std::to_string(kBouncedBinding)}};
        }
        p = ShaderProgram::fromFiles(dense ? "voxel_bounce.dense" : "voxel_bounce.octree",
                                     {"voxel_bounce.comp.glsl"}, defines);
    }
    return p;
}

void VoxelBounceStage::setConeUniforms(ShaderProgram& p, const ConeTraceOptions& cone,
                                       const VoxelGridMap& grid, int levels) {
    const auto h = static_cast<float>(grid.voxelSize());
    const auto extent = static_cast<float>(grid.extent());
    setConeMarchUniforms(p, grid, levels, cone.stepFactor, cone.emptySpaceSkipping, false);
    p.setUniform("uConeCount", cone.diffuseCones);
    p.setUniform("uAperture", radians(cone.diffuseApertureDeg));
    p.setUniform("uTilt", radians(cone.diffuseTiltDeg));
    p.setUniform("uConeOffset", cone.coneOffsetVoxels * h);
    p.setUniform("uMaxDistance", cone.maxDistance * extent);
    p.setUniform("uAoDistance", cone.aoDistance * extent);
}

void VoxelBounceStage::run(DenseVolume& volume, MipFilterStage& filter,
                           const ConeTraceOptions& cone, int bounces, GpuTimer* timer) {
    checkBounces(bounces);
    if (bounces == 1)
        return;
    SVOGI_CHECK(volume.albedo && volume.normal && volume.radiance,
                "voxel_bounce: the dense volume is not allocated");
    if (!m_direct || m_direct.levelSize(0) != volume.radiance.levelSize(0)) {
        m_direct = levelZeroLike(volume.radiance, "voxel_bounce.direct");
        m_bounced = levelZeroLike(volume.radiance, "voxel_bounce.bounced");
    }
    ShaderProgram& p = program(true);
    // The injection's image stores and the filter's are done before the copy and the gather.
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                    GL_TEXTURE_UPDATE_BARRIER_BIT);
    copyLevelZero(volume.radiance, m_direct);
    const auto n = static_cast<unsigned>(volume.resolution());
    for (int b = 1; b < bounces; ++b) {
        {
            GpuTimer::Scope scope(timer, "voxel_bounce");
            setConeUniforms(p, cone, volume.grid, volume.levels());
            p.setUniform("uResolution", volume.resolution());
            bindForSampling(p, volume);
            m_direct.bindImage(0, 0, GL_READ_ONLY);
            volume.albedo.bindImage(1, 0, GL_READ_ONLY);
            volume.normal.bindImage(2, 0, GL_READ_ONLY);
            m_bounced.bindImage(3, 0, GL_WRITE_ONLY);
            p.dispatchInvocations({n, n, n});
            glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
            copyLevelZero(m_bounced, volume.radiance);
            glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
        }
        filter.run(volume, timer);
    }
}

void VoxelBounceStage::run(OctreeVolume& volume, const GlBuffer& direct,
                           const ConeTraceOptions& cone, int bounces, GpuTimer* timer) {
    checkBounces(bounces);
    if (bounces == 1)
        return;
    const OctreeLeavesStage& leaves = volume.leaves();
    const std::uint32_t count = leaves.leafCount();
    const std::size_t bytes = std::max<std::size_t>(16, std::size_t(count) * 16);
    SVOGI_CHECK(direct.size() >= std::size_t(count) * 16,
                "voxel_bounce: the direct leaf radiance holds fewer than the {} leaves", count);
    if (!m_leafValues || m_leafValues.size() < bytes)
        m_leafValues = GlBuffer(GlBufferDesc{"voxel_bounce.leaf_values", bytes});
    ShaderProgram& p = program(false);
    for (int b = 1; b < bounces; ++b) {
        {
            GpuTimer::Scope scope(timer, "voxel_bounce");
            setConeUniforms(p, cone, volume.grid(), volume.levelCount());
            SVOGI_CHECK(bindForSampling(p, volume), "voxel_bounce: the octree is not filtered");
            p.setUniform("uLeafCount", count);
            p.setUniform("uFirstLeafNode", leaves.firstLeafNode());
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
            leaves.albedo().bindBase(GL_SHADER_STORAGE_BUFFER, OctreeLeavesStage::kAlbedoBinding);
            leaves.normal().bindBase(GL_SHADER_STORAGE_BUFFER, OctreeLeavesStage::kNormalBinding);
            volume.neighbours().nodeCells().bindBase(GL_SHADER_STORAGE_BUFFER,
                                                     OctreeNeighboursStage::kNodeCellBinding);
            direct.bindBase(GL_SHADER_STORAGE_BUFFER, kDirectBinding);
            m_leafValues.bindBase(GL_SHADER_STORAGE_BUFFER, kBouncedBinding);
            dispatch1d(p, count);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        }
        volume.filter(m_leafValues, timer);
    }
}

}  // namespace svogi
