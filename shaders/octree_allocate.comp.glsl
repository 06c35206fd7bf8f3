#version 450
// Octree build, allocate pass (gpu/octree/octree_build.hpp): one invocation per node of level uBuild.level
// (dispatched indirectly, sizes from octree_args). A flagged node takes the next tile of the
// atomic tile counter; past the capacity it gets none and the overflow word counts it, so that
// the host can grow the pool and rebuild.

layout(local_size_x = 64) in;

#include "include/octree_common.glsl"

// The pass's parameters: `uBuild`, an OctreeBuildParams. A dynamic insert
// (OctreeBuildStage::insert) also allocates over a static level's nodes,
// [uBuild.rangeFirst, + uBuild.rangeCount), given by the host instead of the info buffer.
#include "shared/octree_build_params.h"

void main() {
    const uint first =
        uBuild.uniformRange != 0u ? uBuild.rangeFirst : octreeInfo[SVOGI_INFO_LEVEL_FIRST_NODE + uBuild.level];
    const uint end = uBuild.uniformRange != 0u ? uBuild.rangeFirst + uBuild.rangeCount
                                         : octreeInfo[SVOGI_INFO_LEVEL_FIRST_NODE + uBuild.level + 1u];
    const uint i = linearInvocationIndex();
    if (i >= end - first) return;
    const uint node = first + i;
    const uint word = nodeChild[node];
    if ((word & SVOGI_NODE_FLAG) == 0u) return;
    // A static node that has its tile already (a dynamic insert): it keeps it.
    if ((word & SVOGI_NODE_CHILD_MASK) != 0u) {
        nodeChild[node] = word & SVOGI_NODE_CHILD_MASK;
        return;
    }
    const uint tile = atomicAdd(octreeInfo[SVOGI_INFO_TILE_COUNTER], 1u);
    if (tile < octreeInfo[SVOGI_INFO_CAPACITY]) {
        nodeChild[node] = tile * SVOGI_TILE_NODES;
    } else {
        atomicAdd(octreeInfo[SVOGI_INFO_OVERFLOW], 1u);
        nodeChild[node] = 0u;
    }
}
