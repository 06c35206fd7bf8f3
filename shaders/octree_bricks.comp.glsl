#version 450
// Stage octree_filter, bricks (gpu/octree/octree_filter.hpp): one invocation per node of level
// uFilter.level (-1: the virtual parent of the root, one invocation) with a brick (its pointer
// nodeBrick[node], gpu/octree/octree_cells.hpp; empty nodes just below geometry have one
// too) writes it. Texel o in {0, 1, 2}^3 holds the value of the child-level cell
// 2 cell + o: samples 0 and 1 the node's own children, sample 2 on an axis the first child of
// the neighbour on that side (+x, +y, +z and the diagonals: Crassin and Green's brick border,
// found by descending from the root), 0 outside the grid or without a node. So the brick's
// texel centres are the lattice of child-cell centres, and hardware trilinear filtering inside it
// is the dense child level's trilinear function over [2 cell + 1/2, 2 cell + 5/2] in child cells:
// the node shifted by half a child cell (octree_volume_sampling.glsl descends with that shift).
// Texels are copies, so shared borders of adjacent bricks are bit-identical.
// One dispatch per level writes the isotropic brick and (the SVOGI_FILTER_DIRECTIONAL variant,
// levels up to L - 3) the 6
// directional bricks of the direction's values, in the directional pool at
// d * uFilter.directionalStride + brick: the neighbour descents are made once for all 7.
// SVOGI_BRICK_COMPACT: the compact brick format (core/reference/brick_format.hpp): the
// premultiplied radiance as RGB9_E5 codes through an R32UI view of the pool, the opacity as 16-bit
// codes into an R16 pool beside it (image units 2 and 3), both encoded here
// (include/brick_format.glsl); 0: RGBA16F pools.
// Bindings: shared/bindings.h.
#include "shared/bindings.h"

layout(local_size_x = 64) in;

#define SVOGI_OCTREE_POOL_ACCESS readonly
#include "include/octree_common.glsl"
#include "include/octree_filter_values.glsl"

#define SVOGI_TILE_CELL_ACCESS readonly
#include "include/octree_tile_cells.glsl"
layout(std430, binding = SVOGI_NODE_BRICK_BINDING) readonly buffer NodeBricks {
    uint nodeBrick[];
};

#if SVOGI_BRICK_COMPACT
#include "include/brick_format.glsl"
layout(binding = 0, r32ui) uniform writeonly uimage3D uBrickPool;
layout(binding = 2, r16ui) uniform writeonly uimage3D uBrickOpacity;
#if SVOGI_FILTER_DIRECTIONAL
layout(binding = 1, r32ui) uniform writeonly uimage3D uDirectionalBrickPool;
layout(binding = 3, r16ui) uniform writeonly uimage3D uDirectionalOpacity;
#endif
#else
layout(binding = 0, rgba16f) uniform writeonly image3D uBrickPool;
#if SVOGI_FILTER_DIRECTIONAL
layout(binding = 1, rgba16f) uniform writeonly image3D uDirectionalBrickPool;
#endif
#endif


ivec3 brickOrigin(uint index, uint b) { return 3 * ivec3(index % b, (index / b) % b, index / (b * b)); }

// One texel into a pool: RGBA16F as it is, compact as its RGB9_E5 and opacity codes into the
// pool and its opacity pool.
#if SVOGI_BRICK_COMPACT
#define STORE_BRICK_TEXEL(pool, opacityPool, texel, value)                  \
    imageStore(pool, texel, uvec4(packRgb9e5((value).rgb)));                 \
    imageStore(opacityPool, texel, uvec4(packOpacity16((value).a)))
#else
#define STORE_BRICK_TEXEL(pool, opacityPool, texel, value) imageStore(pool, texel, value)
#endif

