// The cone trace's parameters (stage "cone_trace", gpu/frame/cone_trace.hpp documents them), one
// std140 uniform block shared by C++ and GLSL: ConeTraceStage fills the struct and binds it at
// SVOGI_CONE_TRACE_PARAMS_BINDING; cone_trace.comp.glsl reads it as `uCone` (and so does
// include/soft_shadow.glsl, which it includes after this header). Both sides are
// checked: the C++ offsets by static_asserts in gpu/frame/cone_trace.cpp (std140: every scalar
// 4 bytes, a vec4 on 16), the GLSL offsets against that file's table when the program links
// (ShaderProgram::checkUniformBlock).
#ifndef SVOGI_CONE_TRACE_PARAMS_H
#define SVOGI_CONE_TRACE_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct ConeTraceParams {
    SVOGI_INT mode;  // ConeTraceMode
    SVOGI_INT lightCount;
    SVOGI_INT diffuseConeCount;
    SVOGI_FLOAT diffuseAperture;      // radians, full angle
    SVOGI_FLOAT diffuseTilt;          // radians between the normal and the outer cones
    SVOGI_FLOAT coneOffset;           // diffuse, specular and AO cones: start offset along the
                                      // normal, world units per voxel of the surface's layer
    SVOGI_FLOAT shadowConeOffset;     // shadow cones: the same
    SVOGI_INT shadowConesEnabled;     // 1: visibility from cones (neither: unshadowed)
    SVOGI_INT shadowMapShadows;       // 1: direct light's visibility from the shadow maps
    SVOGI_FLOAT maxDistance;          // world units
    SVOGI_FLOAT aoDistance;           // world units: occlusion falloff distance
    SVOGI_FLOAT minShadowAperture;    // radians
    SVOGI_FLOAT minSpecularAperture;  // radians
    SVOGI_INT specularEnabled;        // 1: glossy pixels get a specular lobe and cone
    // The terms the frame's mode shows (the stage plan; all 1 in a full plan): the others are
    // not computed, so that no cone is traced for a term the image does not show.
    SVOGI_INT directEnabled;        // direct light (and its shadow cones or map lookups)
    SVOGI_INT diffuseConesEnabled;  // indirect diffuse and AO cones
    SVOGI_INT specularConeEnabled;  // the specular cone
    SVOGI_INT emissionEnabled;
    SVOGI_INT voxelLevel;        // mode voxels: the level shown
    SVOGI_INT interleavedCones;  // 1: cone sets turned per pixel, the gather to uGather
    SVOGI_VEC4 background;       // rgb: what a pixel without geometry shows; a: unused
    // The camera view's soft shadows (shaders/include/soft_shadow.glsl): the lookup point's
    // offset along the normal and the depth bias, in shadow texels; the slope's cap.
    SVOGI_FLOAT shadowNormalOffsetTexels;
    SVOGI_FLOAT shadowConstantBiasTexels;
    SVOGI_FLOAT shadowSlopeBiasTexels;
    SVOGI_FLOAT shadowMaxSlope;
};

// The GLSL side (C++ has only the struct; shaders/ expands includes without the preprocessor's
// conditions, so the C++ checks live beside the struct's user, gpu/frame/cone_trace.cpp).
#ifndef __cplusplus
layout(std140, binding = SVOGI_CONE_TRACE_PARAMS_BINDING) uniform ConeTraceBlock {
    ConeTraceParams uCone;
};
#endif

#endif
