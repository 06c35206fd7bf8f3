// The dense mip filter's parameters (stages "mip_filter" and "mip_filter_directional",
// gpu/dense/mip_filter.hpp), one std140 uniform block shared by C++ and GLSL, as
// cone_trace_params.h is: mip_filter.comp.glsl and mip_filter_directional.comp.glsl read it as
// `uMip`; MipFilterStage sets it before each dispatch.
#ifndef SVOGI_MIP_FILTER_PARAMS_H
#define SVOGI_MIP_FILTER_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct MipFilterParams {
    // The texels written: [regionLo, regionHi) of the destination level (MipFilterScope; the
    // whole level by default).
    SVOGI_IVEC3 regionLo;
    SVOGI_INT direction;  // directional: 0..5, +x, -x, +y, -y, +z, -z (the way the ray travels)
    SVOGI_IVEC3 regionHi;
    SVOGI_INT facing;  // directional: 1 weights the finest voxels' radiance by facingWeight
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_MIP_FILTER_PARAMS_BINDING) uniform MipFilterBlock {
    MipFilterParams uMip;
};
#endif

#endif
