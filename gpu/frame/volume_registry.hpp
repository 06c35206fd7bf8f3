#pragma once
// The volumes a frame can render with, by RenderOptions::volume: the one place that names them
// (docs/architecture.md, "Adding a volume"). Each gets its own options from the frame's.

#include "core/scene/scene.hpp"
#include "gpu/frame/render_options.hpp"
#include "gpu/volume/frame_volume.hpp"

#include <memory>

namespace svogi {

/// The volume `options.volume` names, for `scene`; checks its settings and limits, and
/// allocates nothing large (each volume allocates at the first frame that reads voxels).
std::unique_ptr<FrameVolume> makeFrameVolume(const Scene& scene, const RenderOptions& options);

}  // namespace svogi
