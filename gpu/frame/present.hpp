#pragma once
// Stage "present" (the viewer only): draws the traced image into the window's default
// framebuffer, scaled to the window (bilinear, so the reduced image of a moving camera fills
// it), encoded to sRGB exactly as a PNG of svogi render is (clamped to [0, 1], then the sRGB
// curve), and for the split view the left half from one image and the right half from another
// with a one-pixel divider.
//
// Inputs:  one or two RGBA32F images of linear radiance (ConeTraceStage::output()).
// Outputs: the bound draw framebuffer's colour, over the given viewport.

#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"

#include <glm/glm.hpp>  // before the shared header: its struct holds a glm::vec2

#include "shaders/shared/present_params.h"

namespace svogi {

class PresentStage {
  public:
    PresentStage();

    /// Draws `left` over the whole of the default framebuffer (width x height pixels), or,
    /// when `right` is given, `left` for x < width / 2 and `right` from there on.
    void run(const GlTexture& left, const GlTexture* right, int width, int height,
             GpuTimer* timer = nullptr);

  private:
    ShaderProgram m_program;
    GlSampler m_sampler;
    GlVertexArray m_vertexArray;
    UniformBlock<PresentParams> m_params;  // set before each draw
};

}  // namespace svogi
