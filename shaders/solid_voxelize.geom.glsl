#version 450 core
// Stage solid_voxelize, geometry shader: projects each triangle along z (always: the parity
// fill counts crossings along z columns) and hands the fragment shader the triangle's plane.
//
// The vertices are first put in a canonical order (lexicographic in grid space, as in
// voxelize.geom.glsl), so that the plane, and the order the rasterizer sees the vertices in,
// depend on the triangle as a set of points, not on its winding or its vertices' order. A
// vertex shared by two triangles is emitted at bit-identical window coordinates by both, so the
// rasterizer's tie rule sees one shared edge and the projection stays watertight.
//
// A triangle whose plane contains z (n.z = 0) has a zero-area projection; it is still emitted
// (the rasterizer gives it no fragments unless snapping gives it area, and then its neighbours'
// shared edges need it); the fragment shader then takes the depth of its closest point.

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in SolidVoxelizeVertex {
    vec3 gridPosition;
}
v_in[];

// depth(x, y) = g_planeAnchor.z + g_planeSlope.x * (x - g_planeAnchor.x)
//             + g_planeSlope.y * (y - g_planeAnchor.y), x and y in pixels (grid units).
flat out vec3 g_planeAnchor;
flat out vec2 g_planeSlope;
// The triangle's depth range: the plane is clamped to it (float rounding at a centre inside).
flat out vec2 g_depthRange;
// The vertices in grid units, canonical order: a centre that the rasterizer's snapping puts
// outside the (unsnapped) projected triangle takes the depth of the triangle's closest point.
flat out vec3 g_vertices[3];

// The grid: `uSolid`, a SolidVoxelizeParams.
#include "shared/solid_voxelize_params.h"

bool isBefore(vec3 a, vec3 b) {
    return a.x < b.x || (a.x == b.x && (a.y < b.y || (a.y == b.y && a.z < b.z)));
}

void main() {
    const vec3 p[3] = vec3[3](v_in[0].gridPosition, v_in[1].gridPosition, v_in[2].gridPosition);
    int order[3] = int[3](0, 1, 2);
    if (isBefore(p[order[1]], p[order[0]]))
        order = int[3](order[1], order[0], order[2]);
    if (isBefore(p[order[2]], p[order[1]]))
        order = int[3](order[0], order[2], order[1]);
    if (isBefore(p[order[1]], p[order[0]]))
        order = int[3](order[1], order[0], order[2]);
    const vec3 a = p[order[0]], b = p[order[1]], c = p[order[2]];

    const vec3 normal = cross(b - a, c - a);
    const vec2 slope = normal.z != 0.0 ? -normal.xy / normal.z : vec2(0.0);
    const float low = min(a.z, min(b.z, c.z)), high = max(a.z, max(b.z, c.z));
    const vec3 anchor = normal.z != 0.0 ? a : vec3(a.xy, low);

    // Exact: 2 / N is a power of two.
    const float scale = 2.0 / float(uSolid.resolution);
    for (int k = 0; k < 3; ++k) {
        const vec3 s = p[order[k]];
        gl_Position = vec4(s.xy * scale - 1.0, 0.0, 1.0);
        g_planeAnchor = anchor;
        g_planeSlope = slope;
        g_depthRange = vec2(low, high);
        g_vertices = vec3[3](a, b, c);
        EmitVertex();
    }
    EndPrimitive();
}
