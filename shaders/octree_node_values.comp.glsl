#version 450
// Stage octree_filter, node values (gpu/octree/octree_filter.hpp): one invocation per node of level
// uFilter.level (< L - 1), bottom-up, one dispatch per level for the isotropic value and (compiled with
// SVOGI_FILTER_DIRECTIONAL 1) the 6 directional ones together. Values are stored per child tile: a node with child tile t keeps
// its value at index t (nodeValue[t], directionalValue[d * uFilter.tiles + t]); a node without
// children is empty and stores nothing (its value is 0). The leaves' values are the input,
// leafValue[leaf node - uFilter.firstLeafNode].
// Isotropic: the isotropic rule of the 8 children's values (include/isotropic_filter.glsl, the
// dense mip filter's and core/reference/volume_filter.hpp's isotropicParent, in the same order).
// Directional (d = 0..5: +x, -x, +y, -y, +z, -z, the way a ray travels): what a ray
// along that direction sees crossing the node, the rule of the dense directional mips
// (mip_filter_directional.comp.glsl, core/reference/volume_filter.hpp downsampleDirectional): the 4
// columns of children along the axis, each composited front to back (premultiplied "over"),
// averaged, summed with the lower of the two other axes fastest. The children's values are the
// isotropic leaf values one level above the leaves (as the dense chain's first directional
// level is filtered from the isotropic finest level) and the children's own directional values
// above that; with uFilter.facing the leaves' radiance as the side a ray meets shows it
// (include/facing_radiance.glsl).
// Bindings: shared/bindings.h.
#include "shared/bindings.h"

layout(local_size_x = 64) in;

#define SVOGI_OCTREE_POOL_ACCESS readonly
#include "include/octree_common.glsl"
#include "include/octree_filter_values.glsl"
#include "include/isotropic_filter.glsl"
#include "include/facing_radiance.glsl"
#include "include/packed_attributes.glsl"

#if SVOGI_FILTER_DIRECTIONAL
// The leaves' packed unit normals (gpu/octree/octree_leaves.hpp), leaf slot = node - uFilter.firstLeafNode.
layout(std430, binding = SVOGI_LEAF_NORMAL_BINDING) readonly buffer LeafNormals {
    uint leafNormal[];
};
#endif

// A child's value for direction d as a ray along it sees the child: a leaf's radiance weighted
// by facingWeight of its normal (with uFilter.facing), any other node's directional value.
vec4 seenValue(uint node, uint level, int d) {
    vec4 v = octreeFilterValue(node, level, d);
#if SVOGI_FILTER_DIRECTIONAL
    if (uFilter.facing != 0 && level == uFilter.leafLevel)
        v.rgb *= facingWeight(unpackLeafNormal(leafNormal[node - uFilter.firstLeafNode]).xyz,
                              directionVector(d));
#endif
    return v;
}


// Direction d's value of a node with children at `child`: the 4 columns along the axis,
// front child over back child, averaged.
vec4 directionalMean(uint child, uint childLevel, int d) {
    precise vec4 sum = vec4(0.0);
    const int axis = d / 2;
    // A ray along +axis meets the child at offset 0 first; along -axis, offset 1.
    const int front = (d % 2) == 0 ? 0 : 1;
    const int u = axis == 0 ? 1 : 0;
    const int v = axis == 2 ? 1 : 2;
    for (int dv = 0; dv < 2; ++dv)
        for (int du = 0; du < 2; ++du) {
            ivec3 p = ivec3(0);
            p[u] = du;
            p[v] = dv;
            ivec3 q = p;
            p[axis] = front;
            q[axis] = 1 - front;
            const vec4 f = seenValue(child + uint(p.x | (p.y << 1) | (p.z << 2)), childLevel, d);
            const vec4 b = seenValue(child + uint(q.x | (q.y << 1) | (q.z << 2)), childLevel, d);
            precise vec4 column = (1.0 - f.a) * b;
            column = f + column;
            sum += column;
        }
    return sum * 0.25;
}

void main() {
    const uint i = linearInvocationIndex();
    if (i >= uFilter.nodeCount) return;
    const uint node = uFilter.firstNode + i;
    const uint child = nodeChild[node] & SVOGI_NODE_CHILD_MASK;
    if (child == 0u) return;
    const uint tile = child / SVOGI_TILE_NODES;
    const uint childLevel = uint(uFilter.level) + 1u;
    vec4 children[8];
    for (uint c = 0u; c < SVOGI_TILE_NODES; ++c)
        children[c] = octreeFilterValue(child + c, childLevel, -1);
    nodeValue[tile] = isotropicParent(children);
#if SVOGI_FILTER_DIRECTIONAL
    for (int d = 0; d < 6; ++d)
        directionalValue[uint(d) * uFilter.tiles + tile] = directionalMean(child, childLevel, d);
#endif
}
