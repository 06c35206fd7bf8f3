#pragma once
// A texture view (glTextureView): another texture name over the storage of an immutable
// texture, read through a different internal format of the same view class. GpuScene reads
// its GL_SRGB8_ALPHA8 texture array through a GL_RGBA8 view for textures that hold data
// (normal and metallic-roughness maps), which must not be sRGB-decoded. The view owns no
// storage: it must not outlive the texture's use (GL keeps the storage alive while either
// name exists, so destruction order does not matter).

#include "gpu/platform/gl_objects.hpp"

#include <string>

namespace svogi {

class GlTextureView {
  public:
    /// An empty handle (id() == 0).
    GlTextureView() = default;
    /// A view of all levels and layers of `texture` (same target) in `format`; svogi::Error
    /// when the texture is empty.
    GlTextureView(const GlTexture& texture, GLenum format, const std::string& label);

    GLuint id() const { return m_name.get(); }
    explicit operator bool() const { return id() != 0; }
    /// glBindTextureUnit.
    void bindUnit(GLuint unit) const;

  private:
    detail::UniqueName<detail::DeleteTexture> m_name;
};

}  // namespace svogi
