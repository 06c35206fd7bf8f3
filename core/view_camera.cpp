#include "core/view_camera.hpp"

#include "core/error.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace svogi {

namespace {

constexpr glm::vec3 kUp{0.0f, 1.0f, 0.0f};
constexpr float kMaxElevationDeg = 89.0f;

// The direction at `azimuthDeg` from +z towards +x and `elevationDeg` above the xz plane.
glm::vec3 fromAngles(float azimuthDeg, float elevationDeg) {
    const float a = glm::radians(azimuthDeg), e = glm::radians(elevationDeg);
    return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

void toAngles(glm::vec3 d, float& azimuthDeg, float& elevationDeg) {
    d = glm::normalize(d);
    azimuthDeg = glm::degrees(std::atan2(d.x, d.z));
    elevationDeg = glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f)));
}

// `d` turned by the angles, its elevation kept off the poles (where azimuth is undefined).
glm::vec3 turned(glm::vec3 d, float azimuthDeg, float elevationDeg) {
    float a = 0.0f, e = 0.0f;
    toAngles(d, a, e);
    return fromAngles(a + azimuthDeg,
                      std::clamp(e + elevationDeg, -kMaxElevationDeg, kMaxElevationDeg));
}

}  // namespace

ViewCamera::ViewCamera(const Camera& start) : m_start(start), m_camera(start) {
    m_start.up = m_camera.up = kUp;
}

void ViewCamera::reset() {
    m_camera = m_start;
}

void ViewCamera::setStart(const Camera& start) {
    m_start = start;
    m_start.up = kUp;
    m_camera = m_start;
}

float ViewCamera::distance() const {
    return glm::length(m_camera.position - m_camera.target);
}

void ViewCamera::orbit(float azimuthDeg, float elevationDeg) {
    const float r = distance();
    m_camera.position =
        m_camera.target + r * turned(m_camera.position - m_camera.target, azimuthDeg, elevationDeg);
}

void ViewCamera::look(float yawDeg, float pitchDeg) {
    const float r = distance();
    // Yaw to the left is a positive turn about +y, as the azimuth of the view direction.
    m_camera.target =
        m_camera.position + r * turned(m_camera.target - m_camera.position, yawDeg, pitchDeg);
}

void ViewCamera::move(float right, float up, float forward) {
    const glm::vec3 f = glm::normalize(m_camera.target - m_camera.position);
    const glm::vec3 r = glm::normalize(glm::cross(f, kUp));
    const glm::vec3 u = glm::cross(r, f);
    const glm::vec3 delta = right * r + up * u + forward * f;
    m_camera.position += delta;
    m_camera.target += delta;
}

void ViewCamera::dolly(float factor) {
    SVOGI_CHECK(factor > 0.0f && std::isfinite(factor), "dolly factor {} is not positive", factor);
    // Not closer than a millimetre: the target must stay in front of the eye.
    const float r = std::max(distance() * factor, 1e-3f);
    m_camera.position = m_camera.target + r * glm::normalize(m_camera.position - m_camera.target);
}

}  // namespace svogi
