// The voxels' lighting parameters, shared by both injections (stages "inject_light" and
// "octree_inject", gpu/volume/voxel_lighting.hpp): one std140 uniform block shared by C++ and
// GLSL, as cone_trace_params.h is. prepareVoxelLighting fills it and checks its layout against
// each program; shaders/include/voxel_lighting.glsl declares it as `uLighting`. The region and
// the leaves are the caller's; the rest is the grid's, the lights' and the options'.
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
    SVOGI_INT resolution;  // voxels per side of the finest level
    // The voxels lit: [regionLo, regionHi) of the finest level; the others keep their radiance.
    SVOGI_IVEC3 regionLo;
    SVOGI_UINT leafCount;  // the octree's injection: its leaves, node firstLeafNode on
    SVOGI_IVEC3 regionHi;
    SVOGI_UINT firstLeafNode;
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_VOXEL_LIGHTING_PARAMS_BINDING) uniform VoxelLightingBlock {
    VoxelLightingParams uLighting;
};
#endif

#endif
