#pragma once
// Axis-aligned bounding box in world space (metres).

#include <glm/glm.hpp>

#include <limits>

namespace svogi {

struct Bounds3f {
    glm::vec3 min{std::numeric_limits<float>::infinity()};
    glm::vec3 max{-std::numeric_limits<float>::infinity()};

    bool isEmpty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    void expand(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void expand(const Bounds3f& b) {
        if (!b.isEmpty()) {
            expand(b.min);
            expand(b.max);
        }
    }
    glm::vec3 extent() const { return isEmpty() ? glm::vec3(0.0f) : max - min; }
    glm::vec3 center() const { return 0.5f * (min + max); }
    float maxExtent() const {
        const glm::vec3 e = extent();
        return glm::max(e.x, glm::max(e.y, e.z));
    }
};

}  // namespace svogi
