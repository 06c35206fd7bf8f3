#pragma once
// Saves the draw state that the voxelization draws change (draw framebuffer, viewport, and the
// capabilities a voxelization turns off) and restores it on scope exit, so that a stage that
// rasterizes into an attachment-less framebuffer (gpu/voxelize, gpu/solid_voxelize) can run
// between others without side effects on their state.

#include <epoxy/gl.h>

#include <array>
#include <cstddef>

namespace svogi {

class DrawStateGuard {
  public:
    DrawStateGuard() {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_framebuffer);
        glGetIntegerv(GL_VIEWPORT, m_viewport.data());
        for (std::size_t i = 0; i < kCaps.size(); ++i)
            m_enabled[i] = glIsEnabled(kCaps[i]);
    }
    ~DrawStateGuard() {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(m_framebuffer));
        glViewport(m_viewport[0], m_viewport[1], m_viewport[2], m_viewport[3]);
        for (std::size_t i = 0; i < kCaps.size(); ++i) {
            if (m_enabled[i] == GL_TRUE)
                glEnable(kCaps[i]);
            else
                glDisable(kCaps[i]);
        }
    }
    DrawStateGuard(const DrawStateGuard&) = delete;
    DrawStateGuard& operator=(const DrawStateGuard&) = delete;

  private:
    static constexpr std::array<GLenum, 5> kCaps = {GL_CULL_FACE, GL_DEPTH_TEST, GL_SCISSOR_TEST,
                                                    GL_RASTERIZER_DISCARD, GL_MULTISAMPLE};
    GLint m_framebuffer = 0;
    std::array<GLint, 4> m_viewport{};
    std::array<GLboolean, 5> m_enabled{};
};

/// The state both voxelizations rasterize with (call inside a DrawStateGuard's scope): the
/// attachment-less `framebuffer` bound for drawing, an N x N viewport, and no culling, depth,
/// scissor or rasterizer-discard test and no multisampling, so that every triangle, either
/// winding, gives its fragments at the pixel centres.
inline void setVoxelizationDrawState(GLuint framebuffer, int size) {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, size, size);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_RASTERIZER_DISCARD);
    glDisable(GL_MULTISAMPLE);
}

}  // namespace svogi
