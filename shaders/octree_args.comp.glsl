#version 450
// Octree build, one invocation after level uBuild.level's allocate pass
// (gpu/octree/octree_build.hpp): ends level uBuild.level + 1's node range at the tile counter
// (capped at the capacity) and writes the indirect dispatch arguments covering that range, so
// the host never reads a count back.

layout(local_size_x = 1) in;

#include "include/octree_common.glsl"

// The pass's parameters: `uBuild`, an OctreeBuildParams; uBuild.maxGroupsX is the work groups
// in x (OctreeBuildOptions::maxGroupsX; 65,535 is every implementation's limit).
#include "shared/octree_build_params.h"
const uint kLocalSize = 64u;  // of octree_allocate and octree_init

void main() {
    const uint next = uBuild.level + 1u;
    const uint tiles = min(octreeInfo[SVOGI_INFO_TILE_COUNTER], octreeInfo[SVOGI_INFO_CAPACITY]);
    const uint first = octreeInfo[SVOGI_INFO_LEVEL_FIRST_NODE + next];
    const uint end = tiles * SVOGI_TILE_NODES;
    octreeInfo[SVOGI_INFO_LEVEL_FIRST_NODE + next + 1u] = end;
    const uint groups = (end - first + kLocalSize - 1u) / kLocalSize;
    const uint x = min(groups, uBuild.maxGroupsX);
    const uint base = SVOGI_INFO_DISPATCH + 3u * next;
    octreeInfo[base + 0u] = x;
    octreeInfo[base + 1u] = x == 0u ? 1u : (groups + x - 1u) / x;
    octreeInfo[base + 2u] = 1u;
}
