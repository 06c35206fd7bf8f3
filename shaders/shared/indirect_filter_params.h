// The indirect filter's parameters (stage "indirect_filter", gpu/frame/indirect_filter.hpp), one
// std140 uniform block shared by C++ and GLSL, as cone_trace_params.h is: IndirectFilterStage
// fills it and checks its layout against the program; indirect_filter.comp.glsl reads `uFilter`.
#ifndef SVOGI_INDIRECT_FILTER_PARAMS_H
#define SVOGI_INDIRECT_FILTER_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct IndirectFilterParams {
    SVOGI_MAT4 previousViewProjection;  // the last frame's camera, for the history's positions
    SVOGI_INT mode;                     // ConeTraceMode
    SVOGI_FLOAT planeTolerance;         // world units: one finest voxel
    SVOGI_INT temporal;                 // 1: accumulate (and write uHistoryOut)
    SVOGI_INT historyValid;             // 1: uHistory and uPreviousPosition hold the last frame's
    SVOGI_FLOAT temporalHistory;        // h: the share of the last frame's light kept
    SVOGI_FLOAT pad0;                   // std140 rounds the block up to 16 bytes
    SVOGI_FLOAT pad1;
    SVOGI_FLOAT pad2;
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_INDIRECT_FILTER_PARAMS_BINDING) uniform IndirectFilterBlock {
    IndirectFilterParams uFilter;
};
#endif

#endif
