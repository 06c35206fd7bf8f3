#version 450 core
// Stage solid_voxelize, fragment shader: one surface crossing of the column at this pixel.
// Flips the bit of every voxel (i, j, k) of the column whose centre lies on or above the
// surface, k + 0.5 >= depth (the tie rule of gpu/voxelize/solid_voxelize.hpp), with atomicXor on the bit
// buffer: column (i, j) owns uSolid.wordsPerColumn words from (i + N * j) * uSolid.wordsPerColumn, voxel
// k is bit k % 32 of word k / 32; for N < 32 only the low N bits of the one word are used. No
// colour is written: the framebuffer has no attachments.
#include "shared/bindings.h"

layout(std430, binding = SVOGI_SOLID_TARGET_BINDING) buffer SolidBits {
    uint solidBits[];
};

flat in vec3 g_planeAnchor;
flat in vec2 g_planeSlope;
flat in vec2 g_depthRange;
flat in vec3 g_vertices[3];

// The grid and the column words (max(1, N / 32)): `uSolid`, a SolidVoxelizeParams.
#include "shared/solid_voxelize_params.h"

double edgeFunction(dvec2 a, dvec2 b, dvec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// The depth of the point of the projected triangle closest (in x, y) to the pixel centre `c`,
// for a centre outside it: the closest point lies on an edge. In double: the inputs are floats,
// so the differences are exact and the products nearly so.
float closestDepth(dvec2 c) {
    double best = 0.0, depth = 0.0;
    for (int k = 0; k < 3; ++k) {
        const dvec3 a = dvec3(g_vertices[k]), b = dvec3(g_vertices[(k + 1) % 3]);
        const dvec2 d = b.xy - a.xy;
        const double length2 = dot(d, d);
        const double t = length2 > 0.0 ? clamp(dot(c - a.xy, d) / length2, 0.0, 1.0) : 0.0;
        const dvec2 q = a.xy + t * d;
        const double distance2 = dot(c - q, c - q);
        if (k == 0 || distance2 < best) {
            best = distance2;
            depth = a.z + t * (b.z - a.z);
        }
    }
    return float(depth);
}

// Whether `c` lies inside or on the unsnapped projected triangle (false for a zero-area one).
bool coversCentre(dvec2 c) {
    const dvec2 v0 = dvec2(g_vertices[0].xy), v1 = dvec2(g_vertices[1].xy),
                v2 = dvec2(g_vertices[2].xy);
    const double area = edgeFunction(v0, v1, v2);
    if (area == 0.0) {
        return false;
    }
    const double s = sign(area);
    return s * edgeFunction(v0, v1, c) >= 0.0 && s * edgeFunction(v1, v2, c) >= 0.0 &&
           s * edgeFunction(v2, v0, c) >= 0.0;
}

void main() {
    const ivec2 pixel = ivec2(gl_FragCoord.xy);
    // gl_FragCoord.xy = pixel + 0.5 without multisampling: the pixel centre, exactly.
    // A centre inside the projected triangle takes the plane's depth there. One that the
    // rasterizer's vertex snapping covers though it lies outside (within 1/512 pixel) takes the
    // depth of the triangle's closest point: extrapolating the plane would put a steep
    // triangle's crossing far from the surface, and two triangles folded over a silhouette edge
    // both snapped over the centre would flip the voxels between their far-apart depths. At
    // the closest point both give the shared edge's depth and cancel.
    float depth;
    if (coversCentre(dvec2(gl_FragCoord.xy))) {
        precise vec2 offset = gl_FragCoord.xy - g_planeAnchor.xy;
        precise float plane =
            g_planeAnchor.z + g_planeSlope.x * offset.x + g_planeSlope.y * offset.y;
        depth = clamp(plane, g_depthRange.x, g_depthRange.y);
    } else {
        depth = closestDepth(dvec2(gl_FragCoord.xy));
    }

    // The lowest k with k + 0.5 >= depth; k + 0.5 is exact in float, so the corrections make
    // the comparison exact whatever the rounding of depth - 0.5.
    const int n = uSolid.resolution;
    int first = int(clamp(ceil(depth - 0.5), 0.0, float(n)));
    if (first < n && float(first) + 0.5 < depth) {
        ++first;
    }
    if (first > 0 && float(first - 1) + 0.5 >= depth) {
        --first;
    }
    if (first >= n) {
        return;  // the surface lies above every centre of the column
    }

    const uint words = uSolid.wordsPerColumn;
    const uint base = (uint(pixel.x) + uint(n) * uint(pixel.y)) * words;
    // N < 32: the word's bits N..31 stay clear.
    const uint valid = n >= 32 ? 0xFFFFFFFFu : ((1u << uint(n)) - 1u);
    for (uint w = uint(first) / 32u; w < words; ++w) {
        const int below = first - int(32u * w);  // bits of this word under the surface
        const uint mask = below > 0 ? (0xFFFFFFFFu << uint(below)) : 0xFFFFFFFFu;
        atomicXor(solidBits[base + w], mask & valid);
    }
}
