#version 450
// Stage octree_cells (gpu/octree/octree_cells.hpp), the node cells: one invocation per
// node of level uLevelPass.level, top-down: a node with a child tile writes its 8 children's cells
// (2 cell + octant, packed as octreePackCell) into nodeCell[], so each node knows its cell
// without a descent of its own.
// Bindings: shared/bindings.h.
#include "shared/bindings.h"

layout(local_size_x = 64) in;

#define SVOGI_OCTREE_POOL_ACCESS readonly
#include "include/octree_common.glsl"

layout(std430, binding = SVOGI_NODE_CELL_BINDING) buffer NodeCells {
    uint nodeCell[];
};

// The pass's level: `uLevelPass`, an OctreeLevelParams.
#include "shared/octree_level_params.h"

void main() {
    const uint i = linearInvocationIndex();
    if (i >= uLevelPass.nodeCount) return;
    const uint node = uLevelPass.firstNode + i;
    const uint packedCell = nodeCell[node];
    // Nodes 1..7 of tile 0 are unused and keep the "no cell" mark.
    const uint child = nodeChild[node] & SVOGI_NODE_CHILD_MASK;
    if (packedCell == kOctreeNoNode || child == 0u || uLevelPass.level == uLevelPass.log2Resolution) return;
    const uvec3 cell = octreeUnpackPosition(packedCell);
    for (uint c = 0u; c < SVOGI_TILE_NODES; ++c) {
        const uvec3 octant = uvec3(c, c >> 1u, c >> 2u) & 1u;
        nodeCell[child + c] = octreePackCell(2u * cell + octant);
    }
}
