#include "gpu/frame/present.hpp"
#include "core/stage_names.hpp"

#include <glm/glm.hpp>

namespace svogi {

PresentStage::PresentStage()
    : m_program(ShaderProgram::fromFiles("present", {"present.vert.glsl", "present.frag.glsl"})),
      m_sampler(GlSamplerDesc{
          .label = "present.sampler", .minFilter = GL_LINEAR, .magFilter = GL_LINEAR}),
      m_vertexArray(GlVertexArrayDesc{"present.vertex_array"}) {}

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
    m_program.setUniform("uLeft", 0);
    m_program.setUniform("uRight", 1);
    m_program.setUniform("uSplit", right != nullptr ? 1 : 0);
    m_program.setUniform("uWindowSize",
                         glm::vec2(static_cast<float>(width), static_cast<float>(height)));
    m_program.use();
    m_vertexArray.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindSampler(0, 0);
    glBindSampler(1, 0);
}

}  // namespace svogi
