#version 450
// Stage octree_cells, brick pointers (gpu/octree/octree_cells.hpp): one invocation per
// node of level uLevelPass.level (<= L - 2). A node gets a brick when any cell of its brick's 3x3x3 window
// at the child level (its own 8 children and the first children of its 7 upper neighbours: +x,
// +y, +z and the diagonals) is non-empty: an interior cell with children, or an occupied leaf.
// So an empty node just below geometry gets one too, which the half-cell shift of the brick
// lattice needs (octree_volume_sampling.glsl). Indices come from an atomic counter, level after
// level (the host copies the counter after each level, so the bricks of levels <= L - 3, the
// directional ones, are the first ones).
// Bindings: shared/bindings.h.
#include "shared/bindings.h"

layout(local_size_x = 64) in;

#define SVOGI_OCTREE_POOL_ACCESS readonly
#include "include/octree_common.glsl"

#define SVOGI_TILE_CELL_ACCESS readonly
#include "include/octree_tile_cells.glsl"
layout(std430, binding = SVOGI_NODE_BRICK_BINDING) writeonly buffer NodeBricks {
    uint nodeBrick[];
};
layout(std430, binding = SVOGI_BRICK_COUNTER_BINDING) buffer BrickCounter {
    uint brickCounter;
};

// The pass's level: `uLevelPass`, an OctreeLevelParams.
#include "shared/octree_level_params.h"

// Whether child-level node n (of level uLevelPass.level + 1) holds anything.
bool nonEmpty(uint n) {
    const uint word = nodeChild[n];
    return uLevelPass.level + 1u == uLevelPass.log2Resolution ? (word & SVOGI_NODE_FLAG) != 0u
                                          : (word & SVOGI_NODE_CHILD_MASK) != 0u;
}

void main() {
    const uint i = linearInvocationIndex();
    if (i >= uLevelPass.nodeCount) return;
    const uint node = uLevelPass.firstNode + i;
    uvec3 cell;
    bool needed = false;
    if (octreeNodeCell(node, cell)) {
        needed = (nodeChild[node] & SVOGI_NODE_CHILD_MASK) != 0u;
        for (uint e = 1u; e < 8u && !needed; ++e) {
            const uint child = octreeUpperNeighbourChild(cell, e, uLevelPass.level, uLevelPass.log2Resolution);
            if (child == 0u) continue;
            // The window holds the neighbour's children at octant 0 along the sides in e and
            // both octants along the others.
            for (uint o = 0u; o < 8u && !needed; ++o)
                if ((o & e) == 0u) needed = nonEmpty(child + o);
        }
    }
    nodeBrick[node] = needed ? atomicAdd(brickCounter, 1u) : 0u;
}
