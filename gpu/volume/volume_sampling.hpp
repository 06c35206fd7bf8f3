#pragma once
// What every program that traces cones through a volume sets, whatever the volume: the march's
// parameters of shaders/include/cone_tracing.glsl (a VolumeSamplingParams block) and the
// diffuse cones of a voxel's own gather (shaders/include/diffuse_gather.glsl, more bounces; a
// VoxelBounceParams block). Each volume binds its own structures
// (FrameVolume::bindForSampling: gpu/dense/dense_sampling.hpp, gpu/octree/octree_sampling.hpp).

#include "core/grid/voxel_grid_map.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"
#include "gpu/volume/cone_options.hpp"

#include "shaders/shared/volume_sampling_params.h"
#include "shaders/shared/voxel_bounce_params.h"

#include <string>

namespace svogi {

/// The most bounces of light the voxels take (--bounces; each costs a gather and a filter).
inline constexpr int kMaxVoxelBounces = 8;
/// Throws svogi::Error unless 1 <= bounces <= kMaxVoxelBounces.
void checkVoxelBounces(int bounces);

/// The march's and the grid's members of the sampling interface's block (cone_tracing.glsl):
/// the grid of `levels` mip levels, the sample spacing, empty-space skipping and sample
/// counting. The volume adds its own (FrameVolume::bindForSampling).
VolumeSamplingParams coneMarchParams(const VoxelGridMap& grid, int levels, float stepFactor,
                                     bool emptySpaceSkipping, bool countSamples);

/// The diffuse cones of `cone` for a voxel's gather of the light around it
/// (shaders/voxel_bounce.comp.glsl) over `grid`; the stage adds its voxels.
VoxelBounceParams gatherConeParams(const ConeTraceOptions& cone, const VoxelGridMap& grid);

/// The sampling interface's block, one per stage that traces cones; check() it against each
/// program when it links, set() it before each dispatch.
class VolumeSamplingBlock : public UniformBlock<VolumeSamplingParams> {
  public:
    explicit VolumeSamplingBlock(std::string label);
};

/// The voxels' bounce block (voxel_bounce_params.h), one per bounce stage.
class VoxelBounceBlock : public UniformBlock<VoxelBounceParams> {
  public:
    explicit VoxelBounceBlock(std::string label);
};

}  // namespace svogi
