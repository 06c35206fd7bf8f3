#version 450 core
// Stage voxelize, fragment shader: the voxel this fragment lands in and its attributes (the
// rule: core/reference/cpu_voxelizer.hpp), handed to emitVoxelFragment(), which the output include
// selected by SVOGI_VOXEL_OUTPUT implements (dense: fixed-point sums; octree: a fragment list).
// No colour is written: the framebuffer has no attachments.
//
// SVOGI_VOXELIZE_CONSERVATIVE = 1 (VoxelizeMode::Conservative): the fragment is a candidate
// pixel column (the geometry shader emitted a superset of the pixels the triangle touches).
// Pixels outside the triangle's projected bounding box are dropped; then every voxel of the
// column between the depths the triangle's plane takes over the pixel square (clamped to the
// triangle's own depth range; the whole range for zero-area and sliver triangles) is tested
// with the exact triangle-box test (shaders/include/triangle_box_overlap.glsl, closed boxes,
// grown by SVOGI_CONSERVATIVE_TOLERANCE voxels) and emitted when it passes. All voxels of one
// fragment share its attributes, interpolated (extrapolated, off the triangle) at the pixel
// centre.

#include "shared/scene_types.h"

in VoxelizeFragment {
    vec3 normal;
    vec2 uv;
    vec2 uv1;
    vec4 color;
    vec4 tangent;
}
f_in;
flat in vec3 g_planeAnchor;
flat in vec2 g_planeSlope;
flat in vec3 g_faceNormal;
flat in uint g_material;
flat in int g_axis;

#ifndef SVOGI_VOXELIZE_CONSERVATIVE
#define SVOGI_VOXELIZE_CONSERVATIVE 0
#endif
#if SVOGI_VOXELIZE_CONSERVATIVE
flat in vec3 g_triangleA;
flat in vec3 g_triangleB;
flat in vec3 g_triangleC;
flat in vec4 g_projectedBounds;
flat in vec2 g_depthBounds;
flat in int g_hasPlane;
#include "triangle_box_overlap.glsl"
const float kTolerance = SVOGI_CONSERVATIVE_TOLERANCE;
// Extra depth around the plane's range over the pixel: float round-off of the corner depths
// and voxels within kTolerance of the column (|slope| <= 1 on the dominant axis).
const float kDepthSlack = 1e-3;
#endif

#include "voxel_surface_attributes.glsl"

// The grid and the output: `uVoxelize`, a VoxelizeParams.
#include "shared/voxelize_params.h"

#include "voxel_output.glsl"
#include "canonical_triangle.glsl"


#if SVOGI_VOXELIZE_CONSERVATIVE
float planeDepth(vec2 p) {
    const vec2 offset = p - g_planeAnchor.xy;
    return g_planeAnchor.z + g_planeSlope.x * offset.x + g_planeSlope.y * offset.y;
}
#endif

void main() {
    const ivec2 pixel = ivec2(gl_FragCoord.xy);
#if SVOGI_VOXELIZE_CONSERVATIVE
    const vec2 low = vec2(pixel), high = low + 1.0;
    if (any(greaterThan(low, g_projectedBounds.zw + kTolerance)) ||
        any(lessThan(high, g_projectedBounds.xy - kTolerance))) {
        return;  // a spike of the dilated triangle, or the quad's corner
    }
    float depthLow = g_depthBounds.x, depthHigh = g_depthBounds.y;
    if (g_hasPlane != 0) {
        const float d0 = planeDepth(low), d1 = planeDepth(vec2(high.x, low.y));
        const float d2 = planeDepth(vec2(low.x, high.y)), d3 = planeDepth(high);
        depthLow = max(depthLow, min(min(d0, d1), min(d2, d3)) - kDepthSlack);
        depthHigh = min(depthHigh, max(max(d0, d1), max(d2, d3)) + kDepthSlack);
    }
    // Layer k spans [k, k + 1]: it can be touched when k <= high and k + 1 >= low.
    const int firstLayer = max(int(ceil(depthLow - kTolerance)) - 1, 0);
    const int lastLayer = min(int(floor(depthHigh + kTolerance)), uVoxelize.resolution - 1);
    if (firstLayer > lastLayer) {
        return;  // outside the grid in depth
    }
#else
    // The two projected coordinates are the pixel's, exactly; the depth is the plane's at the
    // pixel centre (gl_FragCoord.xy = pixel + 0.5 without multisampling).
    const vec2 offset = gl_FragCoord.xy - g_planeAnchor.xy;
    const float depth = g_planeAnchor.z + g_planeSlope.x * offset.x + g_planeSlope.y * offset.y;
    const float layer = floor(depth);
    if (layer < 0.0 || layer >= float(uVoxelize.resolution)) {
        return;  // outside the grid in depth
    }
    const ivec3 voxel = unswizzleFromAxis(ivec3(pixel, int(layer)), g_axis);
#endif

    vec4 albedo;
    vec3 normal, emission;
    const VoxelSurfacePoint point =
        VoxelSurfacePoint(f_in.normal, f_in.uv, f_in.uv1, f_in.color, f_in.tangent);
    if (!voxelSurfaceAttributes(g_material, point, g_faceNormal, albedo, normal, emission)) {
        return;
    }

#if SVOGI_VOXELIZE_CONSERVATIVE
    for (int k = firstLayer; k <= lastLayer; ++k) {
        const vec3 centre = vec3(low + 0.5, float(k) + 0.5);
        if (triangleMeetsVoxel(g_triangleA, g_triangleB, g_triangleC, centre, kTolerance)) {
            emitVoxelFragment(unswizzleFromAxis(ivec3(pixel, k), g_axis), albedo, normal,
                              emission);
        }
    }
#else
    emitVoxelFragment(voxel, albedo, normal, emission);
#endif
}
