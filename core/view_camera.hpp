#pragma once
// The interactive viewer's camera (svogi view): an eye and a target with the world's +y up,
// moved the two ways a viewer is expected to move: orbit (the eye circles the target) and fly
// (the eye turns in place, or eye and target move together). Angles in degrees, distances in
// metres. Pure arithmetic, so that a replayed input script gives the same cameras bit for bit.

#include "core/scene.hpp"

#include <glm/glm.hpp>

namespace svogi {

class ViewCamera {
  public:
    /// Starts at a scene camera (its field of view and clip planes are kept).
    explicit ViewCamera(const Camera& start);

    /// Back to the camera it started at (or was last set to).
    void reset();
    /// Jumps to another camera (a scene camera); reset() then returns here.
    void setStart(const Camera& start);
    /// Orbit: the eye turns about the target, by azimuth about +y and by elevation towards
    /// +y; the elevation stays within 89 degrees of the horizon.
    void orbit(float azimuthDeg, float elevationDeg);
    /// Fly: the view direction turns about the eye (yaw about +y, pitch up), the target
    /// keeps its distance.
    void look(float yawDeg, float pitchDeg);
    /// Fly: eye and target move by `right`, `up` and `forward` metres along the view's axes.
    void move(float right, float up, float forward);
    /// Moves the eye towards the target, to `factor` times its distance (> 0).
    void dolly(float factor);

    /// The camera to render with.
    const Camera& camera() const { return m_camera; }
    float distance() const;

  private:
    Camera m_start;
    Camera m_camera;
};

}  // namespace svogi
