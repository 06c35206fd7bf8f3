// Direct lighting of one voxel, shared by the dense injection (shaders/inject_light.comp.glsl,
// gpu/dense/inject_light.hpp) and the octree's (shaders/octree_inject.comp.glsl,
// gpu/octree/octree_inject.hpp): one code path, so that the two volumes hold the same radiance.
//
//   L = emission + albedo / pi * sum over lights of E * max(0, n.l) * visibility
//   result = (L * opacity, opacity)   (premultiplied; opacity <= 0: 0)
//
// Declares what it reads (the includer binds it; gpu/dense/inject_light.cpp and gpu/octree/octree_inject.cpp
// fill the same VoxelLightingParams): the GpuLight buffer at SVOGI_LIGHT_BINDING, the shadow samplers at
// SVOGI_PLANAR_SHADOW_UNIT and SVOGI_CUBE_SHADOW_UNIT, and the uniform block below. The shadow lookup
// and its offsets are explained in gpu/dense/inject_light.hpp.
#include "../shared/bindings.h"

#include "shadow_lookup.glsl"

layout(std430, binding = SVOGI_LIGHT_BINDING) readonly buffer Lights {
    GpuLight lights[];
};

// The parameters: `uLighting`, a VoxelLightingParams (shared/voxel_lighting_params.h).
#include "../shared/voxel_lighting_params.h"

const float kInvPi = 0.31830988618379067;

// Fraction of the light that reaches q (1: lit), from the light's shadow map.
float shadowVisibility(GpuLight light, vec3 q, float cosTheta) {
    const float distanceToLight =
        light.lightType == SVOGI_LIGHT_DIRECTIONAL ? 0.0 : distance(q, light.positionRadius.xyz);
    return shadowMapCompare(light, q,
                            shadowBias(light, distanceToLight, cosTheta, uLighting.constantBiasTexels,
                                       uLighting.slopeBiasTexels, uLighting.maxSlope));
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
        const vec3 q = position + n * uLighting.normalOffset;
        vec3 irradiance = vec3(0.0);
        for (uint i = 0u; i < uLighting.lightCount; ++i) {
            const GpuLight light = lights[i];
            vec3 toLight;
            float lightDistance;
            const vec3 e = lightIncidentRadiance(light, position, toLight, lightDistance);
            const float cosTheta = dot(n, toLight);
            if (cosTheta <= 0.0 || all(equal(e, vec3(0.0)))) continue;
            const float visibility = uLighting.useShadows != 0 ? shadowVisibility(light, q, cosTheta) : 1.0;
            irradiance += e * (cosTheta * visibility);
        }
        radiance += albedo * kInvPi * irradiance;
    }
    return vec4(radiance * opacity, opacity);
}
