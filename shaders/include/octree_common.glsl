// Shared by the octree build's kernels (gpu/octree/octree_build.hpp): the node pool and info buffers
// in the layout of shaders/shared/octree_types.h, descent from the root, and the linear
// invocation index of a 1-D domain dispatched as a 2-D grid of work groups.
#include "../shared/bindings.h"

#include "../shared/octree_types.h"

// A user that only reads the pool may #define SVOGI_OCTREE_POOL_ACCESS readonly first.
#ifndef SVOGI_OCTREE_POOL_ACCESS
#define SVOGI_OCTREE_POOL_ACCESS
#endif

layout(std430, binding = SVOGI_NODE_POOL_BINDING) SVOGI_OCTREE_POOL_ACCESS buffer OctreeNodePool {
    uint nodeChild[];
};

layout(std430, binding = SVOGI_OCTREE_INFO_BINDING) buffer OctreeInfo {
    uint octreeInfo[SVOGI_INFO_WORDS];
};

// Passes over fragments and nodes are 1-D domains dispatched as 2-D grids (gpu/platform/dispatch.hpp);
// linearInvocationIndex() recovers the 1-D index. (Included after the local-size layout.)
#include "dispatch_1d.glsl"

// octreeUnpackPosition, octreePackCell.
#include "octree_cell_words.glsl"

// The octant (x | y << 1 | z << 2) of the child of a level-`level` node that holds voxel p, in a
// grid of 2^log2N voxels per axis (level < log2N).
uint octreeChildOctant(uvec3 p, uint level, uint log2N) {
    const uvec3 bit = (p >> (log2N - 1u - level)) & 1u;
    return bit.x | (bit.y << 1u) | (bit.z << 2u);
}

// The node of level `level` that holds voxel p, descending from the root; 0xFFFFFFFF when a node
// on the way has no children (empty space, or a tile the pool had no room for).
uint octreeDescend(uvec3 p, uint level, uint log2N) {
    uint node = 0u;
    for (uint l = 0u; l < level; ++l) {
        const uint child = nodeChild[node] & SVOGI_NODE_CHILD_MASK;
        if (child == 0u) return 0xFFFFFFFFu;
        node = child + octreeChildOctant(p, l, log2N);
    }
    return node;
}

// ---- Added for the leaves, node cells and bricks (gpu/octree/octree_leaves.hpp,
// gpu/octree/octree_filter.hpp) ----

// No node (a missing child, a neighbour cell outside the grid or in empty space).
const uint kOctreeNoNode = 0xFFFFFFFFu;

// The node of cell `cell` of level `level` (a grid of 2^level cells per axis), descending from
// the root; kOctreeNoNode when a node on the way has no children.
uint octreeDescendToCell(uvec3 cell, uint level, uint log2N) {
    return octreeDescend(cell << (log2N - level), level, log2N);
}


// The brick window's neighbours (gpu/octree/octree_filter.hpp): the child tile of the
// same-level neighbour of `cell` (level `level`) on the upper side of every axis in the set e
// (bit a: +1 along axis a, e in 1..7), found by descending from the root; 0 when that cell is
// outside the grid, has no node or has no children.
uint octreeUpperNeighbourChild(uvec3 cell, uint e, uint level, uint log2N) {
    const uvec3 c = cell + uvec3(e & 1u, (e >> 1u) & 1u, (e >> 2u) & 1u);
    if (any(greaterThanEqual(c, uvec3(1u << level)))) return 0u;
    const uint other = octreeDescendToCell(c, level, log2N);
    return other == kOctreeNoNode ? 0u : nodeChild[other] & SVOGI_NODE_CHILD_MASK;
}
