#version 450
// Stage octree_filter, node values (gpu/octree/octree_bricks.hpp): one invocation per node of level
// uLevel, bottom-up.
// Isotropic (uDirection < 0): at the leaf level a node copies its input value (premultiplied
// RGBA, one per leaf slot); above, a node's value is the mean of its 8 children's (summed in
// octant order, x fastest, times 1/8: the dense mip filter's order, core/volume_filter.hpp), 0
// without a tile.
// Directional (uDirection 0..5: +x, -x, +y, -y, +z, -z, the way a ray travels; interior levels
// only): what a ray along that direction sees crossing the node, the rule of the dense
// directional mips (mip_filter_directional.comp.glsl, core/volume_filter.hpp
// downsampleDirectional): the 4 columns of children along the axis, each composited front to
// back (premultiplied "over"), averaged, summed with the lower of the two other axes fastest.
// The children's values are the isotropic leaf values one level above the leaves (as the dense
// chain's first directional level is filtered from the isotropic finest level) and the
// children's own directional values above that. Written to directionalValue[d * interior + node].
// Defines from the host: SVOGI_LEAF_VALUE_BINDING, SVOGI_NODE_VALUE_BINDING,
// SVOGI_DIRECTIONAL_VALUE_BINDING.

layout(local_size_x = 64) in;

#define SVOGI_OCTREE_POOL_ACCESS readonly
#include "include/octree_common.glsl"

layout(std430, binding = SVOGI_LEAF_VALUE_BINDING) readonly buffer LeafValues {
    vec4 leafValue[];
};
layout(std430, binding = SVOGI_NODE_VALUE_BINDING) buffer NodeValues {
    vec4 nodeValue[];
};
layout(std430, binding = SVOGI_DIRECTIONAL_VALUE_BINDING) buffer DirectionalValues {
    vec4 directionalValue[];
};

uniform uint uFirstNode;
uniform uint uNodeCount;
uniform uint uLeafLevel;          // 1 at the leaf level
uniform int uDirection;           // -1: isotropic; 0..5: directional
uniform uint uChildrenAreLeaves;  // 1 when the level below is the leaf level (directional)
uniform uint uInteriorNodes;      // nodes above the leaf level: the directional arrays' stride

vec4 childValue(uint child) {
    return uChildrenAreLeaves != 0u ? nodeValue[child]
                                    : directionalValue[uint(uDirection) * uInteriorNodes + child];
}

void main() {
    const uint i = linearInvocationIndex();
    if (i >= uNodeCount) return;
    const uint node = uFirstNode + i;
    const uint child = nodeChild[node] & SVOGI_NODE_CHILD_MASK;
    if (uDirection >= 0) {
        precise vec4 sum = vec4(0.0);
        if (child != 0u) {
            const int axis = uDirection / 2;
            // A ray along +axis meets the child at offset 0 first; along -axis, offset 1.
            const int front = (uDirection % 2) == 0 ? 0 : 1;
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
                    const vec4 f = childValue(child + uint(p.x | (p.y << 1) | (p.z << 2)));
                    const vec4 b = childValue(child + uint(q.x | (q.y << 1) | (q.z << 2)));
                    precise vec4 column = (1.0 - f.a) * b;
                    column = f + column;
                    sum += column;
                }
        }
        directionalValue[uint(uDirection) * uInteriorNodes + node] = sum * 0.25;
        return;
    }
    if (uLeafLevel != 0u) {
        nodeValue[node] = leafValue[i];
        return;
    }
    vec4 sum = vec4(0.0);
    if (child != 0u) {
        for (uint c = 0u; c < SVOGI_TILE_NODES; ++c) sum += nodeValue[child + c];
    }
    nodeValue[node] = sum * 0.125;
}
