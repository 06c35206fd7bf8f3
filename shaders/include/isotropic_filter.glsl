// The isotropic filter rule (core/reference/volume_filter.hpp isotropicParent, which states why): a parent
// is what a ray along one of the 6 axis directions sees crossing it, averaged over the 6: each
// of the 12 columns of 2 children composited both ways (premultiplied "over"), the 24 averaged.
// Shared by the dense mip filter (mip_filter.comp.glsl) and the octree's node values
// (octree_node_values.comp.glsl); the summation order is the CPU reference's, and `precise`
// keeps the compiler from contracting it into other roundings, so that the results are equal
// bit for bit.

// `children` in octant order, c = x | y << 1 | z << 2.
vec4 isotropicParent(vec4 children[8]) {
    precise vec4 sum = vec4(0.0);
    for (int axis = 0; axis < 3; ++axis) {
        const int u = axis == 0 ? 1 : 0;
        const int v = axis == 2 ? 1 : 2;
        for (int dv = 0; dv < 2; ++dv)
            for (int du = 0; du < 2; ++du) {
                const int lower = (du << u) | (dv << v);
                const vec4 c0 = children[lower];
                const vec4 c1 = children[lower | (1 << axis)];
                precise vec4 term = (1.0 - c0.a) * c1;
                term = c0 + term;
                sum += term;
                term = (1.0 - c1.a) * c0;
                term = c1 + term;
                sum += term;
            }
    }
    return sum * (1.0 / 24.0);
}
