// The triangle/voxel overlap tests of Schwarz and Seidel 2010 ("Fast Parallel Surface and Solid
// Voxelization on GPUs", ACM TOG 29(6)), for the compute voxelizer: the triangle is set up once
// (its plane and its nine projected edge functions), and each voxel then costs one plane test and
// nine 2D edge tests, after the loop over the triangle's bounding box that the paper assumes.
// The paper evaluates n . c + d with d precomputed; here each test subtracts the vertex from the
// voxel centre first, which keeps float round-off near 1e-5 voxel at N = 256 (n . c alone is of
// order N^3).
// The sets are those core/reference/conservative_voxelizer.hpp defines and computes on the CPU in double:
//  - conservative (26-separating): every voxel whose closed box, grown by `tolerance` voxels,
//    meets the closed triangle. Plane: |n . (c - v0)| <= h |n|_1, the box's support (h = 1/2 +
//    tolerance); edges: n_ei . (c - v_i) + h (|n_ei,u| + |n_ei,w|) >= 0. With the bounding box,
//    these are the 13 separating axes of the box and the triangle (the same set as
//    triangle_box_overlap.glsl, the rasterizer's test), so this is the exact overlap;
//  - 6-separating (thin): the plane must meet the voxel's inner diamond, |n . (c - v0)| <= (1/2)
//    |n|_inf, and each edge function reaches the projected diamond, n_ei . (c - v_i) + (1/2)
//    max(|n_ei,u|, |n_ei,w|) >= 0; zero-area triangles mark nothing.
// n = (v1 - v0) x (v2 - v0) unnormalised; n_ei is edge i's 2D normal in the projection that drops
// axis d, pointing into the projected triangle (the left normal when n_d >= 0, the right one
// otherwise: an edge-on projection is a segment, and its tests ask that the voxel meet its
// line). Ties count as inside. Everything is in grid units: voxel v spans [v, v + 1].

struct SsTriangle {
    vec3 boundsLow;   // the triangle's bounding box
    vec3 boundsHigh;
    vec3 origin;      // v0
    vec3 normal;      // n
    float planeReach;   // the shape's support along n: h |n|_1 or (1/2) |n|_inf
    vec2 edgeNormal[9];  // projection d, edge i at 3 d + i
    vec2 edgeFrom[9];    // v_i projected
    float edgeReach[9];  // the shape's support along n_ei
    float boxGrowth;      // the bounding-box test's growth: tolerance (conservative), 0 (thin)
};

// The projection that drops axis d: (u, w) = ((d + 1) % 3, (d + 2) % 3), right-handed.
vec2 ssProject(vec3 p, int d) {
    return d == 0 ? p.yz : (d == 1 ? p.zx : p.xy);
}

// Sets the triangle up; `sixSeparating` selects the thin test, otherwise the conservative one
// with the box grown by `tolerance`.
SsTriangle ssSetup(vec3 v0, vec3 v1, vec3 v2, bool sixSeparating, float tolerance) {
    SsTriangle t;
    t.boundsLow = min(v0, min(v1, v2));
    t.boundsHigh = max(v0, max(v1, v2));
    const vec3 n = cross(v1 - v0, v2 - v0);
    const vec3 m = abs(n);
    const float h = 0.5 + tolerance;
    t.origin = v0;
    t.normal = n;
    t.planeReach = sixSeparating ? 0.5 * max(m.x, max(m.y, m.z)) : h * (m.x + m.y + m.z);
    t.boxGrowth = sixSeparating ? 0.0 : tolerance;
    const vec3 v[3] = vec3[3](v0, v1, v2);
    for (int d = 0; d < 3; ++d) {
        const float orientation = n[d] < 0.0 ? -1.0 : 1.0;
        for (int i = 0; i < 3; ++i) {
            const vec2 from = ssProject(v[i], d), to = ssProject(v[(i + 1) % 3], d);
            const vec2 e = to - from;
            const vec2 ne = orientation * vec2(-e.y, e.x);
            const vec2 a = abs(ne);
            const float reach = sixSeparating ? 0.5 * max(a.x, a.y) : h * (a.x + a.y);
            t.edgeNormal[3 * d + i] = ne;
            t.edgeFrom[3 * d + i] = from;
            t.edgeReach[3 * d + i] = reach;
        }
    }
    return t;
}

// Whether voxel `v` is in the triangle's set (the test ssSetup chose).
bool ssOverlaps(SsTriangle t, ivec3 v) {
    const vec3 low = vec3(v) - t.boxGrowth, high = vec3(v) + 1.0 + t.boxGrowth;
    if (any(greaterThan(t.boundsLow, high)) || any(lessThan(t.boundsHigh, low))) {
        return false;
    }
    const vec3 c = vec3(v) + 0.5;
    // Relative to the vertices, not as n . c + d: no cancellation of N^3-sized terms.
    if (abs(dot(t.normal, c - t.origin)) > t.planeReach) {
        return false;
    }
    for (int d = 0; d < 3; ++d) {
        const vec2 p = ssProject(c, d);
        for (int i = 0; i < 3; ++i) {
            const int k = 3 * d + i;
            if (dot(t.edgeNormal[k], p - t.edgeFrom[k]) + t.edgeReach[k] < 0.0) {
                return false;
            }
        }
    }
    return true;
}
