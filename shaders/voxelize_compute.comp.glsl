#version 450 core
// Stage voxelize, compute method (VoxelizeMethod::Compute, gpu/voxelize/voxelize_compute.hpp): the
// triangle-parallel surface voxelizer of Schwarz and Seidel 2010, without the rasterizer, for
// devices whose raster hardware is weak or absent from compute queues, and for triangles much
// larger or smaller than a voxel (a triangle's cost is its own column count, not a fragment
// count set by the viewport).
//
// One invocation per triangle (pass 0) loads it from the scene's buffers, computes its grid
// coordinates exactly as voxelize.vert.glsl does (`precise`, so the same floats), puts its
// vertices in the canonical order of voxelize.geom.glsl and picks the same dominant axis. It
// then walks the triangle's bounding-box columns along that axis and, in each column, the one to
// three layers the plane can reach, and tests each such voxel with the Schwarz-Seidel test of the
// mode (shaders/include/schwarz_seidel_overlap.glsl): 6-separating for thin, the exact closed-box
// overlap grown by SVOGI_CONSERVATIVE_TOLERANCE for conservative. A triangle with more than
// uVoxelize.largeColumns columns is instead appended to a list, and pass 1 (an indirect dispatch, one
// work group per listed triangle) spreads its columns over the group's 64 invocations, so one
// large triangle does not serialise a whole dispatch.
//
// Each voxel that passes gets the attributes of its column centre projected on the triangle's
// plane along the dominant axis (the rasterizer's pixel centre), with barycentric weights
// clamped to the triangle and renormalised (a column whose centre lies off the triangle takes
// the nearest attributes of the triangle, not an extrapolation), and goes to
// emitVoxelFragment(), the output include the rasterizer uses too. A triangle visits each voxel
// once, so it adds at most one fragment to a voxel, as on the raster path.
#include "shared/bindings.h"

#include "shared/scene_types.h"

#ifndef SVOGI_VOXELIZE_CONSERVATIVE
#define SVOGI_VOXELIZE_CONSERVATIVE 0
#endif

layout(local_size_x = 64) in;

#include "dispatch_1d.glsl"
#include "canonical_triangle.glsl"
#include "schwarz_seidel_overlap.glsl"
#include "voxel_surface_attributes.glsl"

layout(std430, binding = SVOGI_SCENE_POSITION_BINDING) readonly buffer ScenePositions {
    float positions[];
};
layout(std430, binding = SVOGI_SCENE_NORMAL_BINDING) readonly buffer SceneNormals {
    float normals[];
};
layout(std430, binding = SVOGI_SCENE_UV_BINDING) readonly buffer SceneUvs {
    vec2 uvs[];
};
layout(std430, binding = SVOGI_SCENE_MATERIAL_ID_BINDING) readonly buffer SceneMaterialIds {
    uint materialIds[];
};
layout(std430, binding = SVOGI_SCENE_INDEX_BINDING) readonly buffer SceneIndices {
    uint indices[];
};
layout(std430, binding = SVOGI_SCENE_VERTEX_EXTRAS_BINDING) readonly buffer SceneVertexExtras {
    GpuVertexExtras extras[];
};
// The large triangles of pass 0, for pass 1: the indirect dispatch's group counts first.
layout(std430, binding = SVOGI_LARGE_TRIANGLE_BINDING) buffer LargeTriangles {
    uint largeGroups[3];
    uint largeCount;  // appended so far (may pass the capacity: those stay in pass 0)
    uint largeTriangles[];
};

// The grid, the output, the part of the scene voxelized and the pass: `uVoxelize`, a
// VoxelizeParams.
#include "shared/voxelize_params.h"

#include "voxel_output.glsl"

#if SVOGI_VOXELIZE_CONSERVATIVE
const float kTolerance = SVOGI_CONSERVATIVE_TOLERANCE;
const bool kSixSeparating = false;
#else
const float kTolerance = 0.0;
const bool kSixSeparating = true;
#endif
// Extra depth around the layers the plane reaches in a column (float round-off of the depth);
// the test decides, so this only has to keep the candidates a superset.
const float kDepthSlack = 1e-3;

struct Triangle {
    SsTriangle test;
    vec3 s[3];       // swizzled grid coordinates, canonical order (depth = z)
    vec3 normal[3];  // vertex normals, same order
    vec2 uv[3];
    GpuVertexExtras extra[3];
    vec3 faceNormal;  // unit, oriented by the input winding (0 for zero area)
    uint material;
    int axis;         // dominant axis 0, 1, 2 (ties: x before y before z)
    ivec2 columnLow;  // swizzled columns whose voxels can pass the bounding-box test
    ivec2 columnHigh;
    ivec2 layers;     // swizzled depth layers likewise
    bool hasPlane;    // the depth plane is usable (not a zero-area or sliver triangle)
    vec2 slope;       // depth(x, y) = s[0].z + slope . ((x, y) - s[0].xy)
    float area2;      // twice the projected signed area
};

