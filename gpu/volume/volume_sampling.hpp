#pragma once
// What every program that traces cones through a volume sets, whatever the volume: the march's
// uniforms of shaders/include/cone_tracing.glsl and the diffuse cones of a voxel's own gather
// (shaders/include/diffuse_gather.glsl, more bounces). Each volume binds its own structures
// (FrameVolume::bindForSampling: gpu/dense/dense_sampling.hpp, gpu/octree/octree_sampling.hpp).

#include "core/grid/voxel_grid_map.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/volume/cone_options.hpp"

namespace svogi {

/// The most bounces of light the voxels take (--bounces; each costs a gather and a filter).
inline constexpr int kMaxVoxelBounces = 8;
/// Throws svogi::Error unless 1 <= bounces <= kMaxVoxelBounces.
void checkVoxelBounces(int bounces);

/// The march's uniforms (cone_tracing.glsl): the grid of `levels` mip levels, the sample
/// spacing, empty-space skipping and sample counting.
void setConeMarchUniforms(ShaderProgram& program, const VoxelGridMap& grid, int levels,
                          float stepFactor, bool emptySpaceSkipping, bool countSamples);

/// The march's uniforms and the diffuse cones of `cone` for a voxel's gather of the light around
/// it (shaders/voxel_bounce.comp.glsl), over `grid` with `levels` levels.
void setGatherConeUniforms(ShaderProgram& program, const ConeTraceOptions& cone,
                           const VoxelGridMap& grid, int levels);

}  // namespace svogi
