#include "gpu/frame/present.hpp"
#include "core/stage_names.hpp"

#include <glm/glm.hpp>

#include <cstddef>

namespace svogi {

namespace {

// PresentParams in std140: the vec2, then 2 scalars.
static_assert(offsetof(PresentParams, split) == 8);
static_assert(sizeof(PresentParams) == 16);
#define SVOGI_PRESENT_MEMBER(m) SVOGI_UNIFORM_MEMBER(PresentParams, "uPresent", m)
constexpr UniformBlockMember kPresentParamsMembers[] = {
    SVOGI_PRESENT_MEMBER(windowSize),
    SVOGI_PRESENT_MEMBER(split),
    SVOGI_PRESENT_MEMBER(pad0),
};
#undef SVOGI_PRESENT_MEMBER

}  // namespace

PresentStage::PresentStage()
    : m_program(ShaderProgram::fromFiles("present", {"present.vert.glsl", "present.frag.glsl"})),
      m_sampler(GlSamplerDesc{
          .label = "present.sampler", .minFilter = GL_LINEAR, .magFilter = GL_LINEAR}),
      m_vertexArray(GlVertexArrayDesc{"present.vertex_array"}),
      m_params("present.params", SVOGI_PRESENT_PARAMS_BINDING, "PresentBlock",
               kPresentParamsMembers) {
    m_params.check(m_program);
}

void PresentStage::run(const GlTexture& left, const GlTexture* right, int width, int height,
                       GpuTimer* timer) {
    GpuTimer::Scope scope(timer, stage::kPresent);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    left.bindUnit(0);
    (right != nullptr ? *right : left).bindUnit(1);
    m_sampler.bindUnit(0);
    m_sampler.bindUnit(1);
    PresentParams params{};
    params.windowSize = glm::vec2(static_cast<float>(width), static_cast<float>(height));
    params.split = right != nullptr ? 1 : 0;
    m_params.set(params);
    m_program.use();
    m_vertexArray.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindSampler(0, 0);
    glBindSampler(1, 0);
}

}  // namespace svogi
