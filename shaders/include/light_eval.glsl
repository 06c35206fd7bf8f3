// Light evaluation shared by light injection (shaders/inject_light.comp.glsl) and the cone
// tracer's direct shading: the irradiance a light delivers and the coordinates of its shadow map
// lookups. The user declares the GpuLight buffer (see shaders/shared/light_types.h) and the
// shadow samplers; nothing here binds anything.
//
// Units (light_types.h): point and spot intensity as W/sr, directional as W/m^2, so irradiance is
// in W/m^2 and a diffuse surface of albedo rho sends radiance rho / pi * E * max(0, n.l)
// (W m^-2 sr^-1).

#include "../shared/light_types.h"

// lightDistance of a directional light: it is infinitely far.
const float kLightFarAway = 1e30;

// Irradiance (W/m^2) arriving at `position` on a surface that faces the light, before the
// max(0, n.l) factor; toLight: unit vector from `position` towards the light; lightDistance: the
// distance to it (m), kLightFarAway for a directional light.
//   point:       colour * intensity / d^2
//   spot:        the same times the falloff t^e: t = saturate((cos(angle to axis) -
//                cos(outer)) / max(0.001, cos(inner) - cos(outer))), e = 2 (glTF's smooth
//                falloff) or 1 (with inner 0 and outer 90 degrees: a diffuse emitter, cos)
//   range > 0:   times the KHR_lights_punctual window saturate(1 - (d / range)^4)^2
//   directional: colour * intensity, toLight = -direction
// d^2 is clamped to at least radius^2 (1e-8 m^2 for a true point): inside a sphere light the
// inverse square law has no meaning, and at a point light's position it would divide by zero.
// Outside a sphere light that is entirely above the surface's horizon, a uniformly emitting
// sphere of the same intensity gives exactly this irradiance, so radius changes only shadows.
vec3 lightIncidentRadiance(GpuLight light, vec3 position, out vec3 toLight,
                           out float lightDistance) {
    const vec3 radiant = light.radiantIntensity.rgb;
    if (light.lightType == SVOGI_LIGHT_DIRECTIONAL) {
        toLight = -light.directionRange.xyz;
        lightDistance = kLightFarAway;
        return radiant;
    }
    const vec3 v = light.positionRadius.xyz - position;
    const float d2 = dot(v, v);
    lightDistance = sqrt(d2);
    toLight = lightDistance > 0.0 ? v / lightDistance : vec3(0.0, 1.0, 0.0);
    const float radius = light.positionRadius.w;
    vec3 irradiance = radiant / max(d2, max(radius * radius, 1e-8));
    const float range = light.directionRange.w;
    if (range > 0.0) {
        const float q = d2 / (range * range);  // (d / range)^2
        const float window = clamp(1.0 - q * q, 0.0, 1.0);
        irradiance *= window * window;
    }
    if (light.lightType == SVOGI_LIGHT_SPOT) {
        const float cosAxis = dot(light.directionRange.xyz, -toLight);
        const float cosInner = light.cone.x;
        const float cosOuter = light.cone.y;
        const float t = clamp((cosAxis - cosOuter) / max(0.001, cosInner - cosOuter), 0.0, 1.0);
        const float exponent = light.cone.z;
        irradiance *= exponent == 2.0 ? t * t : pow(t, exponent);
    }
    return irradiance;
}

// World-space size (m) of one texel of the light's shadow map around a point `distance` metres
// from the light (for directional lights the distance does not matter).
float shadowTexelSize(GpuLight light, float distance) {
    return light.shadowTexel.x + light.shadowTexel.y * distance;
}

// The coordinate for texture(samplerCubeShadow, coord) of a point: the direction from the light,
// and the reference depth (distance - bias) / far. bias is in metres, towards the light.
vec4 cubeShadowCoord(GpuLight light, vec3 point, float bias) {
    const vec3 v = point - light.positionRadius.xyz;
    return vec4(v, (length(v) - bias) * light.shadowTexel.z);
}

// The coordinate for texture(sampler2DArrayShadow, coord) of a point: (uv, layer, reference
// depth). Returns false when the point is outside the map's frustum, where nothing was rendered
// that could shadow it (the caller counts it as lit). bias is in metres, towards the light.
bool planarShadowCoord(GpuLight light, vec3 point, float bias, out vec4 coord) {
    const vec4 clip = light.shadowViewProj * vec4(point, 1.0);
    coord = vec4(0.0);
    if (clip.w <= 0.0) return false;
    const vec3 ndc = clip.xyz / clip.w;
    if (any(greaterThan(abs(ndc.xy), vec2(1.0)))) return false;
    float reference;
    if (light.lightType == SVOGI_LIGHT_DIRECTIONAL)
        reference = 0.5 * ndc.z + 0.5 - bias * light.shadowTexel.z;
    else
        reference = (distance(point, light.positionRadius.xyz) - bias) * light.shadowTexel.z;
    coord = vec4(0.5 * ndc.xy + 0.5, float(light.planarShadowLayer), reference);
    return true;
}
