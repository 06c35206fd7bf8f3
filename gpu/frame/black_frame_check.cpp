#include "gpu/frame/black_frame_check.hpp"

#include "core/scene/scene_lighting.hpp"
#include "gpu/platform/gl.hpp"

#include <algorithm>
#include <vector>

namespace svogi {

std::optional<double> surfaceCoverage(const RenderPipeline& pipeline) {
    const std::vector<StageDecision>& plan = pipeline.stagePlan();
    const bool ran = std::any_of(plan.begin(), plan.end(), [](const StageDecision& d) {
        return d.stage == "gbuffer" && d.ran;
    });
    if (!ran)
        return std::nullopt;
    const std::vector<glm::vec4> positions =
        pipeline.gbuffer().position().downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
    if (positions.empty())
        return std::nullopt;
    const auto seen = std::count_if(positions.begin(), positions.end(),
                                    [](const glm::vec4& p) { return p.w > 0.5f; });
    return static_cast<double>(seen) / static_cast<double>(positions.size());
}

BlackFrameCheck checkBlackFrame(RenderPipeline& pipeline, const Image& image) {
    const float peak = peakValue(image);
    const FrameView view{.cameraPosition = pipeline.viewCamera().position,
                         .sceneBounds = pipeline.scene().bounds(),
                         .sceneHasLightSource = hasLightSource(pipeline.scene())};
    // The read-back only for a black frame: a bright one needs no cause.
    const bool black = peak < blackFrameThreshold();
    return checkBlackFrame(peak, black ? surfaceCoverage(pipeline) : std::nullopt, view);
}

}  // namespace svogi
