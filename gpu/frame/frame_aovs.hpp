#pragma once
// A frame's layers for compositing (`svogi render --aovs`, svogi.Renderer.aovs): the full image,
// each term the cone trace has, and the G-buffer's attributes, as one image of named channels.
// The terms are traced again with the frame's own voxels and light (the mode changes only the
// trace; the stage plan leaves out every other stage), so each layer is exactly what
// `svogi render --mode TERM` gives.
//
// | layer                          | channels           | what                                   |
// |--------------------------------|--------------------|----------------------------------------|
// | (beauty)                       | R G B A            | the frame as rendered (its mode)       |
// | direct, indirect, specular     | .R .G .B           | that term alone, linear radiance       |
// | ao                             | .Y                 | ambient occlusion (1: open)            |
// | albedo, emission               | .R .G .B           | the G-buffer's base colour, emission   |
// | N                              | .X .Y .Z           | the shading normal, world space, unit  |
// | Z                              | Z                  | depth along the view axis, m; 1e10 where
// no surface is seen |

#include "core/io/image_channels.hpp"
#include "gpu/volume/cone_options.hpp"

namespace svogi {

class RenderPipeline;

/// The depth written where no surface is seen (as Blender writes its Z pass).
inline constexpr float kAovBackgroundDepth = 1e10f;

/// The last frame's layers: one trace per term, then the frame in its own mode again, so the
/// pipeline's last frame stays its own.
ImageChannels renderAovs(RenderPipeline& pipeline);

/// The frame in `mode` (one more frame, whose plan traces only what that mode shows), with the
/// pipeline's mode put back after; the bench's term images too.
Image renderTerm(RenderPipeline& pipeline, ConeTraceMode mode);

}  // namespace svogi
