// The present pass's parameters (stage "present", gpu/frame/present.hpp): one std140 uniform
// block shared by C++ and GLSL, as cone_trace_params.h is, read as `uPresent` by
// present.frag.glsl; PresentStage sets it before each draw.
#ifndef SVOGI_PRESENT_PARAMS_H
#define SVOGI_PRESENT_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct PresentParams {
    SVOGI_VEC2 windowSize;  // pixels
    SVOGI_INT split;        // 1: the right half shows the second image
    SVOGI_INT pad0;         // std140 rounds the block up to 16 bytes
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_PRESENT_PARAMS_BINDING) uniform PresentBlock {
    PresentParams uPresent;
};
#endif

#endif
