// Shadow-map lookups, shared by light injection (voxel_lighting.glsl) and the camera view's
// direct light (soft_shadow.glsl, cone_trace.comp.glsl). Declares the shadow samplers at
// SVOGI_PLANAR_SHADOW_UNIT and SVOGI_CUBE_SHADOW_UNIT (gpu/scene/shadow_map.hpp binds them);
// with SVOGI_SHADOW_DEPTH_SAMPLERS defined also the same maps as plain depth samplers at
// SVOGI_PLANAR_DEPTH_UNIT and SVOGI_CUBE_DEPTH_UNIT (ShadowMapStage::bindDepthForSampling), for
// the blocker search of soft shadows.
#include "../shared/bindings.h"

#include "light_eval.glsl"

layout(binding = SVOGI_PLANAR_SHADOW_UNIT) uniform sampler2DArrayShadow uPlanarShadows;
layout(binding = SVOGI_CUBE_SHADOW_UNIT) uniform samplerCubeShadow
    uCubeShadows[SVOGI_MAX_CUBE_SHADOW_MAPS];

// texture(uCubeShadows[index], coord) with constant indices only. Indexing the array by a
// dynamically uniform value is legal GLSL 4.5, but Mesa 22's llvmpipe then returns wrong results
// from the OTHER shadow sampler (uPlanarShadows) in the same shader; a switch is portable.
#if SVOGI_MAX_CUBE_SHADOW_MAPS != 8
#error "sampleCubeShadow lists 8 cube maps"
#endif
float sampleCubeShadow(int index, vec4 coord) {
    switch (index) {
        case 0: return texture(uCubeShadows[0], coord);
        case 1: return texture(uCubeShadows[1], coord);
        case 2: return texture(uCubeShadows[2], coord);
        case 3: return texture(uCubeShadows[3], coord);
        case 4: return texture(uCubeShadows[4], coord);
        case 5: return texture(uCubeShadows[5], coord);
        case 6: return texture(uCubeShadows[6], coord);
        case 7: return texture(uCubeShadows[7], coord);
    }
    return 1.0;
}

// The depth bias (m, towards the light) of a lookup at a point `distanceToLight` metres from the
// light on a surface at angle theta to it (cosTheta > 0): constant and slope-scaled parts in
// shadow texels at that point, tan(theta) capped at maxSlope (gpu/dense/inject_light.hpp).
float shadowBias(GpuLight light, float distanceToLight, float cosTheta, float constantTexels,
                 float slopeTexels, float maxSlope) {
    const float tanTheta = min(sqrt(max(1.0 - cosTheta * cosTheta, 0.0)) / cosTheta, maxSlope);
    return shadowTexelSize(light, distanceToLight) * (constantTexels + slopeTexels * tanTheta);
}

// The fraction (hardware 2x2 percentage-closer filtering) of the light's map around q that sees
// q lit, with q moved `bias` metres towards the light; 1 where no map covers q.
float shadowMapCompare(GpuLight light, vec3 q, float bias) {
    if (light.cubeShadow >= 0)
        return sampleCubeShadow(light.cubeShadow, cubeShadowCoord(light, q, bias));
    vec4 coord;
    if (light.planarShadowLayer >= 0 && planarShadowCoord(light, q, bias, coord))
        return texture(uPlanarShadows, coord);
    return 1.0;
}

#ifdef SVOGI_SHADOW_DEPTH_SAMPLERS
layout(binding = SVOGI_PLANAR_DEPTH_UNIT) uniform sampler2DArray uPlanarDepths;
layout(binding = SVOGI_CUBE_DEPTH_UNIT) uniform samplerCube uCubeDepths[SVOGI_MAX_CUBE_SHADOW_MAPS];

// texture(uCubeDepths[index], direction).r with constant indices (see sampleCubeShadow).
float sampleCubeDepth(int index, vec3 direction) {
    switch (index) {
        case 0: return texture(uCubeDepths[0], direction).r;
        case 1: return texture(uCubeDepths[1], direction).r;
        case 2: return texture(uCubeDepths[2], direction).r;
        case 3: return texture(uCubeDepths[3], direction).r;
        case 4: return texture(uCubeDepths[4], direction).r;
        case 5: return texture(uCubeDepths[5], direction).r;
        case 6: return texture(uCubeDepths[6], direction).r;
        case 7: return texture(uCubeDepths[7], direction).r;
    }
    return 1.0;
}

// The depth the light's map stores in the direction of q (the nearest caster) and q's own, both
// in metres from the light (a directional light: from its map's near plane). False where no map
// covers q.
bool shadowMapDepths(GpuLight light, vec3 q, out float stored, out float receiver) {
    const float perMetre = light.shadowTexel.z;
    stored = receiver = 0.0;
    if (light.cubeShadow >= 0) {
        const vec3 v = q - light.positionRadius.xyz;
        stored = sampleCubeDepth(light.cubeShadow, v) / perMetre;
        receiver = length(v);
        return true;
    }
    vec4 coord;
    if (light.planarShadowLayer >= 0 && planarShadowCoord(light, q, 0.0, coord)) {
        stored = texture(uPlanarDepths, coord.xyz).r / perMetre;
        receiver = coord.w / perMetre;
        return true;
    }
    return false;
}
#endif
