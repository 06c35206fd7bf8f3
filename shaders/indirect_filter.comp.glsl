#version 450 core
// Stage "indirect_filter" (gpu/frame/indirect_filter.hpp): the geometry-aware average of the
// interleaved diffuse gather over a 4x4 window, added to the cone tracer's image.
#include "shared/bindings.h"
#include "shared/indirect_filter_params.h"  // uFilter: the stage's parameters

layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = SVOGI_GBUFFER_POSITION_UNIT) uniform sampler2D uGPosition;
layout(binding = SVOGI_GBUFFER_NORMAL_UNIT) uniform sampler2D uGNormal;
layout(binding = SVOGI_GBUFFER_BASE_COLOR_UNIT) uniform sampler2D uGBaseColor;
layout(binding = SVOGI_GATHER_UNIT) uniform sampler2D uGather;  // rgb: mean incident radiance, a: occlusion
layout(rgba32f, binding = 0) uniform image2D uOutput;
// Temporal accumulation (ConeTraceOptions::temporalHistory): the last frame's accumulated
// gather and G-buffer positions, and this frame's accumulated gather for the next.
layout(binding = SVOGI_HISTORY_UNIT) uniform sampler2D uHistory;
layout(binding = SVOGI_PREVIOUS_POSITION_UNIT) uniform sampler2D uPreviousPosition;
layout(rgba32f, binding = 1) writeonly uniform image2D uHistoryOut;

// Modes (ConeTraceMode): the filter runs for gi, indirect and ao.
const int kModeGi = 0, kModeIndirect = 2, kModeAo = 4;

// The window's weight per axis at offsets -2..2: the two ends share a residue modulo 4, so each
// of the 4 residues (and, over both axes, each of the 16 cone sets) weighs the same, 1/16 of
// the total, and the window is centred on the pixel.
const float kAxisWeights[5] = float[5](0.5, 1.0, 1.0, 1.0, 0.5);

// How much a neighbour at position q with normal m counts as the same surface as the pixel at
// p with normal n: its normal within about 20 degrees (full weight within 12) and its point
// within one voxel of the pixel's tangent plane (full weight within half of one). The gathered
// light changes over a voxel, so neighbours across an edge or a depth step are left out.
float sameSurface(vec3 p, vec3 n, vec3 q, vec3 m) {
    const float facing = smoothstep(0.94, 0.98, dot(n, m));
    const float planeDistance = abs(dot(n, q - p));
    const float onPlane = 1.0 - smoothstep(0.5 * uFilter.planeTolerance, uFilter.planeTolerance, planeDistance);
    return facing * onPlane;
}

void main() {
    const ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    const ivec2 size = imageSize(uOutput);
    if (any(greaterThanEqual(pixel, size))) return;
    const vec4 gPosition = texelFetch(uGPosition, pixel, 0);
    if (gPosition.w == 0.0) return;  // background: the tracer wrote it
    const vec3 p = gPosition.xyz;
    const vec3 n = normalize(texelFetch(uGNormal, pixel, 0).xyz);
    vec4 sum = vec4(0.0);
    float weightSum = 0.0;
    for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
            const ivec2 q = pixel + ivec2(dx, dy);
            if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
            const vec4 qPosition = texelFetch(uGPosition, q, 0);
            if (qPosition.w == 0.0) continue;
            const vec3 m = normalize(texelFetch(uGNormal, q, 0).xyz);
            const float w = kAxisWeights[dx + 2] * kAxisWeights[dy + 2] *
                            sameSurface(p, n, qPosition.xyz, m);
            if (w <= 0.0) continue;
            sum += w * texelFetch(uGather, q, 0);
            weightSum += w;
        }
    }
    // The pixel itself always counts (weight 1), so weightSum > 0.
    vec4 gathered = sum / weightSum;
    if (uFilter.temporal != 0) {
        // The last frame's light at this point: its pixel there, if it saw the same point
        // (within one voxel: the gathered light changes over a voxel). g + h (previous - g) is g
        // exactly where nothing changed.
        if (uFilter.historyValid != 0) {
            const vec4 clip = uFilter.previousViewProjection * vec4(p, 1.0);
            if (clip.w > 0.0) {
                const vec2 uv = 0.5 * clip.xy / clip.w + 0.5;
                const ivec2 previous = ivec2(floor(uv * vec2(size)));
                if (all(greaterThanEqual(previous, ivec2(0))) && all(lessThan(previous, size))) {
                    const vec4 seen = texelFetch(uPreviousPosition, previous, 0);
                    if (seen.w != 0.0 && distance(seen.xyz, p) <= uFilter.planeTolerance)
                        gathered += uFilter.temporalHistory * (texelFetch(uHistory, previous, 0) - gathered);
                }
            }
        }
        imageStore(uHistoryOut, pixel, gathered);
    }
    const vec4 base = texelFetch(uGBaseColor, pixel, 0);
    const vec3 diffuseColor = base.rgb * (1.0 - base.a);  // as cone_trace.comp.glsl
    vec4 color = imageLoad(uOutput, pixel);
    if (uFilter.mode == kModeAo)
        color.rgb = vec3(1.0 - clamp(gathered.a, 0.0, 1.0));
    else if (uFilter.mode == kModeIndirect)
        color.rgb = diffuseColor * gathered.rgb;
    else
        color.rgb += diffuseColor * gathered.rgb;
    imageStore(uOutput, pixel, color);
}
