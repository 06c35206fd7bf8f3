#version 450
// Stage octree_leaves, sum pass (gpu/octree/octree_leaves.hpp): one invocation per fragment descends
// from the root to its leaf and adds the fragment's quantised attributes to that leaf's
// fixed-point sums with integer atomics, so the sums do not depend on fragment order. The sums
// have the dense accumulator's layout (gpu/voxelize/voxelize.hpp, kWord*), indexed by the leaf's node
// index minus the first leaf node. Defines from the host (the bindings are
// shared/bindings.h's): SVOGI_VOXEL_WORDS, SVOGI_VOXEL_EMISSION.
#include "shared/bindings.h"

layout(local_size_x = 64) in;

#define SVOGI_OCTREE_POOL_ACCESS readonly
#include "include/octree_common.glsl"

layout(std430, binding = SVOGI_FRAGMENT_LIST_BINDING) readonly buffer Fragments {
    uint fragmentWords[];
};
layout(std430, binding = SVOGI_LEAF_SUM_BINDING) buffer LeafSums {
    uint leafSums[];
};

// The pass's parameters: `uLeaves`, an OctreeLeavesParams.
#include "shared/octree_leaves_params.h"

#if SVOGI_VOXEL_EMISSION
// A 64-bit sum as (low, high) words, as the dense voxelizer's addToWideSum
// (include/voxel_output_dense.glsl, which declares its own buffer): a wrap of the low word
// carries one into the high word, so the carries count floor(sum / 2^32) in any order.
void addToWideSum(uint word, uint value) {
    if (value == 0u) return;
    const uint old = atomicAdd(leafSums[word], value);
    if (old + value < old) atomicAdd(leafSums[word + 1u], 1u);
}
#endif

void main() {
    const uint invocation = linearInvocationIndex();
    if (invocation >= uLeaves.fragmentCount) return;
    const uint record = (uLeaves.firstFragment + invocation) * uLeaves.wordsPerFragment;
    const uint normal = fragmentWords[record + 2u];
    const uvec3 p = octreeFragmentPosition(fragmentWords[record], normal);
    const uint leaf = octreeDescend(p, uLeaves.log2Resolution, uLeaves.log2Resolution);
    if (leaf == kOctreeNoNode) return;  // only when the build ran out of tiles
    // Only the leaves of this chunk (a slot below it wraps to a large one).
    const uint slot = leaf - uLeaves.firstLeafNode - uLeaves.firstSlot;
    if (slot >= uLeaves.leafCount) return;
    const uint base = slot * uint(SVOGI_VOXEL_WORDS);
    const uint albedo = fragmentWords[record + 1u];
    atomicAdd(leafSums[base], 1u);
    for (uint c = 0u; c < 4u; ++c) {
        const uint v = (albedo >> (8u * c)) & 255u;
        if (v != 0u) atomicAdd(leafSums[base + 1u + c], v);
    }
    for (uint c = 0u; c < 3u; ++c) {
        const uint v = (normal >> (SVOGI_FRAGMENT_COORD_BITS * c)) & SVOGI_FRAGMENT_COORD_MASK;
        if (v != 0u) atomicAdd(leafSums[base + 5u + c], v);
    }
#if SVOGI_VOXEL_EMISSION
    for (uint c = 0u; c < 3u; ++c) addToWideSum(base + 8u + 2u * c, fragmentWords[record + 3u + c]);
#endif
}
