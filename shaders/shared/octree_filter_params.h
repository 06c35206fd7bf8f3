// The octree filter's parameters (stage "octree_filter", gpu/octree/octree_filter.hpp), one
// std140 uniform block shared by C++ and GLSL, as cone_trace_params.h is. Its two passes (the
// node values, octree_node_values.comp.glsl, and the bricks, octree_bricks.comp.glsl) read it
// as `uFilter` through shaders/include/octree_filter_values.glsl; OctreeFilterStage sets it
// before each level's dispatch.
#ifndef SVOGI_OCTREE_FILTER_PARAMS_H
#define SVOGI_OCTREE_FILTER_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct OctreeFilterParams {
    // Both passes.
    SVOGI_UINT firstLeafNode;  // node index of leaf slot 0
    SVOGI_UINT leafLevel;      // L - 1
    SVOGI_UINT tiles;          // the value arrays' stride (tiles of the pool)
    // The dispatch's level: its nodes.
    SVOGI_INT level;  // the bricks' -1: the root's virtual parent
    SVOGI_UINT firstNode;
    SVOGI_UINT nodeCount;
    // The node values.
    SVOGI_INT facing;  // 1: the leaves' radiance as the side a ray meets shows it (facingWeight)
    // The bricks.
    SVOGI_UINT log2Resolution;
    SVOGI_UINT bricksPerAxis;
    SVOGI_UINT directionalBricksPerAxis;
    SVOGI_UINT directionalStride;  // directional bricks per direction
    SVOGI_UINT pad0;               // std140 rounds the block up to 16 bytes
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_OCTREE_FILTER_PARAMS_BINDING) uniform OctreeFilterBlock {
    OctreeFilterParams uFilter;
};
#endif

#endif
