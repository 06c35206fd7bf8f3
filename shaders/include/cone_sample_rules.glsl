// The rules by which a cone sample reads a volume, shared by the dense volume
// (dense_volume_sampling.glsl) and the octree (octree_volume_sampling.glsl), so that the two
// read the same values; docs/cone_model.md explains them.
//
// Layer sampling (coneLayerCentre). Trilinear filtering along the ray spreads a wall's opacity
// over the two texel layers around it, as if it were a haze: an opaque one-voxel wall crossed
// by a march of samples with opacity correction transmits exp(-2) = 13.5% in the limit of
// small steps (the integral of -ln(1 - tent)), more with coarse ones, whatever its opacity; a
// closed room lit only by its walls' emission lost a fifth of its light through them. So along
// the axis the cone travels most (its dominant axis) a sample reads the centre of the texel
// layer it lies in, and filters only across the cone: consecutive samples in one layer then
// share its value, and their corrected opacities, s / D each, add up to the layer's own opacity
// times the path through it in layers (1 / |w_axis|).
//
// Directional blend (directionalBlend): how a cone travelling along a unit direction sees an
// anisotropic voxel from the three directional values that face it (x, y, z: premultiplied
// radiance and opacity as a ray along +-x, +-y, +-z sees the voxel).
// A ray along w crossing a cube enters through the face across axis i with probability
// |w_i| / |w|_1 (that face's share of the cube's projected area), so the three values are
// weighted by w_i = |w_i| / |w|_1. The weights blend the OPTICAL DEPTHS of the three views,
// a = 1 - prod (1 - a_i)^(w_i), not their opacities: a wall across the y axis (a_y = 1) then
// stops a ray that meets it obliquely, as a surface does, whereas the linear blend
// sum w_i a_i let a diagonal ray through two thirds of the wall at every sample (a closed room
// lit only by its own emission lost 20 to 25% of its light through its walls). The colour is
// the linear blend's (each view's radiance in proportion to its weight and opacity).
#ifndef SVOGI_CONE_SAMPLE_RULES_GLSL
#define SVOGI_CONE_SAMPLE_RULES_GLSL

// g (in units where a texel of the level is `cell` wide) moved along the direction's dominant
// axis to the centre of its texel layer.
vec3 coneLayerCentre(vec3 g, float cell, vec3 direction) {
    const vec3 d = abs(direction);
    const int axis = d.x >= d.y && d.x >= d.z ? 0 : (d.y >= d.z ? 1 : 2);
    g[axis] = (floor(g[axis] / cell) + 0.5) * cell;
    return g;
}

vec4 directionalBlend(vec4 x, vec4 y, vec4 z, vec3 direction) {
    const vec3 d = abs(direction);
    const vec3 w = d / (d.x + d.y + d.z);
    const vec4 linear = w.x * x + w.y * y + w.z * z;
    if (linear.a <= 0.0) return vec4(0.0);
    float transmittance = 1.0;
    if (w.x > 0.0) transmittance *= pow(clamp(1.0 - x.a, 0.0, 1.0), w.x);
    if (w.y > 0.0) transmittance *= pow(clamp(1.0 - y.a, 0.0, 1.0), w.y);
    if (w.z > 0.0) transmittance *= pow(clamp(1.0 - z.a, 0.0, 1.0), w.z);
    const float a = 1.0 - transmittance;
    return vec4(linear.rgb * (a / linear.a), a);
}

#endif
