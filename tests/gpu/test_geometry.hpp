#pragma once
// Small scenes' geometry for the GPU tests: quads and closed boxes added to a Scene.

#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>

namespace svogi::test {

// A quad with corners a, b, c, d (counter-clockwise seen from where `normal` points).
inline void addQuad(Scene& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 normal,
                    uint32_t material) {
    Mesh m;
    m.name = "quad" + std::to_string(s.meshes.size());
    m.positions = {a, b, c, d};
    m.normals.assign(4, normal);
    m.indices = {0, 1, 2, 0, 2, 3};
    m.material = material;
    s.meshes.push_back(m);
}

// A closed axis-aligned box, outward normals.
inline void addBox(Scene& s, glm::vec3 lo, glm::vec3 hi, uint32_t material) {
    const glm::vec3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                            {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                            {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
    addQuad(s, c[4], c[5], c[6], c[7], {0, 0, 1}, material);
    addQuad(s, c[1], c[0], c[3], c[2], {0, 0, -1}, material);
    addQuad(s, c[5], c[1], c[2], c[6], {1, 0, 0}, material);
    addQuad(s, c[0], c[4], c[7], c[3], {-1, 0, 0}, material);
    addQuad(s, c[7], c[6], c[2], c[3], {0, 1, 0}, material);
    addQuad(s, c[0], c[1], c[5], c[4], {0, -1, 0}, material);
}

}  // namespace svogi::test
