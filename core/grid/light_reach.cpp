#include "core/grid/light_reach.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace svogi {

namespace {

// The largest and the smallest of dot(d, e) over the unit directions d within `theta` of
// `axis`: cos(max(0, phi - theta)) and -cos(max(0, pi - phi - theta)), phi = angle(axis, e).
void coneExtent(double axisComponent, double theta, double& lo, double& hi) {
    const double phi = std::acos(std::clamp(axisComponent, -1.0, 1.0));
    hi = std::cos(std::max(0.0, phi - theta));
    lo = -std::cos(std::max(0.0, std::numbers::pi - phi - theta));
}

}  // namespace

std::optional<Bounds3f> lightReachBox(const Light& light) {
    if (light.type == LightType::Directional || !(light.range > 0.0f) ||
        !std::isfinite(light.range))
        return std::nullopt;
    const glm::dvec3 apex(light.position);
    const double range = light.range;
    glm::dvec3 lo(-range), hi(range);
    if (light.type == LightType::Spot) {
        const glm::dvec3 axis = glm::normalize(glm::dvec3(light.direction));
        const double theta =
            std::clamp(static_cast<double>(light.outerConeAngle), 0.0, std::numbers::pi);
        for (int i = 0; i < 3; ++i) {
            double cosLo = 0.0, cosHi = 0.0;
            coneExtent(axis[i], theta, cosLo, cosHi);
            // The apex itself belongs to the cone: r runs from 0 to the range.
            lo[i] = range * std::min(0.0, cosLo);
            hi[i] = range * std::max(0.0, cosHi);
        }
    }
    Bounds3f box;
    box.min = glm::vec3(apex + lo);
    box.max = glm::vec3(apex + hi);
    // Rounded outwards to float, so that the box holds every point the double box holds.
    for (int i = 0; i < 3; ++i) {
        box.min[i] = std::nextafter(box.min[i], -INFINITY);
        box.max[i] = std::nextafter(box.max[i], INFINITY);
    }
    if (!std::isfinite(box.min.x + box.min.y + box.min.z + box.max.x + box.max.y + box.max.z))
        return std::nullopt;
    return box;
}

std::optional<Bounds3f> changedLightRegion(std::span<const Light> before,
                                           std::span<const Light> after) {
    if (before.size() != after.size())
        return std::nullopt;
    Bounds3f region;
    for (std::size_t i = 0; i < before.size(); ++i) {
        if (before[i] == after[i])
            continue;
        for (const Light* light : {&before[i], &after[i]}) {
            const std::optional<Bounds3f> reach = lightReachBox(*light);
            if (!reach)
                return std::nullopt;
            region.expand(*reach);
        }
    }
    return region;
}

}  // namespace svogi
