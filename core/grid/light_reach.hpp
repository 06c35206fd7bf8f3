#pragma once
// Where a light can put any light at all: the region outside which its irradiance is exactly 0
// (shaders/include/light_eval.glsl). A light with a range is windowed to 0 beyond it
// (KHR_lights_punctual), and a spot light is 0 outside its outer cone, so a moved light
// changes the injected radiance only inside the union of where it reached before and where it
// reaches now: the renderer re-injects and re-filters that box only (docs/stage_plan.md).
// Point and spot lights without a range, and directional lights, reach everywhere.

#include "core/scene/bounds.hpp"
#include "core/scene/scene.hpp"

#include <optional>
#include <span>

namespace svogi {

/// The box outside which `light` gives exactly zero irradiance, or nullopt when it reaches
/// everywhere. A ranged point light: its range's sphere; a ranged spot light: the spherical
/// cone of its outer angle capped by its range, whose box along axis e_i spans
/// range * [min(0, -cos(max(0, pi - phi_i - theta))), max(0, cos(max(0, phi_i - theta)))]
/// around the apex, phi_i the angle between the spot's axis and e_i, theta the outer angle.
std::optional<Bounds3f> lightReachBox(const Light& light);

/// The box in which the injected radiance of `after` can differ from that of `before`: the
/// union of the reach boxes of the lights that differ (in any field) between the two lists,
/// in both their states. An empty box when no light differs; nullopt when a changed light
/// reaches everywhere or the lists differ in length (a light was added or removed).
std::optional<Bounds3f> changedLightRegion(std::span<const Light> before,
                                           std::span<const Light> after);

}  // namespace svogi
