#pragma once
// A frame that comes out black: the rule that says so and the likely cause, from what is cheap
// to know after the frame (issue 24, item 3). Black is every pixel darker than half a step of
// an 8-bit sRGB image (the PNG shows only zeros). The cause is told apart by the G-buffer's
// coverage (the fraction of pixels where the camera sees a surface): none means the camera
// sees no geometry (it looks away from the scene, or the scene is behind it or beyond its far
// plane); some means surfaces are in view but unlit (the camera inside a closed mesh, lights
// that do not reach what it sees, or no light source at all).

#include "core/io/image.hpp"
#include "core/scene/bounds.hpp"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace svogi {

/// The brightest linear value below which an 8-bit sRGB encoding rounds to 0: half of its
/// first step, 0.5 / 255, decoded (linear 1.5e-4).
float blackFrameThreshold();

/// What is known about the view when the check runs.
struct FrameView {
    glm::vec3 cameraPosition{0.0f};
    Bounds3f sceneBounds;
    bool sceneHasLightSource = true;  ///< a light or an emissive material (hasLightSource)
};

struct BlackFrameCheck {
    bool black = false;
    float peak = 0.0f;  ///< the largest linear r, g or b of the frame
    /// Fraction of pixels with a surface; measured only for a black frame (and only when the
    /// G-buffer ran).
    std::optional<double> surfaceCoverage;
    /// One line naming the likely cause, for a black frame; empty otherwise.
    std::string warning;

    /// {"black", "peak", "surface_coverage" (when measured), "warning" (when black)}.
    nlohmann::json toJson() const;
};

/// The largest linear r, g or b of the image (0 for an empty one).
float peakValue(const Image& image);

/// The check for a frame of peak `peak`: `surfaceCoverage` as measured (none when it could not
/// be); the warning names the likely cause.
BlackFrameCheck checkBlackFrame(float peak, std::optional<double> surfaceCoverage,
                                const FrameView& view);

}  // namespace svogi
