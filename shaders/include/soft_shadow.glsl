// Direct-light visibility for the camera view from the shadow maps (cone_trace.comp.glsl,
// docs/cone_model.md "Direct light"): percentage-closer soft shadows (Fernando 2005) for a
// sphere light of radius R, hard shadows with the hardware's 2x2 filtering for a point or
// directional light. Needs shadow_lookup.glsl with SVOGI_SHADOW_DEPTH_SAMPLERS.
//
// Every tap is a point of the receiver's tangent plane: a disc across the light's direction
// around the lookup point q, each of its points moved along its ray from the light onto the
// plane. So a tap's own depth is the receiver's there (no self-shadowing of a tilted receiver
// by its own slope), and the disc is stretched on the receiver as a penumbra is.
//   1. Blocker search: kBlockerTaps taps within 2 R of q (the centre first, then radii growing
//      linearly). A caster nearer the light than the tap (by the tap's distance from q, for
//      curved receivers: kCurvatureSlack) is a blocker (none: fully lit). The mean blocker
//      distance d_b is taken over the blockers inside the cone from q to the light's sphere
//      (insideLightCone), the only ones that can hide any of the light, when there are any,
//      else over all. The cone leaves out the receiver's own surface: counted, the bumps of a
//      curved receiver pulled d_b towards the receiver and made the penumbra a few texels wide,
//      which left dark patches with the shapes of the facets on the lit back of the bunny
//      (issue 26).
//   2. Penumbra: a blocker edge at d_b shadows a receiver at d_r over a width w = R (d_r - d_b)
//      / d_b on either side of its hard shadow (the light's disc seen through the edge), so the
//      percentage-closer filter averages kFilterTaps comparisons over a disc of radius
//      max(w, one shadow texel). For parallel planes that average is the visible fraction of
//      the light's disc. The comparisons are made on the stored depths (castsShadow), so that
//      casters inside the light's sphere are left out in both steps.
// q = p + n * normalOffsetTexels shadow texels, and each comparison has the injection's bias
// (constant plus slope-scaled, in shadow texels at the tap).

// The offset and the bias: uCone's shadow members (shared/cone_trace_params.h, included first).

const int kBlockerTaps = 16;
// A curved receiver leaves its tangent plane, on which the taps lie: a caster counts only when it
// lies nearer the light than the tap by kCurvatureSlack times the tap's distance r from q. A
// surface of curvature radius about r lies up to r / 2 from the plane; the crests of a wavy
// floor (slopes of 46 degrees) rise up to 0.67 r above a trough's plane, and with a slack of 0.5
// they darkened the troughs across the filter's disc, which is as wide as the penumbra
// (tests/gpu/curved_receiver_shadow_test.cpp: mean error 0.074 with 0.5, 0.031 with 1). A caster
// less than 45 degrees above the plane seen from q hides a light above it only when the light
// is that low. The cone test of the blocker search (insideLightCone) would be exact here too, but
// the map sees only a caster's side towards the light and not how thick it is: with it the floor
// beside the bunny lost most of its umbra.
const float kCurvatureSlack = 1.0;
const int kFilterTaps = 32;

// Point i of count on the unit disc, evenly spread (Vogel's golden-angle spiral).
vec2 vogelDisc(int i, int count) {
    const float r = sqrt((float(i) + 0.5) / float(count));
    const float theta = float(i) * 2.39996323;
    return r * vec2(cos(theta), sin(theta));
}

// Whether the caster the map stores (at `stored` metres from the light) shadows a receiver at
// `receiver` metres: it must lie nearer the light than the receiver, by more than the bias, and
// outside the light's sphere. Geometry inside the sphere (the ceiling around a light set into
// it, as the Cornell box's) cannot hide the light's emission from anything.
bool castsShadow(float stored, float receiver, float bias, float radius) {
    return stored < receiver - bias && stored > radius;
}

// Whether a caster `stored` metres from the light's centre, on the map's ray through a tap
// `offset` metres across the light's direction from q (qDistance metres from the centre), lies
// inside the cone from q to the light's sphere of radius R, the only place where it can hide
// any of the light from q. The cone is R (d_q - d) / d_q wide at distance d from the centre, and
// the caster lies offset d / d_q off its axis, so it must lie nearer than R d_q / (R + offset).
// The receiver's own surface a few centimetres from q lies far outside that cone.
bool insideLightCone(float stored, float qDistance, float offset, float radius, float bias) {
    return stored < radius * qDistance / (radius + offset) - bias;
}

