#include "gpu/frame/indirect_filter.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"
#include "shaders/shared/bindings.h"

#include <cstddef>

namespace svogi {

namespace {

// IndirectFilterParams in std140: the mat4's four columns, then 5 scalars and the padding.
static_assert(offsetof(IndirectFilterParams, mode) == 64);
static_assert(offsetof(IndirectFilterParams, temporalHistory) == 64 + 4 * 4);
static_assert(sizeof(IndirectFilterParams) == 96);

#define SVOGI_FILTER_MEMBER(m) SVOGI_UNIFORM_MEMBER(IndirectFilterParams, "uFilter", m)
constexpr UniformBlockMember kIndirectFilterParamsMembers[] = {
    SVOGI_FILTER_MEMBER(previousViewProjection),
    SVOGI_FILTER_MEMBER(mode),
    SVOGI_FILTER_MEMBER(planeTolerance),
    SVOGI_FILTER_MEMBER(temporal),
    SVOGI_FILTER_MEMBER(historyValid),
    SVOGI_FILTER_MEMBER(temporalHistory),
    SVOGI_FILTER_MEMBER(pad0),
    SVOGI_FILTER_MEMBER(pad1),
    SVOGI_FILTER_MEMBER(pad2),
};
#undef SVOGI_FILTER_MEMBER

}  // namespace

IndirectFilterStage::IndirectFilterStage()
    : m_params("indirect_filter.params", SVOGI_INDIRECT_FILTER_PARAMS_BINDING,
               "IndirectFilterBlock", kIndirectFilterParamsMembers) {}

bool IndirectFilterStage::needed(const ConeTraceOptions& options) {
    const bool gathers = options.mode == ConeTraceMode::Gi ||
                         options.mode == ConeTraceMode::Indirect ||
                         options.mode == ConeTraceMode::Ao;
    return options.interleavedCones && options.terms.diffuse && gathers;
}

std::size_t IndirectFilterStage::bytes() const {
    return m_history[0].bytes() + m_history[1].bytes() + m_previousPosition.bytes();
}

void IndirectFilterStage::ensureHistory(int width, int height) {
    if (m_previousPosition && m_previousPosition.desc().width == width &&
        m_previousPosition.desc().height == height)
        return;
    m_history[0] = makePixelImage("indirect_filter.history0", GL_RGBA32F, width, height);
    m_history[1] = makePixelImage("indirect_filter.history1", GL_RGBA32F, width, height);
    m_previousPosition =
        makePixelImage("indirect_filter.previous_position", GL_RGBA32F, width, height);
    m_historyValid = false;
}

void IndirectFilterStage::run(const ConeTraceOptions& options, const GBufferStage& gbuffer,
                              ConeTraceStage& coneTrace, const CameraMatrices& camera,
                              float voxelSize, GpuTimer* timer) {
    SVOGI_CHECK(needed(options),
                "the indirect filter needs an interleaved diffuse gather (mode {})",
                toString(options.mode));
    if (!m_program) {
        ShaderProgram built =
            ShaderProgram::fromFiles("indirect_filter", {"indirect_filter.comp.glsl"});
        m_params.check(built);  // kept only once its block checked out
        m_program = std::move(built);
    }
    GpuTimer::Scope scope(timer, stage::kIndirectFilter);
    gbuffer.position().bindUnit(SVOGI_GBUFFER_POSITION_UNIT);
    gbuffer.normal().bindUnit(SVOGI_GBUFFER_NORMAL_UNIT);
    gbuffer.baseColor().bindUnit(SVOGI_GBUFFER_BASE_COLOR_UNIT);
    coneTrace.gather().bindUnit(SVOGI_GATHER_UNIT);
    coneTrace.output().bindImage(0, 0, GL_READ_WRITE);
    const bool temporal = options.temporalHistory > 0.0f;
    if (options.mode != m_historyMode)
        m_historyValid = false;
    m_historyMode = options.mode;
    if (!temporal) {
        m_historyValid = false;
    } else {
        ensureHistory(gbuffer.width(), gbuffer.height());
        m_history[m_current].bindUnit(SVOGI_HISTORY_UNIT);
        m_previousPosition.bindUnit(SVOGI_PREVIOUS_POSITION_UNIT);
        m_history[1 - m_current].bindImage(1, 0, GL_WRITE_ONLY);
    }
    IndirectFilterParams params{};
    params.previousViewProjection = m_previousViewProjection;
    params.mode = static_cast<int>(options.mode);
    params.planeTolerance = voxelSize;
    params.temporal = temporal ? 1 : 0;
    params.historyValid = temporal && m_historyValid ? 1 : 0;
    params.temporalHistory = options.temporalHistory;
    m_params.set(params);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    m_program.dispatchInvocations(glm::uvec3(static_cast<unsigned>(gbuffer.width()),
                                             static_cast<unsigned>(gbuffer.height()), 1u));
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                    GL_TEXTURE_UPDATE_BARRIER_BIT);
    if (temporal) {
        // This frame's positions and view for the next frame's reprojection.
        glCopyImageSubData(gbuffer.position().id(), GL_TEXTURE_2D, 0, 0, 0, 0,
                           m_previousPosition.id(), GL_TEXTURE_2D, 0, 0, 0, 0, gbuffer.width(),
                           gbuffer.height(), 1);
        m_previousViewProjection = camera.viewProjection;
        m_current = 1 - m_current;
        m_historyValid = true;
    }
}

}  // namespace svogi
