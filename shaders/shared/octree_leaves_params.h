// The octree leaves' parameters (stage "octree_leaves", gpu/octree/octree_leaves.hpp), one
// std140 uniform block shared by C++ and GLSL, as cone_trace_params.h is: the sum pass
// (octree_leaves_sum.comp.glsl) and the resolve (octree_leaves_resolve.comp.glsl) read it as
// `uLeaves`; OctreeLeavesStage sets it before each.
#ifndef SVOGI_OCTREE_LEAVES_PARAMS_H
#define SVOGI_OCTREE_LEAVES_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct OctreeLeavesParams {
    // The sum pass: fragments firstFragment .. + fragmentCount (a dynamic update: the dynamic
    // meshes' only, over the static leaves' kept sums).
    SVOGI_UINT fragmentCount;
    SVOGI_UINT firstFragment;
    SVOGI_UINT wordsPerFragment;
    SVOGI_UINT log2Resolution;  // L - 1: the leaves' level
    SVOGI_UINT firstLeafNode;   // node index of leaf slot 0
    // Both passes: the chunk of leaf slots firstSlot .. + leafCount whose sums the sum buffer
    // holds (the leaves may be summed in chunks, each one binding of at most what the device
    // addresses: OctreeLeavesStage::run).
    SVOGI_UINT leafCount;
    SVOGI_FLOAT emissionUnit;  // with emission: the fixed-point sums' unit
    SVOGI_UINT firstSlot;
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_OCTREE_LEAVES_PARAMS_BINDING) uniform OctreeLeavesBlock {
    OctreeLeavesParams uLeaves;
};
#endif

#endif
