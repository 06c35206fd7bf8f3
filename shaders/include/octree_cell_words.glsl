// A voxel position or cell in one uint word, x | y << 10 | z << 20 (shared/octree_types.h): the
// fragment record's word 0, and the tile cells (octree_tile_cells.glsl).
#include "../shared/octree_types.h"

// The 10-bit cell of a word: a tile cell, or the low bits of fragment word 0.
uvec3 octreeUnpackPosition(uint word) {
    return uvec3(word, word >> SVOGI_FRAGMENT_COORD_BITS, word >> (2u * SVOGI_FRAGMENT_COORD_BITS)) &
           SVOGI_FRAGMENT_COORD_MASK;
}

// A cell packed as x | y << 10 | z << 20 (the fragment position layout).
uint octreePackCell(uvec3 cell) {
    return cell.x | (cell.y << SVOGI_FRAGMENT_COORD_BITS) |
           (cell.z << (2u * SVOGI_FRAGMENT_COORD_BITS));
}

// A fragment's voxel position (up to 11 bits per axis) from its words 0 and 2: the low 10 bits
// of word 0 and the high bits in their spare bits (shared/octree_types.h).
uvec3 octreeFragmentPosition(uint positionWord, uint normalWord) {
    const uvec3 high = uvec3(positionWord >> SVOGI_FRAGMENT_HIGH_BIT,
                             positionWord >> (SVOGI_FRAGMENT_HIGH_BIT + 1u),
                             normalWord >> SVOGI_FRAGMENT_HIGH_BIT) & 1u;
    return octreeUnpackPosition(positionWord) | (high << SVOGI_FRAGMENT_COORD_BITS);
}
