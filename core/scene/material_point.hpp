#pragma once
// A material's attributes at one point of a triangle: rule 6 of core/reference/cpu_voxelizer.hpp on
// the CPU, shared by the CPU voxelizer and the surface attribute reference (validation/), and
// mirrored by the GPU's shaders/include/voxel_surface_attributes.glsl (voxelizers, level-0
// texture reads) and shaders/include/material.glsl (G-buffer). Textures are read with
// core/scene/texture_sampling.hpp's rule.
//
//  - base colour = baseColorFactor * COLOR_0 (white when the mesh has none) * the base-colour
//    texture (sRGB); alpha likewise (the alpha mode is the caller's);
//  - emission = Material::voxelEmission() * the emissive texture's RGB (sRGB);
//  - roughness = factor * G, metallic = factor * B of the metallic-roughness texture (linear);
//  - normal: the interpolated vertex normal renormalised (the unit face normal where it
//    vanishes); with a normal texture and Mesh::tangents, t = the interpolated tangent made
//    orthogonal to it (Gram-Schmidt), b = sign(w) cross(n, t), and the normal becomes
//    normalize(T x + B y + N z) for (x, y, z) = (2 texel - 1) * (normalScale, normalScale, 1)
//    (linear). A mesh without tangents, or a tangent parallel to the normal, keeps the
//    interpolated normal (GpuScene warns once about such meshes).

#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>

namespace svogi {

struct MaterialPoint {
    glm::dvec4 baseColor{1.0};
    glm::dvec3 normal{0.0};
    glm::dvec3 emission{0.0};
    double roughness = 1.0;
    double metallic = 0.0;
};

/// The attributes of `material` at the point with barycentric `weights` on the corners
/// `corners` of a triangle of `mesh` (which must have normals); faceNormal (any length, not 0)
/// is used where the interpolated normal vanishes.
MaterialPoint materialPoint(const Scene& scene, const Material& material, const Mesh& mesh,
                            const std::array<std::uint32_t, 3>& corners, const glm::dvec3& weights,
                            const glm::dvec3& faceNormal);

/// Whether some point of `material` is glossy (roughness < 1 or metallic > 0) after its
/// metallic-roughness texture: Material::isGlossy(), or a roughness factor above 0 with a
/// texture texel whose G is below 255 (roughness = factor * G can then fall below 1; metallic
/// = factor * B cannot rise above a factor of 0).
bool mayBeGlossy(const Scene& scene, const Material& material);

/// Whether `mesh`'s material has a normal texture that its normals follow (the mesh has
/// tangents and the texture exists).
bool usesNormalTexture(const Scene& scene, const Mesh& mesh);

}  // namespace svogi
