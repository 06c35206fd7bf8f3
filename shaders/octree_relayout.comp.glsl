#version 450
// Octree build, relayout pass of a dynamic insert (gpu/octree/octree_build.hpp, insert): the
// pool after the insert holds the static tiles (restored, levels in the chain uStatic) and then
// the dynamic ones (levels in the chain uDynamic). One invocation per node writes it into the
// new pool at its place in the level-contiguous layout every later stage reads: level l's
// static nodes, then its dynamic ones, from uTarget[l]. The child pointer is mapped the same
// way; the flag bit (a leaf's "occupied" mark) is kept. Static nodes keep their order, so the
// static leaves keep their leaf slots 0 .. (their count - 1).
#include "shared/bindings.h"

layout(local_size_x = 64) in;

#define SVOGI_OCTREE_POOL_ACCESS readonly
#include "include/octree_common.glsl"

layout(std430, binding = SVOGI_RELAYOUT_TARGET_BINDING) writeonly buffer Target {
    uint targetChild[];
};

uniform uint uNodeCount;  // nodes of the inserted pool
uniform uint uLevelCount;
// levelFirstNode of both chains and of the target layout (uLevelCount + 1 entries each).
uniform uint uStatic[SVOGI_MAX_LEVELS + 1u];
uniform uint uDynamic[SVOGI_MAX_LEVELS + 1u];
uniform uint uTarget[SVOGI_MAX_LEVELS + 1u];

// Where node `node` of the inserted pool goes.
uint relocate(uint node) {
    const bool dynamicNode = node >= uStatic[uLevelCount];
    for (uint l = 0u; l < uLevelCount; ++l) {
        if (dynamicNode && node >= uDynamic[l] && node < uDynamic[l + 1u])
            return uTarget[l] + (uStatic[l + 1u] - uStatic[l]) + (node - uDynamic[l]);
        if (!dynamicNode && node >= uStatic[l] && node < uStatic[l + 1u])
            return uTarget[l] + (node - uStatic[l]);
    }
    return 0xFFFFFFFFu;  // not a node of any level (cannot happen)
}

void main() {
    const uint node = linearInvocationIndex();
    if (node >= uNodeCount) return;
    const uint word = nodeChild[node];
    const uint target = relocate(node);
    if (target == 0xFFFFFFFFu) return;
    const uint child = word & SVOGI_NODE_CHILD_MASK;
    targetChild[target] = (word & SVOGI_NODE_FLAG) | (child == 0u ? 0u : relocate(child));
}
