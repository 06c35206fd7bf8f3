// The sparse voxel octree's data layout, shared by C++ and GLSL (docs/octree.md explains it).
// Only #defines: valid in both languages.
#ifndef SVOGI_OCTREE_TYPES_H
#define SVOGI_OCTREE_TYPES_H

#include "bindings.h"

// ---- Voxel fragment list (written by the voxelizer's fragment-list output) ----------------
// One fragment = SVOGI_FRAGMENT_WORDS uint32 words (array of structs), plus
// SVOGI_FRAGMENT_EMISSION_WORDS more when the scene has an emissive material:
//   word 0: voxel position, the low 10 bits per axis x | y << 10 | z << 20, and in bits 30
//           and 31 the 11th bit of x and of y (N <= 2048)
//   word 1: albedo and opacity, quantised as round(v * 255): r | g << 8 | b << 16 | a << 24
//   word 2: normal, quantised as round((n + 1) * 511) (0..1022): x | y << 10 | z << 20, and
//           in bit 30 the 11th bit of the position's z
//   words 3..5 (emission only): r, g, b in units of the scene's emission unit (the dense
//            voxelizer's fixed point, core/reference/cpu_voxelizer.hpp), each < 2^31
// The quantisation is the dense voxelizer's, so a leaf's average equals the dense voxel's.
#define SVOGI_FRAGMENT_WORDS 3u
#define SVOGI_FRAGMENT_EMISSION_WORDS 3u
#define SVOGI_FRAGMENT_COORD_BITS 10u
#define SVOGI_FRAGMENT_COORD_MASK 1023u
// The 11th bit of each axis: bits 30 (x) and 31 (y) of word 0, bit 30 (z) of word 2. Both words
// had these bits spare, so a record below 1024 is what it was with 10 bits; 4096^3 would need 3
// more bits, which the record does not have.
#define SVOGI_FRAGMENT_HIGH_BIT 30u
#define SVOGI_FRAGMENT_MAX_RESOLUTION 2048u

// ---- Node pool ---------------------------------------------------------------------------
// Nodes come in tiles of 8 (2x2x2 children of one parent); child c of a tile covers the octant
// c = x | y << 1 | z << 2 of its parent (x, y, z in {0, 1}: lower or upper half).
// Tile 0 holds the root at node 0 (its other 7 nodes are unused), so that a child pointer of 0
// means "no children". Level 0 is the root (the whole N^3 grid), level log2(N) the leaves
// (one voxel each). Levels are allocated one after the other, so the nodes of level l are the
// contiguous range [levelFirstNode[l], levelFirstNode[l + 1]).
//   nodeChild[node]: bits 0..30: first node of the child tile (a multiple of 8), 0 = none;
//                    bit 31: the build's "subdivide" flag, cleared once an interior node's
//                    tile is allocated; a LEAF keeps it as its "occupied" mark (a leaf never
//                    gets a tile, so without it an occupied leaf and its empty siblings would
//                    look the same)
#define SVOGI_TILE_NODES 8u
#define SVOGI_NODE_FLAG 0x80000000u
#define SVOGI_NODE_CHILD_MASK 0x7FFFFFFFu
// The octree info buffer (uint words): 0 allocated tiles (atomic counter), 1 capacity in tiles,
// 2 overflow (tiles requested beyond the capacity), 3 level count, 4..4+SVOGI_MAX_LEVELS
// levelFirstNode[l] (level count + 1 entries), then per level the indirect dispatch arguments
// (3 words each: num_groups_x, y, z) that the build derives on the GPU.
#define SVOGI_MAX_LEVELS 12u
#define SVOGI_INFO_TILE_COUNTER 0u
#define SVOGI_INFO_CAPACITY 1u
#define SVOGI_INFO_OVERFLOW 2u
#define SVOGI_INFO_LEVEL_COUNT 3u
#define SVOGI_INFO_LEVEL_FIRST_NODE 4u
#define SVOGI_INFO_DISPATCH (SVOGI_INFO_LEVEL_FIRST_NODE + SVOGI_MAX_LEVELS + 1u)
#define SVOGI_INFO_WORDS (SVOGI_INFO_DISPATCH + 3u * SVOGI_MAX_LEVELS)

// ---- Leaf radiance (octree_inject, voxel_bounce; the filter's input) -------------------------
// Per leaf slot the premultiplied RGBA radiance as 4 fp16 halves in two words (r | g << 16,
// b | a << 16: packLeafRadiance, include/packed_attributes.glsl), the dense volume's radiance
// format (RGBA16F).
#define SVOGI_LEAF_RADIANCE_BYTES 8u

// ---- Brick pointers (gpu/octree/octree_cells.hpp) -----------------------------------
// nodeBrick[node] for the nodes above the leaf level (node < levelFirstNode[L-1]): the index of
// the node's brick in the brick pool, 0 for none (brick 0 is the root's virtual parent's), at
// SSBO SVOGI_NODE_BRICK_BINDING.

#endif
