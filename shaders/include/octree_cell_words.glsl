// A voxel position or cell in one uint word, x | y << 10 | z << 20 (shared/octree_types.h): the
// fragment record's word 0, and the tile cells (octree_tile_cells.glsl).
#include "../shared/octree_types.h"

// The voxel position of fragment word 0.
uvec3 octreeUnpackPosition(uint word) {
    return uvec3(word, word >> SVOGI_FRAGMENT_COORD_BITS, word >> (2u * SVOGI_FRAGMENT_COORD_BITS)) &
           SVOGI_FRAGMENT_COORD_MASK;
}

// A cell packed as x | y << 10 | z << 20 (the fragment position layout).
uint octreePackCell(uvec3 cell) {
    return cell.x | (cell.y << SVOGI_FRAGMENT_COORD_BITS) |
           (cell.z << (2u * SVOGI_FRAGMENT_COORD_BITS));
}
