#version 450
// Octree build, initialise pass (gpu/octree/octree_build.hpp): clears the nodes of level uBuild.level, the
// tiles just allocated (dispatched indirectly over the range octree_args wrote), since the pool
// is reused between builds and never cleared as a whole.

layout(local_size_x = 64) in;

#include "include/octree_common.glsl"

// The pass's parameters: `uBuild`, an OctreeBuildParams.
#include "shared/octree_build_params.h"

void main() {
    const uint first = octreeInfo[SVOGI_INFO_LEVEL_FIRST_NODE + uBuild.level];
    const uint end = octreeInfo[SVOGI_INFO_LEVEL_FIRST_NODE + uBuild.level + 1u];
    const uint i = linearInvocationIndex();
    if (i >= end - first) return;
    nodeChild[first + i] = 0u;
}
