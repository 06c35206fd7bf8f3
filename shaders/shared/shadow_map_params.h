// The shadow maps' parameters (stage "shadow_maps", gpu/scene/shadow_map.hpp): one std140
// uniform block shared by C++ and GLSL, as cone_trace_params.h is, read as `uShadowMap` by
// shadow_map.vert.glsl and shadow_map.frag.glsl; ShadowMapStage sets it before each map or cube
// face it draws.
#ifndef SVOGI_SHADOW_MAP_PARAMS_H
#define SVOGI_SHADOW_MAP_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct ShadowMapParams {
    SVOGI_MAT4 viewProjection;  // world -> clip of this map or cube face
    SVOGI_VEC3 lightPosition;
    SVOGI_FLOAT depthPerMetre;  // cube and spot maps: 1 / far
    SVOGI_INT radial;           // 1: store distance * depthPerMetre; 0: the rasterized depth
    SVOGI_INT pad0;             // std140 rounds the block up to 16 bytes
    SVOGI_INT pad1;
    SVOGI_INT pad2;
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_SHADOW_MAP_PARAMS_BINDING) uniform ShadowMapBlock {
    ShadowMapParams uShadowMap;
};
#endif

#endif
