#include "gpu/frame/frame_aovs.hpp"

#include "gpu/frame/render_pipeline.hpp"

#include <glm/glm.hpp>

#include <cstring>
#include <utility>

namespace svogi {
namespace {

// A G-buffer target as an Image (top row first).
Image readTarget(const GlTexture& texture, int width, int height) {
    const std::vector<float> texels = texture.downloadValues<float>(GL_RGBA, GL_FLOAT);
    Image image(width, height);
    std::memcpy(image.data(), texels.data(), texels.size() * sizeof(float));
    image.flipVertically();
    return image;
}

}  // namespace

Image renderTerm(RenderPipeline& pipeline, ConeTraceMode mode) {
    const ConeTraceMode shown = pipeline.options().cone.mode;
    pipeline.options().cone.mode = mode;
    pipeline.renderFrame();
    pipeline.options().cone.mode = shown;
    return pipeline.readImage();
}

ImageChannels renderAovs(RenderPipeline& pipeline) {
    ImageChannels terms;
    for (const auto& [name, mode] : {std::pair{"direct", ConeTraceMode::Direct},
                                     std::pair{"indirect", ConeTraceMode::Indirect},
                                     std::pair{"specular", ConeTraceMode::Specular}})
        terms.add(renderTerm(pipeline, mode), name, {"R", "G", "B"});
    terms.add(renderTerm(pipeline, ConeTraceMode::Ao), "ao", {"Y"});
    // The frame in its own mode last, so that the pipeline's last frame is its own again (and
    // a second call finds the same): the same image as before the terms, whose voxels and light
    // did not change.
    ImageChannels layers;
    layers.add(renderTerm(pipeline, pipeline.options().cone.mode), "", {"R", "G", "B", "A"});
    layers.append(terms);

    const GBufferStage& g = pipeline.gbuffer();
    const int w = g.width(), h = g.height();
    layers.add(readTarget(g.baseColor(), w, h), "albedo", {"R", "G", "B"});
    layers.add(readTarget(g.emission(), w, h), "emission", {"R", "G", "B"});
    // The normal's w holds the roughness and the position's w whether a surface is seen.
    const Image position = readTarget(g.position(), w, h);
    Image normal = readTarget(g.normal(), w, h), depth(w, h);
    const CameraMatrices& camera = pipeline.camera();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::vec4& p = position.at(x, y);
            const bool seen = p.w > 0.5f;
            const float z = -(camera.view * glm::vec4(glm::vec3(p), 1.0f)).z;
            depth.at(x, y) = glm::vec4(seen ? z : kAovBackgroundDepth);
            if (!seen)
                normal.at(x, y) = glm::vec4(0.0f);
        }
    layers.add(normal, "N", {"X", "Y", "Z"});
    layers.add(depth, "", {"Z"});
    return layers;
}

}  // namespace svogi
