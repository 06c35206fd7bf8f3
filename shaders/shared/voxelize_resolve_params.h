// The dense voxelizer's resolve (stage "voxelize_resolve", gpu/voxelize/voxelize.hpp): one
// std140 uniform block shared by C++ and GLSL, as cone_trace_params.h is, read as `uResolve` by
// voxelize_resolve.comp.glsl; VoxelizeStage sets it before each slab's dispatch.
#ifndef SVOGI_VOXELIZE_RESOLVE_PARAMS_H
#define SVOGI_VOXELIZE_RESOLVE_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct VoxelizeResolveParams {
    // The dispatch starts at this slab-local voxel (a dynamic update resolves only the box its
    // meshes reach; 0 otherwise) and ends before resolveEnd (it is rounded up to whole groups).
    SVOGI_IVEC3 resolveOrigin;
    SVOGI_INT resolution;  // N
    SVOGI_IVEC3 resolveEnd;
    // The slab the sums hold (include/voxel_output_dense.glsl): z in [slabZ0, slabZ0 +
    // slabDepth).
    SVOGI_INT slabZ0;
    SVOGI_INT slabDepth;
    SVOGI_FLOAT emissionUnit;  // with emission: the fixed-point sums' unit
    SVOGI_UINT pad0;           // std140 rounds the block up to 16 bytes
    SVOGI_UINT pad1;
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_VOXELIZE_RESOLVE_PARAMS_BINDING) uniform VoxelizeResolveBlock {
    VoxelizeResolveParams uResolve;
};
#endif

#endif
