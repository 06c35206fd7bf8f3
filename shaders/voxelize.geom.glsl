#version 450 core
// Stage voxelize, geometry shader: projects each triangle on its dominant axis (the rule is
// stated in full in core/reference/cpu_voxelizer.hpp, which implements it on the CPU).
//
// The vertices are first put in a canonical order (lexicographic in grid space), so that
// everything computed from here on (the normal, the depth plane, the order the rasterizer sees
// the vertices in, hence its interpolation) depends on the triangle, not on the order its
// vertices come in: a scene with its triangles and vertices permuted gives bit-identical
// fragments.
//
// SVOGI_VOXELIZE_CONSERVATIVE = 1 (VoxelizeMode::Conservative): the fragment shader needs every
// pixel whose closed square the projected triangle touches. With GL_NV_conservative_raster
// (uVoxelize.hardwareConservative) the rasterizer provides them and the triangle is emitted as is
// (untested here: llvmpipe lacks it). Otherwise each edge is moved out by the pixel's
// half-diagonal in its own normal's L1 sense (Hasselgren, Akenine-Moeller and Ohlsson 2005,
// "Conservative Rasterization", GPU Gems 2 ch. 42; OpenGL Insights ch. 22) plus a margin for the
// rasterizer's sub-pixel snapping and tie rules, and adjacent moved edges are intersected. The
// dilated triangle's spikes at acute corners are cut by the fragment shader's bounding-box
// test. Zero-area and sliver triangles, whose corners would move far or not be defined, emit
// their projected bounding box grown by half a pixel (plus the margin) as a quad instead. Either
// way the fragment shader runs the exact triangle-box test, so the emitted area only has to be a
// superset.

#ifndef SVOGI_VOXELIZE_CONSERVATIVE
#define SVOGI_VOXELIZE_CONSERVATIVE 0
#endif

layout(triangles) in;
#if SVOGI_VOXELIZE_CONSERVATIVE
layout(triangle_strip, max_vertices = 4) out;
#else
layout(triangle_strip, max_vertices = 3) out;
#endif

in VoxelizeVertex {
    vec3 gridPosition;
    vec3 normal;
    vec2 uv;
    vec2 uv1;
    vec4 color;
    vec4 tangent;
    flat uint material;
}
v_in[];

out VoxelizeFragment {
    vec3 normal;
    vec2 uv;
    vec2 uv1;
    vec4 color;
    vec4 tangent;
}
g_out;
// The triangle's plane in swizzled grid space: depth(x, y) = anchor.z
// + slope.x * (x - anchor.x) + slope.y * (y - anchor.y), x and y in pixels.
flat out vec3 g_planeAnchor;
flat out vec2 g_planeSlope;
// The unit face normal, oriented by the input winding: used where the interpolated vertex
// normal vanishes.
flat out vec3 g_faceNormal;
flat out uint g_material;
// 0, 1, 2: the dominant axis x, y, z (depth).
flat out int g_axis;
#if SVOGI_VOXELIZE_CONSERVATIVE
// The swizzled grid-space triangle, for the fragment shader's triangle-box test.
flat out vec3 g_triangleA;
flat out vec3 g_triangleB;
flat out vec3 g_triangleC;
// Its projected bounding box (min xy, max xy) and depth range.
flat out vec4 g_projectedBounds;
flat out vec2 g_depthBounds;
// 1: g_planeAnchor and g_planeSlope hold the plane (not a zero-area or sliver triangle).
flat out int g_hasPlane;


// Beyond the half-diagonal, in pixels: covers sub-pixel snapping (1/2^GL_SUBPIXEL_BITS) and the
// tie rule for a pixel centre exactly on a dilated edge.
const float kDilationMargin = 1.0 / 64.0;
// A corner moved further than this (pixels) is an acute spike; the quad is used instead.
const float kMaxCornerShift = 4.0;
#endif

// The grid and the output: `uVoxelize`, a VoxelizeParams.
#include "shared/voxelize_params.h"

#include "canonical_triangle.glsl"

#if SVOGI_VOXELIZE_CONSERVATIVE
float cross2(vec2 u, vec2 v) {
    return u.x * v.y - u.y * v.x;
}

