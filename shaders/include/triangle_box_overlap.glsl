// Triangle-box overlap by the separating-axis theorem (Akenine-Moeller 2001, "Fast 3D
// triangle-box overlap testing"): the 3 box axes, the triangle normal and the 9 cross products
// of its edges with the box axes. The CPU reference, core/reference/conservative_voxelizer.hpp, runs the
// same test in double; this one grows the box by `tolerance` (voxels) so that float round-off
// (about 1e-5 voxel at N = 64) never drops a voxel that the closed box touches: near-touching
// within the tolerance counts as touching. A zero axis (zero-area triangle, parallel edges)
// has r = 0 and projections 0, so it separates nothing: points and segments work too.

// Whether axis `u` separates the triangle (v0, v1, v2, relative to the box centre) from the box
// of half-size h.
bool separatedOnAxis(vec3 u, vec3 v0, vec3 v1, vec3 v2, float h) {
    const float p0 = dot(u, v0), p1 = dot(u, v1), p2 = dot(u, v2);
    const float r = h * (abs(u.x) + abs(u.y) + abs(u.z));
    return min(p0, min(p1, p2)) > r || max(p0, max(p1, p2)) < -r;
}

// Whether the closed box centre +- (1/2 + tolerance) meets the closed triangle (a, b, c); all
// in grid units.
bool triangleMeetsVoxel(vec3 a, vec3 b, vec3 c, vec3 centre, float tolerance) {
    const vec3 v0 = a - centre, v1 = b - centre, v2 = c - centre;
    const float h = 0.5 + tolerance;
    if (any(greaterThan(min(v0, min(v1, v2)), vec3(h))) ||
        any(lessThan(max(v0, max(v1, v2)), vec3(-h)))) {
        return false;  // the box axes
    }
    const vec3 e0 = v1 - v0, e1 = v2 - v1, e2 = v0 - v2;
    if (separatedOnAxis(cross(e0, e1), v0, v1, v2, h)) {
        return false;  // the triangle's normal
    }
    // e x x = (0, e.z, -e.y), e x y = (-e.z, 0, e.x), e x z = (e.y, -e.x, 0).
    const vec3 edges[3] = vec3[3](e0, e1, e2);
    for (int i = 0; i < 3; ++i) {
        const vec3 e = edges[i];
        if (separatedOnAxis(vec3(0.0, e.z, -e.y), v0, v1, v2, h) ||
            separatedOnAxis(vec3(-e.z, 0.0, e.x), v0, v1, v2, h) ||
            separatedOnAxis(vec3(e.y, -e.x, 0.0), v0, v1, v2, h)) {
            return false;
        }
    }
    return true;
}