float cross2(vec2 u, vec2 v) {
    return u.x * v.y - u.y * v.x;
}

vec3 loadVec3(uint vertex, bool position) {
    const uint i = 3u * vertex;
    return position ? vec3(positions[i], positions[i + 1u], positions[i + 2u])
                    : vec3(normals[i], normals[i + 1u], normals[i + 2u]);
}

// False for a triangle that marks nothing (zero area in thin mode, or outside the grid).
bool loadTriangle(uint index, out Triangle t) {
    uint vertex[3];
    vec3 p[3];
    for (int k = 0; k < 3; ++k) {
        vertex[k] = indices[3u * index + uint(k)];
        // voxelize.vert.glsl's grid coordinates, to the bit.
        precise vec3 difference = loadVec3(vertex[k], true) - uVoxelize.gridOrigin;
        precise vec3 gridPosition = difference * uVoxelize.inverseVoxelSize;
        p[k] = gridPosition;
    }
    const vec3 windingNormal = cross(p[1] - p[0], p[2] - p[0]);
    int order[3];
    canonicalOrder(p, order);
    const vec3 a = p[order[0]], b = p[order[1]], c = p[order[2]];
    vec3 faceNormal = cross(b - a, c - a);
    const bool zeroArea = all(equal(faceNormal, vec3(0.0)));
    if (kSixSeparating && zeroArea) {
        return false;  // no plane: the thin set has nothing of it
    }
    t.axis = dominantAxis(faceNormal);
    if (dot(faceNormal, windingNormal) < 0.0) {
        faceNormal = -faceNormal;
    }
    t.faceNormal = zeroArea ? vec3(0.0) : normalize(faceNormal);
    t.test = ssSetup(a, b, c, kSixSeparating, kTolerance);
    for (int k = 0; k < 3; ++k) {
        t.s[k] = swizzleToAxis(p[order[k]], t.axis);
        t.normal[k] = loadVec3(vertex[order[k]], false);
        t.uv[k] = uvs[vertex[order[k]]];
        t.extra[k] = extras[vertex[order[k]]];
    }
    t.material = materialIds[vertex[0]];

    const vec3 low = min(t.s[0], min(t.s[1], t.s[2])), high = max(t.s[0], max(t.s[1], t.s[2]));
    const float g = t.test.boxGrowth;
    const int last = uVoxelize.resolution - 1;
    // Voxel v passes the bounding-box test when low <= v + 1 + g and high >= v - g.
    t.columnLow = max(ivec2(ceil(low.xy - 1.0 - g)), ivec2(0));
    t.columnHigh = min(ivec2(floor(high.xy + g)), ivec2(last));
    t.layers = ivec2(max(int(ceil(low.z - 1.0 - g)), 0), min(int(floor(high.z + g)), last));
#if SVOGI_VOXEL_OUTPUT == SVOGI_VOXEL_OUTPUT_DENSE
    // The dense output keeps only its slab's z-slices: walk only those. Grid z is the depth
    // for a z-dominant triangle, the columns' y for x-dominant (y, z | x) and their x for
    // y-dominant (z, x | y).
    const ivec2 slab = ivec2(uVoxelize.slabZ0, uVoxelize.slabZ0 + uVoxelize.slabDepth - 1);
    if (t.axis == 2) {
        t.layers = ivec2(max(t.layers.x, slab.x), min(t.layers.y, slab.y));
    } else if (t.axis == 0) {
        t.columnLow.y = max(t.columnLow.y, slab.x);
        t.columnHigh.y = min(t.columnHigh.y, slab.y);
    } else {
        t.columnLow.x = max(t.columnLow.x, slab.x);
        t.columnHigh.x = min(t.columnHigh.x, slab.y);
    }
#endif
    if (any(greaterThan(t.columnLow, t.columnHigh)) || t.layers.x > t.layers.y) {
        return false;
    }
    const vec3 ns = swizzleToAxis(faceNormal, t.axis);
    t.slope = -ns.xy / ns.z;
    t.area2 = cross2(t.s[1].xy - t.s[0].xy, t.s[2].xy - t.s[0].xy);
    const float longest2 = max(dot(b - a, b - a), max(dot(c - b, c - b), dot(a - c, a - c)));
    // |n| = |e1| |e2| sin(angle): a sliver's normal is float noise, its slope unusable. On the
    // dominant axis |slope| <= 1 otherwise.
    t.hasPlane = abs(ns.z) > 1e-3 * longest2 && all(lessThanEqual(abs(t.slope), vec2(1.0001)));
    return true;
}

uint columnCount(Triangle t) {
    const ivec2 size = t.columnHigh - t.columnLow + 1;
    return uint(size.x) * uint(size.y);
}

