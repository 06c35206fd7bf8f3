#include "gpu/frame/indirect_filter.hpp"

#include "core/error.hpp"

namespace svogi {

bool IndirectFilterStage::needed(const ConeTraceOptions& options) {
    const bool gathers = options.mode == ConeTraceMode::Gi ||
                         options.mode == ConeTraceMode::Indirect ||
                         options.mode == ConeTraceMode::Ao;
    return options.interleavedCones && options.terms.diffuse && gathers;
}

void IndirectFilterStage::run(const ConeTraceOptions& options, const GBufferStage& gbuffer,
                              ConeTraceStage& coneTrace, float voxelSize, GpuTimer* timer) {
    SVOGI_CHECK(needed(options),
                "the indirect filter needs an interleaved diffuse gather (mode {})",
                toString(options.mode));
    if (!m_program)
        m_program = ShaderProgram::fromFiles("indirect_filter", {"indirect_filter.comp.glsl"});
    GpuTimer::Scope scope(timer, "indirect_filter");
    m_program.setUniform("uMode", static_cast<int>(options.mode));
    m_program.setUniform("uPlaneTolerance", voxelSize);
    gbuffer.position().bindUnit(11);
    gbuffer.normal().bindUnit(12);
    gbuffer.baseColor().bindUnit(13);
    coneTrace.gather().bindUnit(15);
    coneTrace.output().bindImage(0, 0, GL_READ_WRITE);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    m_program.dispatchInvocations(glm::uvec3(static_cast<unsigned>(gbuffer.width()),
                                             static_cast<unsigned>(gbuffer.height()), 1u));
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                    GL_TEXTURE_UPDATE_BARRIER_BIT);
}

}  // namespace svogi
