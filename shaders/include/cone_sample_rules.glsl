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
//
// Sides of edge-on views (directionalBlendSided, docs/cone_model.md section 8). The facing rule
// (facing_radiance.glsl) shows a surface in full to the axis views along it, because such a
// view stands for rays from either side. A cone that also crosses the surface's own axis,
// though, comes from one side, and the view across that axis tells which: a one-voxel wall lit
// on one side shows its light to the view that sees its front and none to the opposite one.
// So each edge-on view's radiance (not its opacity) is scaled, for every other axis i the cone
// crosses, by f_i = L(chosen view i) / max(L(view i), L(opposite view i)), blended in by
// c = min(1, 4 |w_i| / (|w_i| + |w_j|)): in full once the cone crosses axis i at a third of its
// travel along the view's axis j, not at all for a cone exactly along j, and continuous
// between. Only at the first kSidedLevels directional levels (texels of 2 and 4 voxels, one
// surface or one corner): in a coarser texel the two views mix many surfaces, and the rule,
// applied at every level, took the Cornell box's indirect light from 0.90 to 0.83 of the
// reference. Measured at 128^3: Sponza's indirect mean 1.24 -> 1.06 of the reference, the
// Cornell scenes within 0.5%, and the one-voxel wall's leak 11.1% -> 8.6% (64^3).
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

// Directional levels 1 .. kSidedLevels read the opposite views too (directionalBlendSided).
const int kSidedLevels = 2;

// How much of the view that crosses axis i faces the cone: its luminance over the brighter of
// it and the opposite view (1 where neither holds light).
float sideFraction(vec4 chosen, vec4 opposite) {
    const vec3 luma = vec3(0.2126, 0.7152, 0.0722);
    const float a = dot(chosen.rgb, luma);
    const float m = max(a, dot(opposite.rgb, luma));
    return m > 0.0 ? a / m : 1.0;
}

// The weight with which the crossing of axis i decides the side seen in the view along j.
float sideCrossing(float across, float along) {
    return min(1.0, 4.0 * across / max(across + along, 1e-6));
}

// directionalBlend with the edge-on views darkened by the side they are seen from: x, y, z the
// views that face the cone (as directionalBlend), ox, oy, oz the opposite ones.
vec4 directionalBlendSided(vec4 x, vec4 y, vec4 z, vec4 ox, vec4 oy, vec4 oz, vec3 direction) {
    const vec3 d = abs(direction);
    const vec3 f = vec3(sideFraction(x, ox), sideFraction(y, oy), sideFraction(z, oz));
    const float sx = mix(1.0, f.y, sideCrossing(d.y, d.x)) * mix(1.0, f.z, sideCrossing(d.z, d.x));
    const float sy = mix(1.0, f.x, sideCrossing(d.x, d.y)) * mix(1.0, f.z, sideCrossing(d.z, d.y));
    const float sz = mix(1.0, f.x, sideCrossing(d.x, d.z)) * mix(1.0, f.y, sideCrossing(d.y, d.z));
    return directionalBlend(vec4(x.rgb * sx, x.a), vec4(y.rgb * sy, y.a), vec4(z.rgb * sz, z.a),
                            direction);
}

#endif
