#version 450
// Stage octree_filter, bricks (gpu/octree/octree_bricks.hpp): one invocation per node of level uLevel
// writes its 3x3x3 brick. Texel (i, j, k) holds the value at the point cell + (i, j, k) / 2 (in
// the level's cell units): the mean of the same-level cells whose centres surround it, 1 (the
// centre), 2 (face centres), 4 (edges) or 8 (corners) of them, cells without a node counting 0.
// This is the level's trilinear interpolation at that point, so hardware trilinear filtering
// inside the brick reproduces the dense level exactly, and two bricks sharing a point sum the
// same cells in the same (absolute z, y, x) order: their border texels are bit-identical.
// The 3x3x3 neighbourhood: the face neighbours through the links, the 20 diagonal cells by
// descending from the root (a diagonal cell can have a node when the face cells have none).
// Directional bricks (uDirection 0..5, interior levels only) apply the same rule to the
// direction's node values (octree_node_values.comp.glsl) and go to the directional brick pool,
// brick d * uInteriorNodes + node: the octree's counterpart of a dense directional level.
// Defines from the host: SVOGI_NODE_VALUE_BINDING, SVOGI_DIRECTIONAL_VALUE_BINDING,
// SVOGI_NODE_CELL_BINDING, SVOGI_NEIGHBOUR_BINDING.

layout(local_size_x = 64) in;

#define SVOGI_OCTREE_POOL_ACCESS readonly
#include "include/octree_common.glsl"

layout(std430, binding = SVOGI_NODE_VALUE_BINDING) readonly buffer NodeValues {
    vec4 nodeValue[];
};
layout(std430, binding = SVOGI_DIRECTIONAL_VALUE_BINDING) readonly buffer DirectionalValues {
    vec4 directionalValue[];
};
layout(std430, binding = SVOGI_NODE_CELL_BINDING) readonly buffer NodeCells {
    uint nodeCell[];
};
layout(std430, binding = SVOGI_NEIGHBOUR_BINDING) readonly buffer NeighbourLinks {
    uint neighbour[];
};

layout(binding = 0, rgba16f) uniform writeonly image3D uBrickPool;

uniform uint uLevel;
uniform uint uFirstNode;
uniform uint uNodeCount;
uniform uint uLog2Resolution;
uniform uint uBricksPerAxis;
uniform int uDirection;       // -1: isotropic (node values); 0..5: directional
uniform uint uInteriorNodes;  // the directional arrays' stride

vec4 valueOf(uint node) {
    return uDirection < 0 ? nodeValue[node]
                          : directionalValue[uint(uDirection) * uInteriorNodes + node];
}

void main() {
    const uint i = linearInvocationIndex();
    if (i >= uNodeCount) return;
    const uint node = uFirstNode + i;
    const uint packedCell = nodeCell[node];
    if (packedCell == kOctreeNoNode) return;  // nodes 1..7 of tile 0
    const ivec3 cell = ivec3(octreeUnpackPosition(packedCell));
    const int cells = 1 << int(uLevel);

    // values[x + 3 (y + 3 z)] for the cell offsets (x, y, z) - 1.
    vec4 values[27];
    for (int k = 0; k < 27; ++k) {
        const ivec3 o = ivec3(k % 3, (k / 3) % 3, k / 9) - 1;
        const ivec3 c = cell + o;
        uint other = kOctreeNoNode;
        const int nonZero = int(o.x != 0) + int(o.y != 0) + int(o.z != 0);
        if (nonZero == 0) {
            other = node;
        } else if (nonZero == 1) {
            const int axis = o.x != 0 ? 0 : (o.y != 0 ? 1 : 2);
            other = neighbour[6u * node + uint(2 * axis + (o[axis] > 0 ? 0 : 1))];
        } else if (all(greaterThanEqual(c, ivec3(0))) && all(lessThan(c, ivec3(cells)))) {
            other = octreeDescendToCell(uvec3(c), uLevel, uLog2Resolution);
        }
        values[k] = other == kOctreeNoNode ? vec4(0.0) : valueOf(other);
    }

    const uint b = uBricksPerAxis;
    const uint index = uDirection < 0 ? node : uint(uDirection) * uInteriorNodes + node;
    const ivec3 brick = 3 * ivec3(index % b, (index / b) % b, index / (b * b));
    for (int s = 0; s < 27; ++s) {
        const ivec3 texel = ivec3(s % 3, (s / 3) % 3, s / 9);
        // Offsets per axis: {-1, 0}, {0} or {0, 1} for sample 0, 1, 2.
        const ivec3 lo = ivec3(equal(texel, ivec3(0))) * -1;
        const ivec3 hi = ivec3(equal(texel, ivec3(2)));
        vec4 sum = vec4(0.0);
        int count = 0;
        for (int z = lo.z; z <= hi.z; ++z)
            for (int y = lo.y; y <= hi.y; ++y)
                for (int x = lo.x; x <= hi.x; ++x) {
                    sum += values[(x + 1) + 3 * ((y + 1) + 3 * (z + 1))];
                    ++count;
                }
        imageStore(uBrickPool, brick + texel, sum / float(count));
    }
}
