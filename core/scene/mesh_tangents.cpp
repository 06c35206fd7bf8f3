#include "core/scene/mesh_tangents.hpp"

#include "core/error.hpp"

#include <array>
#include <cmath>

namespace svogi {

namespace {

// Normalised, or zero for a zero or non-finite vector.
glm::vec3 normalizedOrZero(const glm::vec3& v) {
    const float len = glm::length(v);
    return len > 0.0f && std::isfinite(len) ? v / len : glm::vec3(0.0f);
}

// The angle at corner `a` of the triangle (a, b, c): its weight in the vertex sum.
float cornerAngle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 u = normalizedOrZero(b - a), v = normalizedOrZero(c - a);
    return std::acos(glm::clamp(glm::dot(u, v), -1.0f, 1.0f));
}

}  // namespace

glm::vec3 anyPerpendicular(const glm::vec3& n) {
    // Cross with the axis least aligned with n: never close to parallel.
    const glm::vec3 a = glm::abs(n);
    const glm::vec3 axis = a.x <= a.y && a.x <= a.z ? glm::vec3(1, 0, 0)
                           : a.y <= a.z             ? glm::vec3(0, 1, 0)
                                                    : glm::vec3(0, 0, 1);
    const glm::vec3 t = normalizedOrZero(glm::cross(n, axis));
    return t == glm::vec3(0.0f) ? glm::vec3(1, 0, 0) : t;
}

std::vector<glm::vec4> generateTangents(const Mesh& mesh, const std::vector<glm::vec2>& uvs) {
    const size_t n = mesh.positions.size();
    SVOGI_CHECK(mesh.normals.size() == n && uvs.size() == n,
                "generateTangents: {} normals and {} uvs for {} vertices", mesh.normals.size(),
                uvs.size(), n);
    // Per vertex: the sums of the triangles' unit tangents and unit "up" directions (-v).
    std::vector<glm::vec3> tangentSum(n, glm::vec3(0.0f)), upSum(n, glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::array<uint32_t, 3> i = {mesh.indices[t], mesh.indices[t + 1],
                                           mesh.indices[t + 2]};
        const glm::vec3 p0 = mesh.positions[i[0]], p1 = mesh.positions[i[1]],
                        p2 = mesh.positions[i[2]];
        const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
        const glm::vec2 d1 = uvs[i[1]] - uvs[i[0]], d2 = uvs[i[2]] - uvs[i[0]];
        // e1 = d1.x dP/du + d1.y dP/dv and likewise e2: solve for the two derivatives.
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 0.0f) || !std::isfinite(det))
            continue;  // degenerate uv mapping: this triangle says nothing
        const glm::vec3 dPdu = normalizedOrZero((e1 * d2.y - e2 * d1.y) / det);
        const glm::vec3 dPdv = normalizedOrZero((e2 * d1.x - e1 * d2.x) / det);
        const std::array<float, 3> weight = {cornerAngle(p0, p1, p2), cornerAngle(p1, p2, p0),
                                             cornerAngle(p2, p0, p1)};
        for (size_t c = 0; c < 3; ++c) {
            tangentSum[i[c]] += weight[c] * dPdu;
            upSum[i[c]] -= weight[c] * dPdv;
        }
    }
    std::vector<glm::vec4> tangents(n);
    for (size_t v = 0; v < n; ++v) {
        const glm::vec3 nrm = mesh.normals[v];
        glm::vec3 t = normalizedOrZero(tangentSum[v] - nrm * glm::dot(nrm, tangentSum[v]));
        if (t == glm::vec3(0.0f))
            t = anyPerpendicular(nrm);
        const float w = glm::dot(glm::cross(nrm, t), upSum[v]) < 0.0f ? -1.0f : 1.0f;
        tangents[v] = glm::vec4(t, w);
    }
    return tangents;
}

}  // namespace svogi
