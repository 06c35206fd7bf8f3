// The solid voxelizer's parameters (stage "solid_voxelize", gpu/voxelize/solid_voxelize.hpp):
// one std140 uniform block shared by C++ and GLSL, as cone_trace_params.h is, read as `uSolid`
// by the fill's three stages (solid_voxelize.{vert,geom,frag}.glsl) and the merge
// (solid_voxelize_merge.comp.glsl); SolidVoxelizeStage sets it once per run (no pass changes
// it).
#ifndef SVOGI_SOLID_VOXELIZE_PARAMS_H
#define SVOGI_SOLID_VOXELIZE_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct SolidVoxelizeParams {
    // The grid: a vertex's grid position is (position - gridOrigin) * inverseVoxelSize.
    SVOGI_VEC3 gridOrigin;
    SVOGI_FLOAT inverseVoxelSize;
    SVOGI_INT resolution;       // N
    SVOGI_UINT wordsPerColumn;  // the fill: max(1, N / 32)
    SVOGI_UINT wordCount;       // the merge: words of the bit buffers
    SVOGI_UINT pad0;            // std140 rounds the block up to 16 bytes
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_SOLID_VOXELIZE_PARAMS_BINDING) uniform SolidVoxelizeBlock {
    SolidVoxelizeParams uSolid;
};
#endif

#endif
