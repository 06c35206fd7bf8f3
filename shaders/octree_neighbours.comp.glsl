#version 450
// Stage octree_neighbours (gpu/octree/octree_neighbours.hpp), two passes chosen by SVOGI_NODE_CELLS_PASS:
//  1 (cells): one invocation per node of level uLevel, top-down: a node with a child tile
//    writes its 8 children's cells (2 cell + octant, packed as octreePackCell) into nodeCell[],
//    so each node knows its cell without a descent of its own;
//  0 (links): one invocation per node of level uLevel: for +x, -x, +y, -y, +z, -z in turn, the
//    same-level node of the adjacent cell found by descending from the root, or kOctreeNoNode
//    when the cell is outside the grid or its parent has no tile.
// Defines from the host: SVOGI_NODE_CELL_BINDING, SVOGI_NEIGHBOUR_BINDING, SVOGI_NODE_CELLS_PASS.

layout(local_size_x = 64) in;

#define SVOGI_OCTREE_POOL_ACCESS readonly
#include "include/octree_common.glsl"

layout(std430, binding = SVOGI_NODE_CELL_BINDING) buffer NodeCells {
    uint nodeCell[];
};
#if !SVOGI_NODE_CELLS_PASS
layout(std430, binding = SVOGI_NEIGHBOUR_BINDING) writeonly buffer NeighbourLinks {
    uint neighbour[];
};
#endif

uniform uint uLevel;
uniform uint uFirstNode;
uniform uint uNodeCount;
uniform uint uLog2Resolution;

void main() {
    const uint i = linearInvocationIndex();
    if (i >= uNodeCount) return;
    const uint node = uFirstNode + i;
    const uint packedCell = nodeCell[node];
#if SVOGI_NODE_CELLS_PASS
    // Nodes 1..7 of tile 0 are unused and keep the "no cell" mark.
    const uint child = nodeChild[node] & SVOGI_NODE_CHILD_MASK;
    if (packedCell == kOctreeNoNode || child == 0u || uLevel == uLog2Resolution) return;
    const uvec3 cell = octreeUnpackPosition(packedCell);
    for (uint c = 0u; c < SVOGI_TILE_NODES; ++c) {
        const uvec3 octant = uvec3(c, c >> 1u, c >> 2u) & 1u;
        nodeCell[child + c] = octreePackCell(2u * cell + octant);
    }
#else
    const uint cells = 1u << uLevel;
    for (uint d = 0u; d < 6u; ++d) {
        uint link = kOctreeNoNode;
        if (packedCell != kOctreeNoNode) {
            ivec3 cell = ivec3(octreeUnpackPosition(packedCell));
            cell[d / 2u] += (d & 1u) == 0u ? 1 : -1;
            if (all(greaterThanEqual(cell, ivec3(0))) && all(lessThan(cell, ivec3(cells))))
                link = octreeDescendToCell(uvec3(cell), uLevel, uLog2Resolution);
        }
        neighbour[6u * node + d] = link;
    }
#endif
}
