#pragma once
// One pool of the octree's 3x3x3 bricks in a brick format (core/reference/brick_format.hpp;
// docs/octree.md, "Brick formats"): GL_TEXTURE_3D of 3B texels per axis holding B^3 bricks,
// brick p at texel 3 (p % B, (p / B) % B, p / B^2), linear filtering, unwritten texels 0.
//   rgba16f: colour() is RGBA16F (premultiplied radiance and opacity), opacity() is empty;
//   compact: colour() is RGB9_E5 (premultiplied radiance), opacity() R16 (opacity); the filter
//            writes their codes, encoded in the shader (shaders/include/brick_format.glsl),
//            through R32UI and R16UI views of them (image units take no RGB9_E5).
// The filter writes it through image units (bindImages), cone tracing samples it (bindSamplers):
// the shaders read the format from their define SVOGI_BRICK_COMPACT (octree_bricks.comp.glsl) or
// from uVolume.compactBricks (octree_volume_sampling.glsl).

#include "core/reference/brick_format.hpp"
#include "gpu/platform/gl_objects.hpp"

#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace svogi {

class BrickPool {
  public:
    BrickPool() = default;
    /// B^3 bricks of `format`; `label` names the textures (label and label + "_opacity").
    BrickPool(const char* label, std::uint32_t bricksPerAxis, BrickFormat format);

    explicit operator bool() const { return static_cast<bool>(m_colour); }
    BrickFormat format() const { return m_format; }
    std::uint32_t bricksPerAxis() const { return m_bricksPerAxis; }
    const GlTexture& colour() const { return m_colour; }
    const GlTexture& opacity() const { return m_opacity; }
    /// Bytes of its textures.
    std::size_t bytes() const { return m_colour.bytes() + m_opacity.bytes(); }

    /// Every texel to 0.
    void clear();
    /// For writing: the colour at image unit `colourUnit`, the opacity (compact) at
    /// `opacityUnit`: rgba16f as RGBA16F, compact through its R32UI and R16UI views.
    void bindImages(unsigned colourUnit, unsigned opacityUnit) const;
    /// For sampling: the colour at texture unit `colourUnit`, the opacity (compact) at
    /// `opacityUnit`.
    void bindSamplers(unsigned colourUnit, unsigned opacityUnit) const;
    /// Every texel as RGBA float ((3B)^3, x fastest), the opacity of the compact format in a: the
    /// stored values exactly (tests, read-backs).
    std::vector<glm::vec4> downloadTexels() const;

  private:
    BrickFormat m_format = BrickFormat::Rgba16f;
    std::uint32_t m_bricksPerAxis = 0;
    GlTexture m_colour;
    GlTexture m_opacity;
    // compact: the integer views the filter writes through (declared after what they view, so
    // destroyed first).
    GlTexture m_colourCodes;
    GlTexture m_opacityCodes;
};

}  // namespace svogi
