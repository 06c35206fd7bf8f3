#pragma once
// Stage "gbuffer": rasterises the scene from the camera into the attributes deferred
// shading needs (docs/architecture.md, pipeline step 6, first half).
//
// Options: width, height (pixels).
// Inputs:  GpuScene (vertex array, materials, base-colour textures); CameraMatrices.
// Outputs: | texture  | format  | contents                                         |
//          |----------|---------|--------------------------------------------------|
//          | position | RGBA32F | xyz world position; w = 1 where a surface is seen |
//          | normal   | RGBA16F | xyz unit shading normal facing the camera; w roughness |
//          | base     | RGBA16F | rgb linear base colour; a metallic               |
//          | emission | RGBA16F | rgb emitted radiance; a = material index + 1     |
//          | depth    | DEPTH32F|                                                  |

#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/scene/camera_block.hpp"
#include "gpu/scene/camera_matrices.hpp"
#include "gpu/scene/gpu_scene.hpp"

namespace svogi {

class GBufferStage {
  public:
    GBufferStage(int width, int height);

    void run(const GpuScene& scene, const CameraMatrices& camera, GpuTimer* timer = nullptr);
    /// Reallocates the targets for a new image size (the viewer traces fewer pixels while the
    /// camera moves); the program is kept.
    void resize(int width, int height);

    const GlTexture& position() const { return m_position; }
    const GlTexture& normal() const { return m_normal; }
    const GlTexture& baseColor() const { return m_baseColor; }
    const GlTexture& emission() const { return m_emission; }
    int width() const { return m_width; }
    int height() const { return m_height; }
    std::size_t bytes() const;

  private:
    void allocate(int width, int height);

    int m_width;
    int m_height;
    GlTexture m_position;
    GlTexture m_normal;
    GlTexture m_baseColor;
    GlTexture m_emission;
    GlTexture m_depth;
    GlFramebuffer m_framebuffer;
    ShaderProgram m_program;
    CameraBlock m_camera;
};

}  // namespace svogi
