#pragma once
// The interactive viewer's camera (svogi view): an eye, a view direction (towards `target`) and
// the world's +y up, moved the two ways a viewer is expected to move: orbit (the camera turns
// rigidly about a pivot, a point of the scene) and fly (the eye turns in place, or moves). Angles
// in degrees, distances in metres. Pure arithmetic, so that a replayed input script gives the
// same cameras bit for bit; the pivot is the caller's (the viewer reads the surface under the
// cursor, tools/viewer/view_session.hpp; defaultPivot() is the rule without one).
//
// A scene camera's target is only a direction (a glTF camera has no target; the built-in
// Cornell box's is 1 mm ahead of its eye), so no move depends on its distance.

#include "core/scene/bounds.hpp"
#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

namespace svogi {

class ViewCamera {
  public:
    /// Starts at a scene camera (its field of view and clip planes are kept; its up vector is
    /// replaced by +y, or, looking straight up or down, by core/scene/camera_up.hpp's rule).
    explicit ViewCamera(const Camera& start);

    /// Back to the camera it started at (or was last set to).
    void reset();
    /// Jumps to another camera (a scene camera); reset() then returns here.
    void setStart(const Camera& start);
    /// Orbit: the camera (eye and view direction together) turns rigidly about `pivot`, by
    /// azimuth about +y and by elevation raising the eye (the view then pitches down by the
    /// same angle), so that the pivot stays at its point of the image. The view direction is
    /// kept within 89 degrees of the horizon (a start camera beyond that stays where it is).
    void orbit(float azimuthDeg, float elevationDeg, const glm::vec3& pivot);
    /// Fly: the view direction turns about the eye (yaw about +y, pitch up), within 89 degrees
    /// of the horizon.
    void look(float yawDeg, float pitchDeg);
    /// Fly: the eye moves by `right`, `up` and `forward` metres along the view's axes.
    void move(float right, float up, float forward);
    /// The eye moves along the line to `pivot`, to `factor` (> 0) times its distance from it,
    /// but not closer than the camera's near plane (the pivot stays at its point of the image).
    void dolly(float factor, const glm::vec3& pivot);

    /// The pivot when there is no surface under the cursor: the point of the view ray nearest
    /// the centre of `sceneBounds`, but at least 5% of the bounds' diagonal ahead of the eye
    /// (a centre beside or behind the eye would make orbit turn in place and dolly stall).
    glm::vec3 defaultPivot(const Bounds3f& sceneBounds) const;

    /// The camera to render with.
    const Camera& camera() const { return m_camera; }
    /// The unit view direction.
    glm::vec3 forward() const;

  private:
    // Turns eye and view rigidly about `pivot`: the view's pitch by `pitchDeg` (clamped), then
    // about +y by `yawDeg`.
    void turn(const glm::vec3& pivot, float yawDeg, float pitchDeg);
    void updateUp();

    Camera m_start;
    glm::vec3 m_startTop{0.0f};
    Camera m_camera;
    // The horizontal direction the image's top faces, used when the view is straight up or
    // down (core/scene/camera_up.hpp); kept in step with every turn.
    glm::vec3 m_top{0.0f};
};

}  // namespace svogi
