// The parameters of a pass over one level of the octree's nodes, one std140 uniform block
// shared by C++ and GLSL, as cone_trace_params.h is: the octree_cells stage's two passes
// (octree_node_cells.comp.glsl, octree_brick_pointers.comp.glsl) read it as `uLevelPass`;
// OctreeCellsStage sets it before each level's dispatch.
#ifndef SVOGI_OCTREE_LEVEL_PARAMS_H
#define SVOGI_OCTREE_LEVEL_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct OctreeLevelParams {
    SVOGI_UINT level;           // the nodes' octree level (0: the root)
    SVOGI_UINT firstNode;       // the level's first node
    SVOGI_UINT nodeCount;       // its nodes
    SVOGI_UINT log2Resolution;  // L - 1: the leaves' level
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_OCTREE_LEVEL_PARAMS_BINDING) uniform OctreeLevelBlock {
    OctreeLevelParams uLevelPass;
};
#endif

#endif
