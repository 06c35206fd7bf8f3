// Which side of a surface voxel a ray sees (core/reference/volume_filter.hpp facingWeight, the same rule):
// a voxel's radiance is what its surface sends out of its front, so a ray travelling along unit
// `direction` sees it in full from the front and edge-on (dot(n, direction) <= 0: an axis view
// along the surface stands for rays that meet it from either side) and none from behind at 30
// degrees or more (dot >= 1/2). Its opacity does not depend on the side. Applied to
// the finest voxels when the first directional level is filtered (mip_filter_directional and
// octree_node_values): a one-voxel wall lit on one side then looks dark, not lit, from the
// other side. A voxel without a normal (n = 0, emission only) is seen in full from every side.
float facingWeight(vec3 n, vec3 direction) {
    return dot(n, n) < 0.25 ? 1.0 : clamp(1.0 - 2.0 * dot(n, direction), 0.0, 1.0);
}

// The unit vector of directional value d (0..5: +x, -x, +y, -y, +z, -z, the way a ray travels).
vec3 directionVector(int d) {
    vec3 v = vec3(0.0);
    v[d / 2] = (d % 2) == 0 ? 1.0 : -1.0;
    return v;
}
