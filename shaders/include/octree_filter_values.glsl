// The octree filter's value buffers (gpu/octree/octree_filter.hpp) and the value of any node,
// shared by its two passes (octree_node_values.comp.glsl, octree_bricks.comp.glsl). Include after
// octree_common.glsl. Bindings: shared/bindings.h.
#include "../shared/bindings.h"
#include "packed_attributes.glsl"

layout(std430, binding = SVOGI_LEAF_VALUE_BINDING) readonly buffer LeafValues {
    uvec2 leafValue[];  // packLeafRadiance (include/packed_attributes.glsl)
};
layout(std430, binding = SVOGI_NODE_VALUE_BINDING) buffer NodeValues {
    vec4 nodeValue[];
};
layout(std430, binding = SVOGI_DIRECTIONAL_VALUE_BINDING) buffer DirectionalValues {
    vec4 directionalValue[];
};

// The filter's parameters, both passes': `uFilter`, an OctreeFilterParams.
#include "../shared/octree_filter_params.h"

// Where the values of `node` (of octree level `level`) are stored, read once for all its
// directions: at the leaf level its leaf slot, above it its child tile, 0 for a node without
// children (whose value is 0; tile 0 holds the root, never a child tile).
uint octreeFilterSlot(uint node, uint level) {
    if (level == uFilter.leafLevel) return node - uFilter.firstLeafNode;
    return (nodeChild[node] & SVOGI_NODE_CHILD_MASK) / SVOGI_TILE_NODES;
}

// The value that `direction` sees (-1: isotropic; 0..5: +x, -x, +y, -y, +z, -z) of the node
// whose octreeFilterSlot is `slot`: a leaf's input value (isotropic in every direction, as the
// dense finest level is); above, the value stored at the node's child tile.
vec4 octreeFilterSlotValue(uint slot, bool leaf, int direction) {
    if (leaf) return unpackLeafRadiance(leafValue[slot]);
    if (slot == 0u) return vec4(0.0);
    return direction < 0 ? nodeValue[slot] : directionalValue[uint(direction) * uFilter.tiles + slot];
}

// The value of `node` (of octree level `level`) that `direction` sees, read whole (the node
// values pass; the bricks pass reads a child's slot once for its 7 values). Written out rather
// than as the two functions above: composed, the node values pass ran slower on llvmpipe in
// interleaved runs (about 100 against 70 ms for the bunny at 256^3, on a noisy machine).
vec4 octreeFilterValue(uint node, uint level, int direction) {
    if (level == uFilter.leafLevel) return unpackLeafRadiance(leafValue[node - uFilter.firstLeafNode]);
    const uint child = nodeChild[node] & SVOGI_NODE_CHILD_MASK;
    if (child == 0u) return vec4(0.0);
    const uint tile = child / SVOGI_TILE_NODES;
    return direction < 0 ? nodeValue[tile] : directionalValue[uint(direction) * uFilter.tiles + tile];
}