float planeDepth(Triangle t, vec2 q) {
    return t.s[0].z + dot(t.slope, q - t.s[0].xy);
}

// Tests the candidate layers of column `column` (swizzled) and emits the voxels that pass.
void voxelizeColumn(Triangle t, ivec2 column) {
    int first = t.layers.x, last = t.layers.y;
    if (t.hasPlane) {
        const vec2 low = vec2(column), high = low + 1.0;
#if SVOGI_VOXELIZE_CONSERVATIVE
        // Layer k spans [k, k + 1]: it can be touched where the plane crosses the column square.
        const float d0 = planeDepth(t, low), d1 = planeDepth(t, vec2(high.x, low.y));
        const float d2 = planeDepth(t, vec2(low.x, high.y)), d3 = planeDepth(t, high);
        const float depthLow = min(min(d0, d1), min(d2, d3)) - kDepthSlack - kTolerance;
        const float depthHigh = max(max(d0, d1), max(d2, d3)) + kDepthSlack + kTolerance;
        first = max(first, int(ceil(depthLow)) - 1);
        last = min(last, int(floor(depthHigh)));
#else
        // The inner diamond meets the plane when the centre's depth is within 1/2 of it.
        const float centre = planeDepth(t, low + 0.5);
        first = max(first, int(ceil(centre - 1.0 - kDepthSlack)));
        last = min(last, int(floor(centre + kDepthSlack)));
#endif
    }
    bool attributesReady = false;
    vec4 albedo = vec4(0.0);
    vec3 normal = vec3(0.0), emission = vec3(0.0);
    for (int k = first; k <= last; ++k) {
        const ivec3 voxel = unswizzleFromAxis(ivec3(column, k), t.axis);
        if (!ssOverlaps(t.test, voxel)) {
            continue;
        }
        if (!attributesReady) {
            vec3 w = vec3(1.0 / 3.0);
            if (t.area2 != 0.0) {
                const vec2 q = vec2(column) + 0.5;
                w.y = cross2(q - t.s[0].xy, t.s[2].xy - t.s[0].xy) / t.area2;
                w.z = cross2(t.s[1].xy - t.s[0].xy, q - t.s[0].xy) / t.area2;
                w.x = 1.0 - w.y - w.z;
                w = max(w, vec3(0.0));
                w /= w.x + w.y + w.z;
            }
            const vec3 n = w.x * t.normal[0] + w.y * t.normal[1] + w.z * t.normal[2];
            const vec2 uv = w.x * t.uv[0] + w.y * t.uv[1] + w.z * t.uv[2];
            const vec2 uv1 = w.x * vec2(t.extra[0].uv1x, t.extra[0].uv1y) +
                             w.y * vec2(t.extra[1].uv1x, t.extra[1].uv1y) +
                             w.z * vec2(t.extra[2].uv1x, t.extra[2].uv1y);
            const vec4 color =
                w.x * t.extra[0].color + w.y * t.extra[1].color + w.z * t.extra[2].color;
            const vec4 tangent =
                w.x * t.extra[0].tangent + w.y * t.extra[1].tangent + w.z * t.extra[2].tangent;
            const VoxelSurfacePoint point = VoxelSurfacePoint(n, uv, uv1, color, tangent);
            if (!voxelSurfaceAttributes(t.material, point, t.faceNormal, albedo, normal,
                                        emission)) {
                return;  // the alpha mask drops the whole column
            }
            attributesReady = true;
        }
        emitVoxelFragment(voxel, albedo, normal, emission);
    }
}

void voxelizeColumns(Triangle t, uint first, uint stride) {
    const uint width = uint(t.columnHigh.x - t.columnLow.x + 1);
    const uint count = columnCount(t);
    for (uint i = first; i < count; i += stride) {
        voxelizeColumn(t, t.columnLow + ivec2(int(i % width), int(i / width)));
    }
}

void main() {
    Triangle t;
    if (uVoxelize.pass == 0) {
        const uint i = linearInvocationIndex();
        const uint index = uVoxelize.firstTriangle + i;
        if (i >= uVoxelize.triangleCount || !loadTriangle(index, t)) {
            return;
        }
        if (columnCount(t) > uVoxelize.largeColumns) {
            const uint slot = atomicAdd(largeCount, 1u);
            if (slot < uVoxelize.largeCapacity) {
                largeTriangles[slot] = index;
                atomicMax(largeGroups[0], slot + 1u);
                return;
            }
        }
        voxelizeColumns(t, 0u, 1u);
    } else {
        if (!loadTriangle(largeTriangles[gl_WorkGroupID.x], t)) {
            return;
        }
        voxelizeColumns(t, gl_LocalInvocationID.x, gl_WorkGroupSize.x);
    }
}
