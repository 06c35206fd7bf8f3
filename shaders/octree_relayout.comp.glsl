#version 450
// Octree build, relayout pass of a dynamic insert (gpu/octree/octree_build.hpp, insert): the
// pool after the insert holds the static tiles (restored, levels in the chain staticFirst) and then
// the dynamic ones (levels in the chain dynamicFirst). One invocation per node writes it into the
// new pool at its place in the level-contiguous layout every later stage reads: level l's
// static nodes, then its dynamic ones, from targetLevelFirst(l). The child pointer is mapped the same
// way; the flag bit (a leaf's "occupied" mark) is kept. Static nodes keep their order, so the
// static leaves keep their leaf slots 0 .. (their count - 1).
#include "shared/bindings.h"

layout(local_size_x = 64) in;

#define SVOGI_OCTREE_POOL_ACCESS readonly
#include "include/octree_common.glsl"

layout(std430, binding = SVOGI_RELAYOUT_TARGET_BINDING) writeonly buffer Target {
    uint targetChild[];
};

// The pass's parameters: `uRelayout`, an OctreeRelayoutParams.
#include "shared/octree_relayout_params.h"

// Entry l of each chain of level ranges, four to a uvec4.
uint staticLevelFirst(uint l) { return uRelayout.staticFirst[l >> 2u][l & 3u]; }
uint dynamicLevelFirst(uint l) { return uRelayout.dynamicFirst[l >> 2u][l & 3u]; }
uint targetLevelFirst(uint l) { return uRelayout.targetFirst[l >> 2u][l & 3u]; }

// Where node `node` of the inserted pool goes.
uint relocate(uint node) {
    const bool dynamicNode = node >= staticLevelFirst(uRelayout.levelCount);
    for (uint l = 0u; l < uRelayout.levelCount; ++l) {
        if (dynamicNode && node >= dynamicLevelFirst(l) && node < dynamicLevelFirst(l + 1u))
            return targetLevelFirst(l) + (staticLevelFirst(l + 1u) - staticLevelFirst(l)) + (node - dynamicLevelFirst(l));
        if (!dynamicNode && node >= staticLevelFirst(l) && node < staticLevelFirst(l + 1u))
            return targetLevelFirst(l) + (node - staticLevelFirst(l));
    }
    return 0xFFFFFFFFu;  // not a node of any level (cannot happen)
}

void main() {
    const uint node = linearInvocationIndex();
    if (node >= uRelayout.nodeCount) return;
    const uint word = nodeChild[node];
    const uint target = relocate(node);
    if (target == 0xFFFFFFFFu) return;
    const uint child = word & SVOGI_NODE_CHILD_MASK;
    targetChild[target] = (word & SVOGI_NODE_FLAG) | (child == 0u ? 0u : relocate(child));
}
