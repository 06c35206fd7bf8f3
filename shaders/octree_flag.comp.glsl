#version 450
// Octree build, flag pass (gpu/octree/octree_build.hpp): one invocation per fragment descends to level
// uBuild.level and sets the flag bit of the node it lands in. At interior levels the flag asks for a
// child tile; at the leaf level it stays, marking the leaf occupied.
// The brick-support margin (core/reference/cpu_octree.hpp, docs/octree.md "Which nodes get a brick"): at
// levels up to L - 3 the fragment's cell c of level uBuild.level + 2 also flags, for every set e of
// axes along which c is even, the parent of node (c >> 1) - e of level uBuild.level + 1, so that the
// node whose brick serves the lower half of c's cells exists.
#include "shared/bindings.h"

layout(local_size_x = 64) in;

#include "include/octree_common.glsl"

layout(std430, binding = SVOGI_FRAGMENT_LIST_BINDING) readonly buffer Fragments {
    uint fragmentWords[];
};

// The pass's parameters: `uBuild`, an OctreeBuildParams.
#include "shared/octree_build_params.h"

void flagNode(uint node) {
    if (node == 0xFFFFFFFFu) return;
    // Many fragments share a node: a plain read first spares most of them the atomic.
    if ((nodeChild[node] & SVOGI_NODE_FLAG) == 0u) atomicOr(nodeChild[node], SVOGI_NODE_FLAG);
}

void main() {
    const uint invocation = linearInvocationIndex();
    if (invocation >= uBuild.fragmentCount) return;
    const uint i = uBuild.firstFragment + invocation;
    const uint record = i * uBuild.wordsPerFragment;
    // Below 2048^3 the normal word's high bit is 0: the pass need not read it.
    const uint normalWord =
        uBuild.log2Resolution > SVOGI_FRAGMENT_COORD_BITS ? fragmentWords[record + 2u] : 0u;
    const uvec3 p = octreeFragmentPosition(fragmentWords[record], normalWord);
    flagNode(octreeDescend(p, uBuild.level, uBuild.log2Resolution));
    if (uBuild.level + 2u > uBuild.log2Resolution) return;
    const uvec3 c = p >> (uBuild.log2Resolution - uBuild.level - 2u);  // the cell of level uBuild.level + 2
    // Along an axis where c >> 1 is odd, (c >> 1) - 1 has the same parent as c >> 1: the margin
    // node's parent differs from the fragment's own level-uBuild.level node only along the axes
    // where c is a multiple of 4, so only those subsets need a descent.
    const uvec3 shifts = uvec3(equal(c & 3u, uvec3(0u))) & uvec3(greaterThanEqual(c, uvec3(4u)));
    const uint axes = shifts.x | (shifts.y << 1u) | (shifts.z << 2u);
    if (axes == 0u) return;
    const uvec3 own = c >> 2u;  // the fragment's cell of level uBuild.level
    for (uint e = 1u; e < 8u; ++e) {
        if ((e & ~axes) != 0u) continue;
        const uvec3 side = uvec3(e & 1u, (e >> 1u) & 1u, (e >> 2u) & 1u);
        const uvec3 parentCell = own - side;
        flagNode(octreeDescend(parentCell << (uBuild.log2Resolution - uBuild.level), uBuild.level, uBuild.log2Resolution));
    }
}
