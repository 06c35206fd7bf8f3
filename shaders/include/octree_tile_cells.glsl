// The octree's cells, stored per tile (gpu/octree/octree_cells.hpp): tileCell[t] is the cell of
// tile t's parent node in its level's grid, packed as octreePackCell (10 bits per axis suffice
// for every parent up to a 2048^3 grid); a node's cell is then 2 x that cell plus its octant, so
// 4 bytes per tile stand for 4 bytes per node. Tile 0 holds the root's virtual parent's cell 0
// (the root's cell is 0); a tile no parent reached holds 0xFFFFFFFF. A user that only reads may
// #define SVOGI_TILE_CELL_ACCESS readonly first.
#include "../shared/bindings.h"
#include "octree_cell_words.glsl"

#ifndef SVOGI_TILE_CELL_ACCESS
#define SVOGI_TILE_CELL_ACCESS
#endif

layout(std430, binding = SVOGI_TILE_CELL_BINDING) SVOGI_TILE_CELL_ACCESS buffer TileCells {
    uint tileCell[];
};

// The cell of `node` in its level's grid; false for a node without one (its tile unreached,
// or nodes 1..7 of tile 0, which are unused).
bool octreeNodeCell(uint node, out uvec3 cell) {
    const uint tile = node / SVOGI_TILE_NODES;
    const uint parent = tileCell[tile];
    cell = uvec3(0u);
    if (parent == 0xFFFFFFFFu || (tile == 0u && node != 0u)) return false;
    cell = 2u * octreeUnpackPosition(parent) + (uvec3(node, node >> 1u, node >> 2u) & 1u);
    return true;
}
