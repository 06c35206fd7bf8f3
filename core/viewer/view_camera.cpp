#include "core/viewer/view_camera.hpp"

#include "core/error.hpp"
#include "core/scene/camera_up.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace svogi {

namespace {

constexpr glm::vec3 kWorldUp{0.0f, 1.0f, 0.0f};
constexpr float kMaxPitchDeg = 89.0f;

float pitchOf(const glm::vec3& unitForward) {
    return glm::degrees(std::asin(std::clamp(unitForward.y, -1.0f, 1.0f)));
}

// The horizontal unit direction of `v`, or `fallback` when `v` is vertical.
glm::vec3 horizontal(const glm::vec3& v, const glm::vec3& fallback) {
    const glm::vec3 h(v.x, 0.0f, v.z);
    const float length = glm::length(h);
    return length > 1e-6f * glm::length(v) ? h / length : fallback;
}

// Where the image's top faces when a view along `unitForward` is tilted to the pole: away from
// the eye looking down, towards it looking up (the limit of +y projected on the image plane).
// `fallback` for a view that is exactly vertical or exactly horizontal.
glm::vec3 polarTop(const glm::vec3& unitForward, const glm::vec3& fallback) {
    if (unitForward.y == 0.0f)
        return fallback;
    return horizontal(unitForward.y < 0.0f ? unitForward : -unitForward, fallback);
}

glm::mat3 rotation(float degrees, const glm::vec3& axis) {
    return glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(degrees), axis));
}

}  // namespace

ViewCamera::ViewCamera(const Camera& start) {
    setStart(start);
}

void ViewCamera::reset() {
    m_camera = m_start;
    m_top = m_startTop;
}

void ViewCamera::setStart(const Camera& start) {
    m_camera = start;
    // The target gives only the direction: it is put at least as far from the eye as the eye is
    // from the origin, where the eye's float rounding cannot turn the view (the Cornell box's
    // target is 1 mm ahead of an eye 0.85 m out: turned as it is, each orbit moves the image by
    // a thousandth of a pixel).
    const glm::vec3 ahead = start.target - start.position;
    const float length = glm::length(ahead);
    if (length > 0.0f && std::isfinite(length))
        m_camera.target =
            start.position + ahead * (std::max(length, glm::length(start.position)) / length);
    // A view exactly straight up or down takes its image's top from the scene camera's own up
    // (a glTF camera has one), else -z as `svogi render --eye/--target` does.
    m_top = horizontal(start.up, kPolarViewTop);
    updateUp();
    m_start = m_camera;
    m_startTop = m_top;
}

glm::vec3 ViewCamera::forward() const {
    return glm::normalize(m_camera.target - m_camera.position);
}

void ViewCamera::updateUp() {
    const glm::vec3 f = forward();
    m_top = polarTop(f, m_top);
    m_camera.up = cameraUp(f, m_top);
}

void ViewCamera::turn(const glm::vec3& pivot, float yawDeg, float pitchDeg) {
    const glm::vec3 f = forward();
    const float before = pitchOf(f);
    const float limit = std::max(kMaxPitchDeg, std::abs(before));
    const float pitch = std::clamp(before + pitchDeg, -limit, limit) - before;
    const glm::vec3 right = glm::normalize(glm::cross(f, m_camera.up));
    // Pitch first, about the view's own horizontal right axis; then yaw about the world's +y.
    const glm::mat3 r = rotation(yawDeg, kWorldUp) * rotation(pitch, right);
    // The target's offset turns as a vector (a target 1 mm ahead keeps its precision).
    const glm::vec3 offset = r * (m_camera.target - m_camera.position);
    m_camera.position = pivot + r * (m_camera.position - pivot);
    m_camera.target = m_camera.position + offset;
    m_top = horizontal(r * m_top, m_top);
    updateUp();
}

void ViewCamera::orbit(float azimuthDeg, float elevationDeg, const glm::vec3& pivot) {
    // The eye rising about the pivot is the view pitching down about it.
    turn(pivot, azimuthDeg, -elevationDeg);
}

void ViewCamera::look(float yawDeg, float pitchDeg) {
    turn(m_camera.position, yawDeg, pitchDeg);
}

void ViewCamera::move(float right, float up, float forwardMetres) {
    const glm::vec3 f = forward();
    const glm::vec3 r = glm::normalize(glm::cross(f, m_camera.up));
    const glm::vec3 u = glm::cross(r, f);
    const glm::vec3 delta = right * r + up * u + forwardMetres * f;
    m_camera.position += delta;
    m_camera.target += delta;
}

void ViewCamera::dolly(float factor, const glm::vec3& pivot) {
    SVOGI_CHECK(factor > 0.0f && std::isfinite(factor), "dolly factor {} is not positive", factor);
    const glm::vec3 offset = m_camera.position - pivot;
    const float r = glm::length(offset);
    if (!(r > 0.0f))
        return;  // the eye is at the pivot: no line to move along
    // Not closer than the near plane (nor, once there, any closer).
    const float nearest = std::min(r, std::max(m_camera.znear, 1e-4f));
    const glm::vec3 moved = pivot + offset * (std::max(r * factor, nearest) / r);
    m_camera.target += moved - m_camera.position;
    m_camera.position = moved;
}

glm::vec3 ViewCamera::defaultPivot(const Bounds3f& sceneBounds) const {
    const glm::vec3 f = forward();
    const float diagonal = glm::length(sceneBounds.extent());
    const float least = std::max(0.05f * diagonal, 10.0f * std::max(m_camera.znear, 1e-4f));
    const float along =
        sceneBounds.isEmpty() ? least : glm::dot(sceneBounds.center() - m_camera.position, f);
    return m_camera.position + std::max(along, least) * f;
}

}  // namespace svogi
