#version 450 core
// Stage "cone_trace": deferred shading of every G-buffer pixel with voxel cone tracing
// (gpu/frame/cone_trace.hpp documents the options, the cone layout and the weights).
#include "shared/bindings.h"
#include "shared/cone_trace_params.h"

layout(local_size_x = 8, local_size_y = 8) in;

#include "camera.glsl"
#include "orthonormal_basis.glsl"
#define SVOGI_SHADOW_DEPTH_SAMPLERS 1
#include "shadow_lookup.glsl"
#include "soft_shadow.glsl"
// The volume kind is chosen by a define (SVOGI_VOLUME_DENSE or SVOGI_VOLUME_OCTREE);
// each sampling file is active only under its own define.
#include "dense_volume_sampling.glsl"
#include "octree_volume_sampling.glsl"
#include "cone_tracing.glsl"
#include "diffuse_gather.glsl"

layout(std430, binding = SVOGI_LIGHT_BINDING) readonly buffer Lights { GpuLight lights[]; };
layout(binding = SVOGI_GBUFFER_POSITION_UNIT) uniform sampler2D uGPosition;
layout(binding = SVOGI_GBUFFER_NORMAL_UNIT) uniform sampler2D uGNormal;
layout(binding = SVOGI_GBUFFER_BASE_COLOR_UNIT) uniform sampler2D uGBaseColor;
layout(binding = SVOGI_GBUFFER_EMISSION_UNIT) uniform sampler2D uGEmission;
layout(rgba32f, binding = 0) writeonly uniform image2D uOutput;
// With uCone.interleavedCones: the diffuse gather (rgb the mean incident radiance, before the
// albedo; a the occlusion), which IndirectFilterStage averages and adds to uOutput.
layout(rgba32f, binding = 1) writeonly uniform image2D uGather;

// Modes (ConeTraceMode).
const int kModeGi = 0, kModeDirect = 1, kModeIndirect = 2, kModeSpecular = 3, kModeAo = 4,
          kModePhong = 5, kModeVoxels = 6;

// The stage's parameters: `uCone`, a ConeTraceParams (shared/cone_trace_params.h).

const float kPi = 3.14159265358979;

// The turn of a pixel's diffuse cone set about its normal, in azimuth spacings: the 16 pixels
// of a 4x4 tile take the 16 phases (k + 1/2) / 16 in a 4x4 Bayer order, so that every 2x2 block
// holds phases a quarter apart (IndirectFilterStage averages them; docs/cone_model.md).
float interleavedPhase(ivec2 pixel) {
    const int order[16] = int[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);
    return (float(order[(pixel.y & 3) * 4 + (pixel.x & 3)]) + 0.5) / 16.0;
}

vec3 fresnelSchlick(vec3 f0, float cosTheta) {
    return f0 + (1.0 - f0) * pow(1.0 - clamp(cosTheta, 0.0, 1.0), 5.0);
}

// Normalised Blinn-Phong lobe with the exponent of a GGX roughness (alpha = roughness^2).
float blinnPhong(vec3 n, vec3 h, float roughness) {
    float alpha = max(roughness * roughness, 1e-3);
    float s = max(2.0 / (alpha * alpha) - 2.0, 0.0);
    return (s + 8.0) / (8.0 * kPi) * pow(max(dot(n, h), 0.0), s);
}

