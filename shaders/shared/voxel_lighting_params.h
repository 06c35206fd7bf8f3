// The voxels' lighting parameters, shared by both injections (stages "inject_light" and
// "octree_inject", gpu/volume/voxel_lighting.hpp): one std140 uniform block shared by C++ and
// GLSL, as cone_trace_params.h is. prepareVoxelLighting fills it and checks its layout against
// each program; shaders/include/voxel_lighting.glsl declares it as `uLighting`.
#ifndef SVOGI_VOXEL_LIGHTING_PARAMS_H
#define SVOGI_VOXEL_LIGHTING_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct VoxelLightingParams {
    SVOGI_VEC4 gridOrigin;  // xyz: world position of voxel (0, 0, 0)'s minimum corner
    SVOGI_UINT lightCount;
    SVOGI_FLOAT voxelSize;     // m, the finest level's
    SVOGI_FLOAT normalOffset;  // m
    SVOGI_FLOAT constantBiasTexels;
    SVOGI_FLOAT slopeBiasTexels;
    SVOGI_FLOAT maxSlope;
    SVOGI_INT useShadows;  // 1: the lights' shadow maps are bound and read
    SVOGI_FLOAT pad0;      // std140 rounds the block up to 16 bytes
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_VOXEL_LIGHTING_PARAMS_BINDING) uniform VoxelLightingBlock {
    VoxelLightingParams uLighting;
};
#endif

#endif
