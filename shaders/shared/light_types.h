// Lights as the GPU sees them, shared by C++ and GLSL (std430 layout, no bool). C++ includes it
// through gpu/scene/shadow_map.hpp; GLSL through shaders/include/light_eval.glsl, or
// `#include "shared/light_types.h"` from a stage file in shaders/. The user declares the buffer:
//   layout(std430, binding = SVOGI_LIGHT_BINDING) readonly buffer Lights { GpuLight lights[]; };
//
// Units: intensity is used radiometrically, as svogi's renderer has no photometric step: a point
// or spot light's candela are read as W/sr, a directional light's lux as W/m^2.
#ifndef SVOGI_LIGHT_TYPES_H
#define SVOGI_LIGHT_TYPES_H

#include "bindings.h"
#include "host_types.h"

// Light types (svogi::LightType).
#define SVOGI_LIGHT_POINT 0u
#define SVOGI_LIGHT_DIRECTIONAL 1u
#define SVOGI_LIGHT_SPOT 2u

// The light buffer is at SSBO SVOGI_LIGHT_BINDING (bindings.h). Shadow maps: one
// GL_TEXTURE_2D_ARRAY of depth layers for the planar maps (spot and directional lights), sampled
// as sampler2DArrayShadow at SVOGI_PLANAR_SHADOW_UNIT; and up to SVOGI_MAX_CUBE_SHADOW_MAPS depth
// cube maps (point lights, and spots too wide for one perspective map), sampled as
// samplerCubeShadow[] at units SVOGI_CUBE_SHADOW_UNIT ... + max - 1. The same maps as plain
// depth samplers (sampler2DArray, samplerCube[]) for the blocker search of soft shadows in the
// camera view (ShadowMapStage::bindDepthForSampling): SVOGI_PLANAR_DEPTH_UNIT and
// SVOGI_CUBE_DEPTH_UNIT ... + max - 1.
#define SVOGI_MAX_CUBE_SHADOW_MAPS 8

// One light, 160 bytes in std430.
//
// Shadow depth conventions (gpu/scene/shadow_map.hpp): cube maps and spot maps store the linear
// distance from the light divided by the map's far distance; directional maps store the
// orthographic depth in [0, 1] (linear too). Both compare as `reference <= stored`: lit.
struct GpuLight {
    SVOGI_VEC4 positionRadius;    // xyz: position (m, world; point and spot); w: sphere radius (m)
    SVOGI_VEC4 directionRange;    // xyz: unit direction the light travels (spot, directional);
                                  // w: range (m), 0 = infinite
    SVOGI_VEC4 radiantIntensity;  // rgb: colour * intensity (W/sr; directional: W/m^2); w: 0
    SVOGI_VEC4 cone;              // x: cos(inner cone angle), y: cos(outer cone angle), z: falloff
                                  // exponent (spot: Light::spotExponent); w: 0
    SVOGI_MAT4 shadowViewProj;    // planar shadow map: world -> clip (OpenGL clip, z in [-w, w])
    SVOGI_VEC4 shadowTexel;       // x + y * distance: world size (m) of one shadow texel at that
                                  // distance from the light; z: depth units per metre (1 / far for
                                  // cube and spot maps, 1 / depth range for directional); w: 0
    SVOGI_UINT lightType;         // SVOGI_LIGHT_*
    SVOGI_INT cubeShadow;         // index of its cube map (sampler array), -1 for none
    SVOGI_INT planarShadowLayer;  // layer of the planar shadow array, -1 for none
    SVOGI_UINT pad0;
};

#endif
