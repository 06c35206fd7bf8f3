#include "gpu/scene/gbuffer.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"

namespace svogi {

GBufferStage::GBufferStage(int width, int height)
    : m_width(0),
      m_height(0),
      m_program(ShaderProgram::fromFiles("gbuffer", {"gbuffer.vert.glsl", "gbuffer.frag.glsl"})),
      m_camera("gbuffer.camera") {
    m_camera.check(m_program);
    allocate(width, height);
}

void GBufferStage::resize(int width, int height) {
    if (width != m_width || height != m_height)
        allocate(width, height);
}

void GBufferStage::allocate(int width, int height) {
    SVOGI_CHECK(width > 0 && height > 0, "G-buffer size {}x{} is not positive", width, height);
    m_width = width;
    m_height = height;
    m_position = makePixelImage("gbuffer.position", GL_RGBA32F, width, height);
    m_normal = makePixelImage("gbuffer.normal", GL_RGBA16F, width, height);
    m_baseColor = makePixelImage("gbuffer.base_color", GL_RGBA16F, width, height);
    m_emission = makePixelImage("gbuffer.emission", GL_RGBA16F, width, height);
    m_depth = makePixelImage("gbuffer.depth", GL_DEPTH_COMPONENT32F, width, height);
    m_framebuffer = GlFramebuffer(GlFramebufferDesc{"gbuffer.framebuffer"});
    m_framebuffer.attachColor(0, m_position);
    m_framebuffer.attachColor(1, m_normal);
    m_framebuffer.attachColor(2, m_baseColor);
    m_framebuffer.attachColor(3, m_emission);
    m_framebuffer.attachDepth(m_depth);
    m_framebuffer.checkComplete();
}

void GBufferStage::run(const GpuScene& scene, const CameraMatrices& camera, GpuTimer* timer) {
    GpuTimer::Scope scope(timer, stage::kGBuffer);
    m_framebuffer.bind();
    for (int i = 0; i < 4; ++i)
        m_framebuffer.clearColor(i, glm::vec4(0.0f));
    m_framebuffer.clearDepth(1.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    m_camera.set(camera);
    m_program.use();
    scene.draw();
    glDisable(GL_DEPTH_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::size_t GBufferStage::bytes() const {
    return m_position.bytes() + m_normal.bytes() + m_baseColor.bytes() + m_emission.bytes() +
           m_depth.bytes();
}

}  // namespace svogi
