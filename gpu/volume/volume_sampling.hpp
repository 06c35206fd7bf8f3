#pragma once
// Binds a volume for the cone-tracing sampling interface (shaders/include/cone_tracing.glsl over
// dense_volume_sampling.glsl or octree_volume_sampling.glsl): what every program that traces
// cones through the voxels sets, the camera's cone trace (ConeTraceStage) and the voxels' own
// bounce (VoxelBounceStage).

#include "core/voxel_grid_map.hpp"
#include "gpu/dense/dense_volume.hpp"
#include "gpu/octree/octree_volume.hpp"
#include "gpu/platform/shader_program.hpp"

namespace svogi {

/// The march's uniforms (cone_tracing.glsl): the grid of `levels` mip levels, the sample
/// spacing, empty-space skipping and sample counting.
void setConeMarchUniforms(ShaderProgram& program, const VoxelGridMap& grid, int levels,
                          float stepFactor, bool emptySpaceSkipping, bool countSamples);

/// The dense volume's radiance mips on unit 10 and, when it has them, its directional levels
/// on units 15-20 (+x, -x, +y, -y, +z, -z).
void bindForSampling(ShaderProgram& program, const DenseVolume& volume);

/// The octree's node pool and node bricks (SSBOs), its brick pool on unit 10 and, when it has
/// them, its directional bricks on unit 15. Returns false, binding no structure, when the
/// octree is not built and filtered yet.
bool bindForSampling(ShaderProgram& program, const OctreeVolume& volume);

}  // namespace svogi
