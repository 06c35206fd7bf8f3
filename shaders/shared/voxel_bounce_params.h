// The voxels' bounce parameters (stage "voxel_bounce", gpu/dense/dense_bounce.hpp and
// gpu/octree/octree_bounce.hpp): one std140 uniform block shared by C++ and GLSL, as
// cone_trace_params.h is, read as `uBounce` by voxel_bounce.comp.glsl. gatherConeParams()
// (gpu/volume/volume_sampling.hpp) gives the gather's cones, each volume's stage its voxels.
#ifndef SVOGI_VOXEL_BOUNCE_PARAMS_H
#define SVOGI_VOXEL_BOUNCE_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct VoxelBounceParams {
    // The diffuse cones of a voxel's gather (the camera's: ConeTraceOptions).
    SVOGI_INT coneCount;
    SVOGI_FLOAT aperture;     // radians, full angle
    SVOGI_FLOAT tilt;         // radians between the normal and the outer cones
    SVOGI_FLOAT coneOffset;   // world units per voxel of the surface's layer
    SVOGI_FLOAT maxDistance;  // world units
    SVOGI_FLOAT aoDistance;   // world units
    // The voxels: the dense volume's side, or the octree's leaves from node firstLeafNode.
    SVOGI_INT resolution;
    SVOGI_UINT leafCount;
    SVOGI_UINT firstLeafNode;
    SVOGI_UINT pad0;  // std140 rounds the block up to 16 bytes
    SVOGI_UINT pad1;
    SVOGI_UINT pad2;
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_VOXEL_BOUNCE_PARAMS_BINDING) uniform VoxelBounceBlock {
    VoxelBounceParams uBounce;
};
#endif

#endif
