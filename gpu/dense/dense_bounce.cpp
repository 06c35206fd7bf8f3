#include "gpu/dense/dense_bounce.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"
#include "gpu/dense/dense_sampling.hpp"
#include "gpu/volume/volume_sampling.hpp"

namespace svogi {

namespace {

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

}  // namespace

DenseBounceStage::DenseBounceStage()
    : m_sampling("voxel_bounce.dense.sampling"), m_params("voxel_bounce.dense.params") {}

ShaderProgram& DenseBounceStage::program() {
    if (!m_program) {
        // Kept only once its blocks checked out: a failed check is thrown again next time.
        ShaderProgram built = ShaderProgram::fromFiles(
            "voxel_bounce.dense", {"voxel_bounce.comp.glsl"}, {{"SVOGI_VOLUME_DENSE", "1"}});
        m_sampling.check(built);
        m_params.check(built);
        m_program = std::move(built);
    }
    return m_program;
}

void DenseBounceStage::run(DenseVolume& volume, MipFilterStage& filter,
                           const ConeTraceOptions& cone, int bounces, GpuTimer* timer) {
    checkVoxelBounces(bounces);
    if (bounces == 1)
        return;
    SVOGI_CHECK(volume.albedo && volume.normal && volume.radiance,
                "voxel_bounce: the dense volume is not allocated");
    if (!m_direct || m_direct.levelSize(0) != volume.radiance.levelSize(0)) {
        m_direct = levelZeroLike(volume.radiance, "voxel_bounce.direct");
        m_bounced = levelZeroLike(volume.radiance, "voxel_bounce.bounced");
    }
    ShaderProgram& p = program();
    // The injection's image stores and the filter's are done before the copy and the gather.
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                    GL_TEXTURE_UPDATE_BARRIER_BIT);
    copyLevelZero(volume.radiance, m_direct);
    const auto n = static_cast<unsigned>(volume.resolution());
    for (int b = 1; b < bounces; ++b) {
        {
            GpuTimer::Scope scope(timer, stage::kVoxelBounce);
            VoxelBounceParams params = gatherConeParams(cone, volume.grid);
            params.resolution = volume.resolution();
            m_params.set(params);
            VolumeSamplingParams sampling = coneMarchParams(
                volume.grid, volume.levels(), cone.stepFactor, cone.emptySpaceSkipping, false);
            bindForSampling(volume, sampling);
            m_sampling.set(sampling);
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

}  // namespace svogi