// Emits the area described at the top: a, b, c in canonical order (order[k] is the input
// index of the k-th), the attributes extended affinely from the projected triangle to the
// emitted corners (their average for a zero-area or sliver triangle).
void emitConservative(vec3 a, vec3 b, vec3 c, int order[3], vec3 n[3], vec2 uv[3],
                      vec2 uv1[3], vec4 color[3], vec4 tangent[3], vec3 faceNormal, int axis) {
    const vec3 s[3] = vec3[3](swizzleToAxis(a, axis), swizzleToAxis(b, axis),
                              swizzleToAxis(c, axis));
    const vec3 ns = swizzleToAxis(faceNormal, axis);
    const vec2 q[3] = vec2[3](s[0].xy, s[1].xy, s[2].xy);
    const float area2 = cross2(q[1] - q[0], q[2] - q[0]);
    const float longest2 = max(dot(b - a, b - a), max(dot(c - b, c - b), dot(a - c, a - c)));
    // |n| = |e1| |e2| sin(angle): a sliver's normal and plane are float noise.
    bool useQuad = !(abs(ns.z) > 1e-3 * longest2);
    const vec2 lo = min(q[0], min(q[1], q[2])), hi = max(q[0], max(q[1], q[2]));

    vec2 corner[4];
    int corners = 3;
    if (!useQuad && uVoxelize.hardwareConservative != 0) {
        corner[0] = q[0];
        corner[1] = q[1];
        corner[2] = q[2];
    } else if (!useQuad) {
        const float orient = area2 > 0.0 ? 1.0 : -1.0;
        vec2 normal[3];
        float shift[3];
        for (int i = 0; i < 3; ++i) {
            const vec2 e = q[(i + 1) % 3] - q[i];
            normal[i] = orient * vec2(e.y, -e.x);  // outward
            shift[i] = 0.5 * (abs(normal[i].x) + abs(normal[i].y)) +
                       kDilationMargin * length(normal[i]);
        }
        for (int i = 0; i < 3; ++i) {
            // Corner i lies on edges i - 1 and i: solve normal . d = shift for both.
            const vec2 u = normal[(i + 2) % 3], v = normal[i];
            const float su = shift[(i + 2) % 3], sv = shift[i];
            const vec2 d = vec2(su * v.y - sv * u.y, u.x * sv - v.x * su) / cross2(u, v);
            useQuad = useQuad || !(length(d) <= kMaxCornerShift);  // also catches NaN
            corner[i] = q[i] + d;
        }
    }
    if (useQuad) {
        const float grow = 0.5 + kDilationMargin;
        corner[0] = lo - grow;
        corner[1] = vec2(hi.x + grow, lo.y - grow);
        corner[2] = vec2(lo.x - grow, hi.y + grow);
        corner[3] = hi + grow;
        corners = 4;
    }

    const float scale = 2.0 / float(uVoxelize.resolution);
    const vec3 unitNormal = all(equal(faceNormal, vec3(0.0))) ? vec3(0.0) : normalize(faceNormal);
    for (int k = 0; k < corners; ++k) {
        vec3 w = vec3(1.0 / 3.0);
        if (!useQuad) {
            const vec2 p = corner[k];
            w.y = cross2(p - q[0], q[2] - q[0]) / area2;
            w.z = cross2(q[1] - q[0], p - q[0]) / area2;
            w.x = 1.0 - w.y - w.z;
        }
        gl_Position = vec4(corner[k] * scale - 1.0, 0.0, 1.0);
        g_out.normal = w.x * n[order[0]] + w.y * n[order[1]] + w.z * n[order[2]];
        g_out.uv = w.x * uv[order[0]] + w.y * uv[order[1]] + w.z * uv[order[2]];
        g_out.uv1 = w.x * uv1[order[0]] + w.y * uv1[order[1]] + w.z * uv1[order[2]];
        g_out.color = w.x * color[order[0]] + w.y * color[order[1]] + w.z * color[order[2]];
        g_out.tangent =
            w.x * tangent[order[0]] + w.y * tangent[order[1]] + w.z * tangent[order[2]];
        g_planeAnchor = s[0];
        g_planeSlope = useQuad ? vec2(0.0) : -ns.xy / ns.z;
        g_faceNormal = unitNormal;
        g_material = v_in[0].material;
        g_axis = axis;
        g_triangleA = s[0];
        g_triangleB = s[1];
        g_triangleC = s[2];
        g_projectedBounds = vec4(lo, hi);
        g_depthBounds = vec2(min(s[0].z, min(s[1].z, s[2].z)), max(s[0].z, max(s[1].z, s[2].z)));
        g_hasPlane = useQuad ? 0 : 1;
        EmitVertex();
    }
    EndPrimitive();
}
#endif

void main() {
    vec3 p[3] = vec3[3](v_in[0].gridPosition, v_in[1].gridPosition, v_in[2].gridPosition);
    vec3 n[3] = vec3[3](v_in[0].normal, v_in[1].normal, v_in[2].normal);
    vec2 uv[3] = vec2[3](v_in[0].uv, v_in[1].uv, v_in[2].uv);
    vec2 uv1[3] = vec2[3](v_in[0].uv1, v_in[1].uv1, v_in[2].uv1);
    vec4 color[3] = vec4[3](v_in[0].color, v_in[1].color, v_in[2].color);
    vec4 tangent[3] = vec4[3](v_in[0].tangent, v_in[1].tangent, v_in[2].tangent);
    const vec3 windingNormal = cross(p[1] - p[0], p[2] - p[0]);

    int order[3];
    canonicalOrder(p, order);
    const vec3 a = p[order[0]], b = p[order[1]], c = p[order[2]];

    vec3 faceNormal = cross(b - a, c - a);
#if !SVOGI_VOXELIZE_CONSERVATIVE
    if (all(equal(faceNormal, vec3(0.0)))) {
        return;  // degenerate: no area to rasterize, no plane
    }
#endif
    const int axis = dominantAxis(faceNormal);
    const vec3 ns = swizzleToAxis(faceNormal, axis);
    const vec3 sa = swizzleToAxis(a, axis);
    if (dot(faceNormal, windingNormal) < 0.0) {
        faceNormal = -faceNormal;
    }

    const float scale = 2.0 / float(uVoxelize.resolution);
#if SVOGI_VOXELIZE_CONSERVATIVE
    emitConservative(a, b, c, order, n, uv, uv1, color, tangent, faceNormal, axis);
    return;
#endif
    for (int k = 0; k < 3; ++k) {
        const int i = order[k];
        const vec3 s = swizzleToAxis(p[i], axis);
        gl_Position = vec4(s.xy * scale - 1.0, 0.0, 1.0);
        g_out.normal = n[i];
        g_out.uv = uv[i];
        g_out.uv1 = uv1[i];
        g_out.color = color[i];
        g_out.tangent = tangent[i];
        g_planeAnchor = sa;
        g_planeSlope = -ns.xy / ns.z;
        g_faceNormal = normalize(faceNormal);
        g_material = v_in[0].material;
        g_axis = axis;
        EmitVertex();
    }
    EndPrimitive();
}
