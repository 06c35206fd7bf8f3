#include "core/scene/camera_up.hpp"

#include <cmath>

namespace svogi {

glm::vec3 cameraUp(const glm::vec3& forward, const glm::vec3& polarTop) {
    const float length = glm::length(forward);
    if (length > 0.0f && std::abs(forward.y) > kPolarViewCos * length)
        return polarTop;
    return {0.0f, 1.0f, 0.0f};
}

}  // namespace svogi
