// Direct lighting of one voxel, shared by the dense injection (shaders/inject_light.comp.glsl,
// gpu/dense/inject_light.hpp) and the octree's (shaders/octree_inject.comp.glsl,
// gpu/octree/octree_inject.hpp): one code path, so that the two volumes hold the same radiance.
//
//   L = emission + albedo / pi * sum over lights of E * max(0, n.l) * visibility
//   result = (L * opacity, opacity)   (premultiplied; opacity <= 0: 0)
//
// Declares what it reads (the includer binds it; gpu/dense/inject_light.cpp and gpu/octree/octree_inject.cpp
// set the same uniforms): the GpuLight buffer at SVOGI_LIGHT_BINDING, the shadow samplers at
// SVOGI_PLANAR_SHADOW_UNIT and SVOGI_CUBE_SHADOW_UNIT, and the uniforms below. The shadow lookup
// and its offsets are explained in gpu/dense/inject_light.hpp.

#include "light_eval.glsl"

layout(std430, binding = SVOGI_LIGHT_BINDING) readonly buffer Lights {
    GpuLight lights[];
};

layout(binding = SVOGI_PLANAR_SHADOW_UNIT) uniform sampler2DArrayShadow uPlanarShadows;
layout(binding = SVOGI_CUBE_SHADOW_UNIT) uniform samplerCubeShadow
    uCubeShadows[SVOGI_MAX_CUBE_SHADOW_MAPS];

uniform uint uLightCount;
uniform float uNormalOffset;  // m
uniform float uConstantBiasTexels;
uniform float uSlopeBiasTexels;
uniform float uMaxSlope;
uniform int uUseShadows;

const float kInvPi = 0.31830988618379067;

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

// Fraction of the light that reaches q (1: lit), from the light's shadow map.
float shadowVisibility(GpuLight light, vec3 q, float cosTheta) {
    const float distanceToLight =
        light.lightType == SVOGI_LIGHT_DIRECTIONAL ? 0.0 : distance(q, light.positionRadius.xyz);
    const float tanTheta = min(sqrt(max(1.0 - cosTheta * cosTheta, 0.0)) / cosTheta, uMaxSlope);
    const float bias = shadowTexelSize(light, distanceToLight) *
                       (uConstantBiasTexels + uSlopeBiasTexels * tanTheta);
    if (light.cubeShadow >= 0)
        return sampleCubeShadow(light.cubeShadow, cubeShadowCoord(light, q, bias));
    vec4 coord;
    if (light.planarShadowLayer >= 0 && planarShadowCoord(light, q, bias, coord))
        return texture(uPlanarShadows, coord);
    return 1.0;
}

// The premultiplied (L * opacity, opacity) of a voxel centred at `position` (world, m) with the
// (not necessarily unit) mean normal `rawNormal`; a voxel without a normal gets emission only.
vec4 shadeVoxel(vec3 position, vec3 rawNormal, vec3 albedo, float opacity, vec3 emission) {
    if (opacity <= 0.0) return vec4(0.0);
    vec3 radiance = emission;
    const float normalLength = length(rawNormal);
    if (normalLength > 0.0) {
        const vec3 n = rawNormal / normalLength;
        // Irradiance at the centre; only the shadow lookup moves off the surface.
        const vec3 q = position + n * uNormalOffset;
        vec3 irradiance = vec3(0.0);
        for (uint i = 0u; i < uLightCount; ++i) {
            const GpuLight light = lights[i];
            vec3 toLight;
            float lightDistance;
            const vec3 e = lightIncidentRadiance(light, position, toLight, lightDistance);
            const float cosTheta = dot(n, toLight);
            if (cosTheta <= 0.0 || all(equal(e, vec3(0.0)))) continue;
            const float visibility = uUseShadows != 0 ? shadowVisibility(light, q, cosTheta) : 1.0;
            irradiance += e * (cosTheta * visibility);
        }
        radiance += albedo * kInvPi * irradiance;
    }
    return vec4(radiance * opacity, opacity);
}
