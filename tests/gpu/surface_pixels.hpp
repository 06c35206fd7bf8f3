#pragma once
// The pixels of a rendered frame that see a surface, with the G-buffer's position and normal
// beside the shaded radiance: how the renderer tests compare a frame with an analytic value
// at each visible point. Shared by the GPU test files.

#include "core/io/image.hpp"
#include "gpu/frame/render_pipeline.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace svogi::test {

struct SurfacePixel {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 radiance;
};

inline std::vector<SurfacePixel> surfacePixels(const RenderPipeline& p) {
    const auto pos = p.gbuffer().position().downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
    const auto nrm = p.gbuffer().normal().downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
    Image image = p.readImage();
    image.flipVertically();  // back to GL's bottom-up rows, as the G-buffer is
    std::vector<SurfacePixel> out;
    for (std::size_t i = 0; i < pos.size(); ++i)
        if (pos[i].w > 0.0f)
            out.push_back({glm::vec3(pos[i]), glm::vec3(nrm[i]), glm::vec3(image.pixels()[i])});
    return out;
}

}  // namespace svogi::test
