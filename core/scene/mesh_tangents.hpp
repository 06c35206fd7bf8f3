#pragma once
// Per-vertex tangents for a normal-mapped mesh that has none (glTF 2.0, 3.7.2.1 asks for
// MikkTSpace-style tangents). This is per-vertex accumulation in the manner of MikkTSpace,
// not the MikkTSpace reference algorithm: each triangle's tangent (the direction in which u
// grows) and bitangent come from its positions and uv derivatives, are normalised and added
// at its three corners weighted by the corner's angle; at each vertex the sum is
// Gram-Schmidt orthogonalised against the normal. Vertices are not split where triangles'
// tangent frames disagree (MikkTSpace splits them), so a vertex shared across a uv mirror
// gets an averaged frame.

#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace svogi {

/// One tangent per vertex of `mesh` (positions, unit normals and indices) for the uv set
/// `uvs` (one per vertex: the normal texture's texCoord), in glTF's TANGENT convention: xyz
/// the unit tangent along +u, perpendicular to the normal; w the sign such that
/// w * cross(n, t) points along -v, which is up in the image (glTF's uv origin is its top-left
/// corner) and so the normal texture's +Y. A vertex whose triangles map to degenerate uvs gets
/// a unit vector perpendicular to its normal and w = +1.
std::vector<glm::vec4> generateTangents(const Mesh& mesh, const std::vector<glm::vec2>& uvs);

/// A unit vector perpendicular to the unit vector `n`.
glm::vec3 anyPerpendicular(const glm::vec3& n);

}  // namespace svogi
