#version 450
// Stage octree_cells (gpu/octree/octree_cells.hpp), the cells: one invocation per node of level
// uLevelPass.level, top-down: a node with a child tile writes its own cell (packed as
// octreePackCell) as that tile's entry (include/octree_tile_cells.glsl), so each node knows its
// cell, 2 x its tile's entry + its octant, without a descent of its own.
// Bindings: shared/bindings.h.
#include "shared/bindings.h"

layout(local_size_x = 64) in;

#define SVOGI_OCTREE_POOL_ACCESS readonly
#include "include/octree_common.glsl"

#include "include/octree_tile_cells.glsl"

// The pass's level: `uLevelPass`, an OctreeLevelParams.
#include "shared/octree_level_params.h"

void main() {
    const uint i = linearInvocationIndex();
    if (i >= uLevelPass.nodeCount) return;
    const uint node = uLevelPass.firstNode + i;
    // Nodes 1..7 of tile 0 are unused and have no cell.
    const uint child = nodeChild[node] & SVOGI_NODE_CHILD_MASK;
    uvec3 cell;
    if (child == 0u || uLevelPass.level == uLevelPass.log2Resolution || !octreeNodeCell(node, cell)) return;
    tileCell[child / SVOGI_TILE_NODES] = octreePackCell(cell);
}
