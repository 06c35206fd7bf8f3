#pragma once
// The up vector a camera renders with, for `svogi render --eye/--target` and the viewer's camera
// (core/viewer/view_camera.hpp) alike: world +y, except when the view is within about 2.6 degrees
// of straight up or down, where +y is too close to the view direction to orient the image (lookAt's
// cross product of the two vanishes: NaN, or a basis that spins with the last bits).

#include <glm/glm.hpp>

namespace svogi {

/// |forward.y| above this is a view straight up or down.
inline constexpr float kPolarViewCos = 0.999f;
/// The image's top in a polar view when nothing says otherwise: -z, the view of an eye on the
/// +z side leaned over the pole.
inline constexpr glm::vec3 kPolarViewTop{0.0f, 0.0f, -1.0f};

/// +y, or `polarTop` (a horizontal unit vector, the direction the image's top faces) when
/// |forward.y| > kPolarViewCos. `forward` need not be unit length.
glm::vec3 cameraUp(const glm::vec3& forward, const glm::vec3& polarTop = kPolarViewTop);

}  // namespace svogi
