#include "gpu/scene/camera_matrices.hpp"

#include "core/error.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace svogi {

CameraMatrices makeCameraMatrices(const Camera& camera, int width, int height) {
    SVOGI_CHECK(width > 0 && height > 0, "image size {}x{} is not positive", width, height);
    SVOGI_CHECK(glm::length(camera.target - camera.position) > 0.0f,
                "camera '{}' looks at its own position", camera.name);
    CameraMatrices m;
    const float aspect = camera.aspectRatio > 0.0f
                             ? camera.aspectRatio
                             : static_cast<float>(width) / static_cast<float>(height);
    m.view = glm::lookAt(camera.position, camera.target, camera.up);
    m.projection = camera.zfar > 0.0f
                       ? glm::perspective(camera.yfov, aspect, camera.znear, camera.zfar)
                       : glm::infinitePerspective(camera.yfov, aspect, camera.znear);
    m.viewProjection = m.projection * m.view;
    m.inverseViewProjection = glm::inverse(m.viewProjection);
    m.position = camera.position;
    return m;
}

}  // namespace svogi
