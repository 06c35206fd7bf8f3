#version 450
// Octree build, allocate pass (gpu/octree/octree_build.hpp): one invocation per node of level uLevel
// (dispatched indirectly, sizes from octree_args). A flagged node takes the next tile of the
// atomic tile counter; past the capacity it gets none and the overflow word counts it, so that
// the host can grow the pool and rebuild.

layout(local_size_x = 64) in;

#include "include/octree_common.glsl"

uniform uint uLevel;

void main() {
    const uint first = octreeInfo[SVOGI_INFO_LEVEL_FIRST_NODE + uLevel];
    const uint end = octreeInfo[SVOGI_INFO_LEVEL_FIRST_NODE + uLevel + 1u];
    const uint i = linearInvocationIndex();
    if (i >= end - first) return;
    const uint node = first + i;
    if ((nodeChild[node] & SVOGI_NODE_FLAG) == 0u) return;
    const uint tile = atomicAdd(octreeInfo[SVOGI_INFO_TILE_COUNTER], 1u);
    if (tile < octreeInfo[SVOGI_INFO_CAPACITY]) {
        nodeChild[node] = tile * SVOGI_TILE_NODES;
    } else {
        atomicAdd(octreeInfo[SVOGI_INFO_OVERFLOW], 1u);
        nodeChild[node] = 0u;
    }
}