// Writes texel o of the brick at `origin` (brickOrigin, computed once per brick and pool) into
// the isotropic pool (d = -1) or direction d's.
void storeTexel(ivec3 origin, int d, ivec3 o, vec4 value) {
#if SVOGI_FILTER_DIRECTIONAL
    if (d >= 0) {
        STORE_BRICK_TEXEL(uDirectionalBrickPool, uDirectionalOpacity, origin + o, value);
        return;
    }
#endif
    STORE_BRICK_TEXEL(uBrickPool, uBrickOpacity, origin + o, value);
}

// The origins of brick `brick` in the isotropic pool (entry 0) and in each direction's
// (entry 1 + d): integer divisions, once per brick rather than per texel.
void brickOrigins(uint brick, out ivec3 origins[7]) {
    origins[0] = brickOrigin(brick, uFilter.bricksPerAxis);
#if SVOGI_FILTER_DIRECTIONAL
    for (int d = 0; d < 6; ++d)
        origins[1 + d] = brickOrigin(uint(d) * uFilter.directionalStride + brick,
                                     uFilter.directionalBricksPerAxis);
#endif
}

void main() {
    const uint i = linearInvocationIndex();
    if (i >= uFilter.nodeCount) return;
    const int lastDirection = SVOGI_FILTER_DIRECTIONAL != 0 ? 5 : -1;
    if (uFilter.level < 0) {
        // Brick 0: the root at sample 0; the rest of the brick lies outside the grid and keeps
        // the pool's clear value 0.
        ivec3 origins[7];
        brickOrigins(0u, origins);
        for (int d = -1; d <= lastDirection; ++d)
            storeTexel(origins[1 + d], d, ivec3(0), octreeFilterValue(0u, 0u, d));
        return;
    }
    const uint level = uint(uFilter.level);
    const uint node = uFilter.firstNode + i;
    const uint brick = nodeBrick[node];
    if (brick == 0u) return;
    const uint child = nodeChild[node] & SVOGI_NODE_CHILD_MASK;  // 0 for an empty node
    uvec3 cell;
    octreeNodeCell(node, cell);  // a node with a brick has a cell

    // The child tiles of the node and of its neighbours on the upper sides, by the set e of
    // axes (bit a: +1 along axis a); 0 where the neighbour is outside, absent or empty.
    // A neighbour inside the node's own parent (the node's octant is 0 on every axis of e) is
    // its sibling node | e, read directly; the others are found by descending from the root.
    const uint octant = node & (SVOGI_TILE_NODES - 1u);
    uint tiles[8];
    tiles[0] = child;
    for (uint e = 1u; e < 8u; ++e)
        tiles[e] = level > 0u && (octant & e) == 0u
                       ? nodeChild[node | e] & SVOGI_NODE_CHILD_MASK
                       : octreeUpperNeighbourChild(cell, e, level, uFilter.log2Resolution);

    ivec3 origins[7];
    brickOrigins(brick, origins);
    const bool leaf = level + 1u == uFilter.leafLevel;
    for (int z = 0; z < 3; ++z)
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 3; ++x) {
                const ivec3 o = ivec3(x, y, z);
                const uvec3 side = uvec3(equal(o, ivec3(2)));
                const uint t = tiles[side.x | (side.y << 1u) | (side.z << 2u)];
                // No node there: the texel keeps the pool's clear value 0 (octree_filter.cpp
                // clears the pools before this pass), so nothing is stored.
                if (t == 0u) continue;
                const uvec3 childOctant = uvec3(o) & 1u;  // sample 2: the neighbour's octant 0
                const uint childNode =
                    t + (childOctant.x | (childOctant.y << 1u) | (childOctant.z << 2u));
                // The child's slot once for its 7 values (its node read once, not per value).
                const uint slot = octreeFilterSlot(childNode, level + 1u);
                for (int d = -1; d <= lastDirection; ++d)
                    storeTexel(origins[1 + d], d, o, octreeFilterSlotValue(slot, leaf, d));
            }
}
