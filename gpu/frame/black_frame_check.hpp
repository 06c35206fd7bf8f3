#pragma once
// The black-frame check (core/compare/black_frame.hpp) of a pipeline's last frame: the image's
// peak, and for a black one the G-buffer's surface coverage (read back only then), the camera and
// the scene's bounds and light sources.

#include "core/compare/black_frame.hpp"
#include "gpu/frame/render_pipeline.hpp"

#include <optional>

namespace svogi {

/// The fraction of the last frame's pixels where the G-buffer saw a surface (position.w = 1);
/// none when no frame ran the G-buffer.
std::optional<double> surfaceCoverage(const RenderPipeline& pipeline);

/// checkBlackFrame for the pipeline's last frame, `image` its readImage().
BlackFrameCheck checkBlackFrame(RenderPipeline& pipeline, const Image& image);

}  // namespace svogi