// The voxel view (seed figure 12): the volume's voxels at one mip level, ray-marched from the
// camera and composited front to back, showing each voxel's premultiplied radiance.
vec3 shadeVoxels(vec2 pixel, vec2 size) {
    vec3 dir = cameraRayDirection(pixel, size);
    vec3 lo = uVolume.origin, hi = uVolume.origin + vec3(uVolume.extent);
    vec3 inv = 1.0 / dir;
    vec3 t0 = (lo - uCamera.position.xyz) * inv, t1 = (hi - uCamera.position.xyz) * inv;
    float tNear = max(max(min(t0.x, t1.x), min(t0.y, t1.y)), max(min(t0.z, t1.z), 0.0));
    float tFar = min(min(max(t0.x, t1.x), max(t0.y, t1.y)), max(t0.z, t1.z));
    vec3 c = vec3(0.0);
    float a = 0.0;
    float step = 0.25 * uVolume.voxelSize * exp2(float(uCone.voxelLevel));
    for (float t = tNear + 0.5 * step; t < tFar && a < 0.995; t += step) {
        vec4 s = volumeFetchVoxel(uCamera.position.xyz + t * dir, uCone.voxelLevel);
        if (s.a > 0.0) {
            c += (1.0 - a) * s.rgb / s.a;  // a voxel is opaque in this view
            a = 1.0;
        }
    }
    return c + (1.0 - a) * uCone.background.rgb;
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(uOutput);
    if (any(greaterThanEqual(pixel, size))) return;
    if (uCone.mode == kModeVoxels) {
        imageStore(uOutput, pixel, vec4(shadeVoxels(vec2(pixel) + 0.5, vec2(size)), 1.0));
        return;
    }
    vec4 gPosition = texelFetch(uGPosition, pixel, 0);
    if (gPosition.w == 0.0) {
        imageStore(uOutput, pixel, vec4(uCone.background.rgb, 1.0));
        return;
    }
    vec3 p = gPosition.xyz;
    vec4 gNormal = texelFetch(uGNormal, pixel, 0);
    vec3 n = normalize(gNormal.xyz);
    float roughness = gNormal.w;
    vec4 gBase = texelFetch(uGBaseColor, pixel, 0);
    vec3 albedo = gBase.rgb;
    float metallic = gBase.a;
    vec3 emission = uCone.emissionEnabled != 0 ? texelFetch(uGEmission, pixel, 0).rgb : vec3(0.0);
    vec3 v = normalize(uCamera.position.xyz - p);
    vec3 diffuseColor = albedo * (1.0 - metallic);
    // A material without a specular lobe worth a cone (Material::isGlossy: roughness 1 and no
    // metal) is shaded as the reference's diffuse BSDF, whatever the other materials are.
    bool glossy = uCone.specularEnabled != 0 && (roughness < 1.0 || metallic > 0.0);
    vec3 f0 = mix(vec3(0.04), albedo, metallic);
    // Cones start off the surface, by as many voxels as its layer is thick along n, so that
    // they do not sample the surface's own voxels (cone_tracing.glsl).
    float layer = surfaceLayerVoxels(n);
    float offset = uCone.coneOffset * layer;
    float shadowOffset = uCone.shadowConeOffset * layer;

    // Direct light, with a soft shadow towards each (sphere) light: from its shadow map
    // (soft_shadow.glsl) or from a cone (cone_tracing.glsl).
    vec3 direct = vec3(0.0);
    for (int i = 0; uCone.directEnabled != 0 && i < uCone.lightCount; ++i) {
        vec3 l;
        float d;
        vec3 e = lightIncidentRadiance(lights[i], p, l, d);
        float ndl = max(dot(n, l), 0.0);
        if (ndl <= 0.0 || all(equal(e, vec3(0.0)))) continue;
        float visibility = 1.0;
        if (uCone.mode != kModePhong && uCone.shadowMapShadows != 0) {
            visibility = shadowMapVisibility(lights[i], p, n, l, d);
        } else if (uCone.mode != kModePhong && uCone.shadowConesEnabled != 0) {
            float radius = lights[i].positionRadius.w;
            float aperture = lights[i].lightType == SVOGI_LIGHT_DIRECTIONAL
                                 ? uCone.minShadowAperture
                                 : max(uCone.minShadowAperture, 2.0 * asin(clamp(radius / max(d, 1e-6), 0.0, 1.0)));
            float reach = min(d - radius, uCone.maxDistance);
            visibility = traceVisibility(p, n, shadowOffset, l, aperture, reach);
        }
        vec3 brdf = diffuseColor / kPi;
        if (glossy) {
            vec3 h = normalize(l + v);
            brdf += fresnelSchlick(f0, dot(h, v)) * blinnPhong(n, h, roughness);
        }
        direct += brdf * e * ndl * visibility;
    }
    if (uCone.mode == kModePhong) {
        imageStore(uOutput, pixel, vec4(direct + emission, 1.0));
        return;
    }
    if (uCone.mode == kModeDirect) {
        imageStore(uOutput, pixel, vec4(direct + emission, 1.0));
        return;
    }

    // Indirect diffuse and ambient occlusion (diffuse_gather.glsl).
    vec3 indirect = vec3(0.0);
    float occlusion = 0.0;
    if (uCone.diffuseConesEnabled != 0) {
        vec4 gathered = gatherDiffuse(p, n, offset, uCone.diffuseConeCount, uCone.diffuseAperture,
                                      uCone.diffuseTilt, uCone.maxDistance, uCone.aoDistance,
                                      uCone.interleavedCones != 0 ? interleavedPhase(pixel) : 0.0);
        indirect = gathered.rgb;
        occlusion = gathered.a;
    }
    // Outgoing diffuse radiance: albedo / pi * E, E = pi * sum(w L) / sum(w).
    vec3 indirectDiffuse = diffuseColor * indirect;
    float ao = 1.0 - clamp(occlusion, 0.0, 1.0);

    vec3 specular = vec3(0.0);
    if (glossy && uCone.specularConeEnabled != 0) {
        vec3 r = reflect(-v, n);
        float aperture = max(uCone.minSpecularAperture, 0.5 * kPi * roughness * roughness);
        ConeResult s = traceCone(p, n, offset, r, aperture, uCone.maxDistance, uCone.aoDistance);
        specular = fresnelSchlick(f0, dot(n, v)) * s.radiance;
    }

    if (uCone.interleavedCones != 0) {
        // The filter adds the diffuse term (and in mode ao writes the occlusion).
        imageStore(uGather, pixel, vec4(indirect, occlusion));
        indirectDiffuse = vec3(0.0);
        ao = 0.0;
    }

    vec3 color;
    if (uCone.mode == kModeIndirect)
        color = indirectDiffuse;
    else if (uCone.mode == kModeSpecular)
        color = specular;
    else if (uCone.mode == kModeAo)
        color = vec3(ao);
    else
        color = direct + indirectDiffuse + specular + emission;
    imageStore(uOutput, pixel, vec4(color, 1.0));
}
