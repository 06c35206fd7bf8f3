#pragma once
// View and projection matrices of a svogi::Camera for an image size (OpenGL clip space).

#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

namespace svogi {

struct CameraMatrices {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 viewProjection{1.0f};
    glm::mat4 inverseViewProjection{1.0f};
    glm::vec3 position{0.0f};
};

/// Perspective matrices; the camera's aspect ratio when set, else width / height; an
/// infinite far plane when zfar is 0.
CameraMatrices makeCameraMatrices(const Camera& camera, int width, int height);

}  // namespace svogi
