#include "gpu/platform/texture_view.hpp"

#include "core/error.hpp"

namespace svogi {

GlTextureView::GlTextureView(const GlTexture& texture, GLenum format, const std::string& label) {
    SVOGI_CHECK(static_cast<bool>(texture), "texture view '{}': the texture is empty", label);
    // glTextureView needs a name that was never bound (glGenTextures, not glCreateTextures).
    GLuint id = 0;
    glGenTextures(1, &id);
    m_name = detail::UniqueName<detail::DeleteTexture>(id);
    const glm::ivec3 size = texture.levelSize(0);
    const GLuint layers =
        texture.target() == GL_TEXTURE_2D_ARRAY ? static_cast<GLuint>(size.z) : 1u;
    glTextureView(id, texture.target(), texture.id(), format, 0,
                  static_cast<GLuint>(texture.levels()), 0, layers);
    glObjectLabel(GL_TEXTURE, id, static_cast<GLsizei>(label.size()), label.data());
}

void GlTextureView::bindUnit(GLuint unit) const {
    glBindTextureUnit(unit, id());
}

}  // namespace svogi
