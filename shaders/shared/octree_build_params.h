// The octree build's parameters (stage "octree_build", gpu/octree/octree_build.hpp), one std140
// uniform block shared by C++ and GLSL, as cone_trace_params.h is: the flag, allocate, args and
// init passes read it as `uBuild`; OctreeBuildStage sets it before each. The relayout pass of a
// dynamic insert has its own block (octree_relayout_params.h).
#ifndef SVOGI_OCTREE_BUILD_PARAMS_H
#define SVOGI_OCTREE_BUILD_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct OctreeBuildParams {
    // The flag pass: fragments firstFragment .. + fragmentCount (a dynamic insert: the dynamic
    // meshes' only).
    SVOGI_UINT fragmentCount;
    SVOGI_UINT firstFragment;
    SVOGI_UINT wordsPerFragment;
    SVOGI_UINT log2Resolution;  // L - 1: the leaves' level
    // The level a pass works on: the flag, allocate and args passes' own, the init pass's the
    // level just allocated.
    SVOGI_UINT level;
    // The allocate pass: with uniformRange != 0 the nodes rangeFirst .. + rangeCount, given by
    // the host, instead of the info buffer's range of the level.
    SVOGI_UINT uniformRange;
    SVOGI_UINT rangeFirst;
    SVOGI_UINT rangeCount;
    SVOGI_UINT maxGroupsX;  // the args pass: a dispatch's largest x
    SVOGI_UINT pad0;        // std140 rounds the block up to 16 bytes
    SVOGI_UINT pad1;
    SVOGI_UINT pad2;
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_OCTREE_BUILD_PARAMS_BINDING) uniform OctreeBuildBlock {
    OctreeBuildParams uBuild;
};
#endif

#endif
