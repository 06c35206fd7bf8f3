#version 450
// Octree build, flag pass (gpu/octree/octree_build.hpp): one invocation per fragment descends to level
// uLevel and sets the flag bit of the node it lands in. At interior levels the flag asks for a
// child tile; at the leaf level it stays, marking the leaf occupied.

layout(local_size_x = 64) in;

#include "include/octree_common.glsl"

layout(std430, binding = SVOGI_FRAGMENT_LIST_BINDING) readonly buffer Fragments {
    uint fragmentWords[];
};

uniform uint uFragmentCount;
uniform uint uWordsPerFragment;
uniform uint uLevel;
uniform uint uLog2Resolution;

void main() {
    const uint i = linearInvocationIndex();
    if (i >= uFragmentCount) return;
    const uvec3 p = octreeUnpackPosition(fragmentWords[i * uWordsPerFragment]);
    const uint node = octreeDescend(p, uLevel, uLog2Resolution);
    if (node == 0xFFFFFFFFu) return;
    // Many fragments share a node: a plain read first spares most of them the atomic.
    if ((nodeChild[node] & SVOGI_NODE_FLAG) == 0u) atomicOr(nodeChild[node], SVOGI_NODE_FLAG);
}
