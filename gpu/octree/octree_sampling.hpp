#pragma once
// The octree behind the sampling interface of shaders/include/cone_tracing.glsl
// (shaders/include/octree_volume_sampling.glsl): its node pool, node bricks and brick pools.

#include "gpu/octree/octree_volume.hpp"
#include "shaders/shared/volume_sampling_params.h"

namespace svogi {

/// The octree's node pool and node bricks (SSBOs), its brick pool on unit 10 and, when it has
/// them, its directional bricks on unit 15, and its members of `params` (the level count, the
/// pools' sizes, whether it is anisotropic). Returns false, binding no structure, when the
/// octree is not built and filtered yet.
bool bindForSampling(const OctreeVolume& volume, VolumeSamplingParams& params);

}  // namespace svogi