// Point i of count on the unit disc for the blocker search: the first at the centre (the hard
// shadow's own test), the others at radii growing linearly, so that the small offsets, the only
// ones where a caster near the receiver lies inside the light's cone, are sampled densely
// (with the filter's even spread the blocker search missed the ear above the bunny's back).
vec2 blockerSearchDisc(int i, int count) {
    const float r = float(i) / float(count - 1);
    const float theta = float(i) * 2.39996323;
    return r * vec2(cos(theta), sin(theta));
}

// The point q + offset (offset across the light's direction) moved along its ray from the
// light onto the plane through q with normal n.
vec3 tapOnReceiverPlane(GpuLight light, vec3 q, vec3 n, vec3 toLight, vec3 offset) {
    const vec3 x = q + offset;
    if (light.lightType == SVOGI_LIGHT_DIRECTIONAL)
        return x - (dot(offset, n) / max(dot(toLight, n), 1e-3)) * toLight;
    const vec3 c = light.positionRadius.xyz;
    const float denominator = dot(x - c, n);
    const float s = denominator != 0.0 ? dot(q - c, n) / denominator : -1.0;
    return s > 0.0 ? c + s * (x - c) : x;
}

// Visibility in [0, 1] of `light` from the surface point p with unit normal n; toLight and
// lightDistance as lightIncidentRadiance gives them.
float shadowMapVisibility(GpuLight light, vec3 p, vec3 n, vec3 toLight, float lightDistance) {
    if (light.cubeShadow < 0 && light.planarShadowLayer < 0) return 1.0;
    const bool directional = light.lightType == SVOGI_LIGHT_DIRECTIONAL;
    const float cosTheta = max(dot(n, toLight), 1e-4);
    const float d = directional ? 0.0 : lightDistance;
    const float texel = shadowTexelSize(light, d);
    const vec3 q = p + n * (uCone.shadowNormalOffsetTexels * texel);
    const float bias = shadowBias(light, d, cosTheta, uCone.shadowConstantBiasTexels,
                                  uCone.shadowSlopeBiasTexels, uCone.shadowMaxSlope);
    const float radius = directional ? 0.0 : light.positionRadius.w;
    if (radius <= 0.0) return shadowMapCompare(light, q, bias);
    vec3 t, b;
    basis(toLight, t, b);
    const float qDistance = distance(q, light.positionRadius.xyz);
    float blockerSum = 0.0, coneBlockerSum = 0.0;
    int blockers = 0, coneBlockers = 0;
    for (int i = 0; i < kBlockerTaps; ++i) {
        const vec2 o = 2.0 * radius * blockerSearchDisc(i, kBlockerTaps);
        const vec3 x = tapOnReceiverPlane(light, q, n, toLight, o.x * t + o.y * b);
        float stored, receiver;
        if (shadowMapDepths(light, x, stored, receiver) &&
            castsShadow(stored, receiver, bias + kCurvatureSlack * distance(x, q), radius)) {
            blockerSum += stored;
            ++blockers;
            if (insideLightCone(stored, qDistance, length(o), radius, bias)) {
                coneBlockerSum += stored;
                ++coneBlockers;
            }
        }
    }
    if (blockers == 0) return 1.0;
    const float blocker =
        coneBlockers > 0 ? coneBlockerSum / float(coneBlockers) : blockerSum / float(blockers);
    const float receiver = distance(q, light.positionRadius.xyz);
    const float penumbra = max(radius * max(receiver - blocker, 0.0) / blocker, texel);
    float lit = 0.0;
    for (int i = 0; i < kFilterTaps; ++i) {
        const vec2 o = penumbra * vogelDisc(i, kFilterTaps);
        const vec3 x = tapOnReceiverPlane(light, q, n, toLight, o.x * t + o.y * b);
        float stored, receiver;
        if (!shadowMapDepths(light, x, stored, receiver) ||
            !castsShadow(stored, receiver, bias + kCurvatureSlack * distance(x, q), radius))
            lit += 1.0;
    }
    return lit / float(kFilterTaps);
}
