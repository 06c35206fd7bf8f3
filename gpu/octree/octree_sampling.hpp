#pragma once
// The octree behind the sampling interface of shaders/include/cone_tracing.glsl
// (shaders/include/octree_volume_sampling.glsl): its node pool, node bricks and brick pools.

#include "gpu/octree/octree_volume.hpp"
#include "gpu/platform/shader_program.hpp"

namespace svogi {

/// The octree's node pool and node bricks (SSBOs), its brick pool on unit 10 and, when it has
/// them, its directional bricks on unit 15. Returns false, binding no structure, when the
/// octree is not built and filtered yet.
bool bindForSampling(ShaderProgram& program, const OctreeVolume& volume);

}  // namespace svogi
