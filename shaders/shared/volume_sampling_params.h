// The sampling interface's parameters (gpu/volume/volume_sampling.hpp): one std140 uniform block
// shared by C++ and GLSL, as cone_trace_params.h is, read as `uVolume` by the march
// (shaders/include/cone_tracing.glsl) and by each volume's sampling
// (dense_volume_sampling.glsl, octree_volume_sampling.glsl). Every program that traces cones
// (the cone trace, the voxels' bounce) sets it: coneMarchParams() gives the march's and the
// grid's members, the volume's bindForSampling its own.
#ifndef SVOGI_VOLUME_SAMPLING_PARAMS_H
#define SVOGI_VOLUME_SAMPLING_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct VolumeSamplingParams {
    // The grid: every volume's.
    SVOGI_VEC3 origin;      // world position of voxel (0, 0, 0)'s lower corner
    SVOGI_FLOAT extent;     // N h
    SVOGI_FLOAT voxelSize;  // h
    SVOGI_FLOAT maxLevel;   // log2(N)
    // The march.
    SVOGI_FLOAT stepFactor;        // sample spacing in texel layers (0.5 = two samples per layer)
    SVOGI_INT emptySpaceSkipping;  // 1: skip the samples of known empty regions
    SVOGI_INT countSamples;        // 1: add the samples taken and skipped to the counts buffer
    // The volume's own: 1 when its directional values are bound and read.
    SVOGI_INT anisotropic;
    // The octree's (0 for the dense volume).
    SVOGI_INT octreeLevelCount;    // L
    SVOGI_UINT brickPoolBricks;    // B, bricks per axis of the pool
    SVOGI_UINT directionalStride;  // directional bricks per direction
    SVOGI_UINT directionalBricks;  // bricks per axis of the directional pool
    SVOGI_INT compactBricks;       // 1: the compact brick format (opacity in a pool of its own)
    SVOGI_UINT pad1;
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_VOLUME_SAMPLING_PARAMS_BINDING) uniform VolumeSamplingBlock {
    VolumeSamplingParams uVolume;
};
#endif

#endif
