#include "core/compare/black_frame.hpp"
#include "core/setting_names.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace svogi {

float blackFrameThreshold() {
    return srgbToLinear(0.5f / 255.0f);
}

float peakValue(const Image& image) {
    float peak = 0.0f;
    for (const glm::vec4& p : image.pixels())
        peak = std::max({peak, p.r, p.g, p.b});
    return peak;
}

nlohmann::json BlackFrameCheck::toJson() const {
    nlohmann::json json = {{"black", black}, {"peak", peak}};
    if (surfaceCoverage)
        json["surface_coverage"] = *surfaceCoverage;
    if (!warning.empty())
        json["warning"] = warning;
    return json;
}

namespace {

bool inside(const Bounds3f& b, const glm::vec3& p) {
    return !b.isEmpty() && glm::all(glm::greaterThanEqual(p, b.min)) &&
           glm::all(glm::lessThanEqual(p, b.max));
}

std::string point(const glm::vec3& p) {
    return fmt::format("({:.4g}, {:.4g}, {:.4g})", p.x, p.y, p.z);
}

}  // namespace

BlackFrameCheck checkBlackFrame(float peak, std::optional<double> surfaceCoverage,
                                const FrameView& view) {
    BlackFrameCheck check;
    check.peak = peak;
    // NaN pixels are refused elsewhere; a NaN peak is not called black.
    check.black = peak < blackFrameThreshold();
    if (!check.black)
        return check;
    check.surfaceCoverage = surfaceCoverage;
    const std::string bounds = view.sceneBounds.isEmpty() ? std::string("empty")
                                                          : point(view.sceneBounds.min) + " to " +
                                                                point(view.sceneBounds.max);
    const std::string camera = point(view.cameraPosition);
    if (surfaceCoverage && *surfaceCoverage == 0.0) {
        check.warning = fmt::format(
            "the frame is black: no surface in view (the camera at {} looks away from the "
            "scene, whose bounds are {}, or the scene is behind it, beyond its far plane or too "
            "far to cover a pixel); {} and {}, or {}, choose another view",
            camera, bounds, settingName("eye"), settingName("target"), settingName("camera"));
    } else if (!surfaceCoverage) {
        check.warning = fmt::format(
            "the frame is black (this view runs no G-buffer, so whether surfaces are in view is "
            "not known): check the view of the camera at {} against the scene's bounds {}, and "
            "the lights",
            camera, bounds);
    } else if (!view.sceneHasLightSource) {
        check.warning =
            fmt::format("the frame is black: the scene has no light source ({} or {} add one)",
                        settingName("sun"), settingName("light"));
    } else {
        check.warning = fmt::format(
            "the frame is black: surfaces fill {:.1f}% of the view but none is lit ({}the "
            "lights do not reach what the camera sees: shadowed, out of range or too weak)",
            100.0 * *surfaceCoverage,
            inside(view.sceneBounds, view.cameraPosition)
                ? fmt::format("the camera at {} is inside the scene's bounds and may be inside "
                              "a closed mesh, or ",
                              camera)
                : "");
    }
    return check;
}

}  // namespace svogi
