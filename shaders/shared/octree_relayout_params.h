// The parameters of the octree build's relayout pass (octree_relayout.comp.glsl, run by
// OctreeBuildStage::insert), one std140 uniform block shared by C++ and GLSL, read as
// `uRelayout`. The three chains of level ranges are uvec4s, four levels to a vector, because
// std140 gives every element of a scalar array 16 bytes (octree_relayout.comp.glsl's
// staticLevelFirst(l) reads entry l).
#ifndef SVOGI_OCTREE_RELAYOUT_PARAMS_H
#define SVOGI_OCTREE_RELAYOUT_PARAMS_H

#include "bindings.h"
#include "host_types.h"
#include "octree_types.h"

// Vectors for SVOGI_MAX_LEVELS + 1 entries (a chain's levelFirstNode, the end included).
#define SVOGI_RELAYOUT_LEVEL_VECTORS ((SVOGI_MAX_LEVELS + 4u) / 4u)

struct OctreeRelayoutParams {
    SVOGI_UINT nodeCount;   // nodes of the inserted pool
    SVOGI_UINT levelCount;  // levels of the octree
    SVOGI_UINT pad0;        // std140 starts an array of vectors on 16 bytes
    SVOGI_UINT pad1;
    // levelFirstNode of the restored static nodes, of the dynamic ones and of the target
    // layout (levelCount + 1 entries each).
    SVOGI_UVEC4 staticFirst[SVOGI_RELAYOUT_LEVEL_VECTORS];
    SVOGI_UVEC4 dynamicFirst[SVOGI_RELAYOUT_LEVEL_VECTORS];
    SVOGI_UVEC4 targetFirst[SVOGI_RELAYOUT_LEVEL_VECTORS];
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_OCTREE_RELAYOUT_PARAMS_BINDING) uniform OctreeRelayoutBlock {
    OctreeRelayoutParams uRelayout;
};
#endif

#endif
