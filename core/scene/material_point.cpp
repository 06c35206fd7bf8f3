#include "core/scene/material_point.hpp"

#include "core/scene/texture_sampling.hpp"

#include <cmath>
#include <cstddef>

namespace svogi {

namespace {

const Texture* textureOf(const Scene& scene, const TextureRef& ref) {
    return ref.texture >= 0 && static_cast<std::size_t>(ref.texture) < scene.textures.size()
               ? &scene.textures[static_cast<std::size_t>(ref.texture)]
               : nullptr;
}

}  // namespace

bool mayBeGlossy(const Scene& scene, const Material& material) {
    if (material.isGlossy())
        return true;
    const Texture* texture = textureOf(scene, material.metallicRoughnessTexture);
    if (texture == nullptr || !(material.roughness > 0.0f))
        return false;
    for (std::size_t i = 1; i < texture->rgba8.size(); i += 4)
        if (texture->rgba8[i] < 255)
            return true;
    return false;
}

bool usesNormalTexture(const Scene& scene, const Mesh& mesh) {
    return mesh.material < scene.materials.size() &&
           textureOf(scene, scene.materials[mesh.material].normalTexture) != nullptr &&
           !mesh.tangents.empty();
}

MaterialPoint materialPoint(const Scene& scene, const Material& material, const Mesh& mesh,
                            const std::array<std::uint32_t, 3>& corners, const glm::dvec3& weights,
                            const glm::dvec3& faceNormal) {
    const auto lerp2 = [&](const std::vector<glm::vec2>& values) {
        return values.empty() ? glm::dvec2(0.0)
                              : weights.x * glm::dvec2(values[corners[0]]) +
                                    weights.y * glm::dvec2(values[corners[1]]) +
                                    weights.z * glm::dvec2(values[corners[2]]);
    };
    const glm::dvec2 uv0 = lerp2(mesh.uvs), uv1 = lerp2(mesh.uvs1);
    const auto sample = [&](const TextureRef& ref, TexelEncoding encoding) {
        const Texture* texture = textureOf(scene, ref);
        return texture == nullptr
                   ? glm::dvec4(1.0)
                   : sampleTextureRef(*texture, ref, ref.texCoord == 1 ? uv1 : uv0, encoding);
    };

    MaterialPoint point;
    point.baseColor = glm::dvec4(material.baseColorFactor);
    if (!mesh.colors.empty())
        point.baseColor *= weights.x * glm::dvec4(mesh.colors[corners[0]]) +
                           weights.y * glm::dvec4(mesh.colors[corners[1]]) +
                           weights.z * glm::dvec4(mesh.colors[corners[2]]);
    point.baseColor *= sample(material.baseColorTexture, TexelEncoding::Srgb);
    point.emission = glm::max(glm::dvec3(material.voxelEmission()), glm::dvec3(0.0)) *
                     glm::dvec3(sample(material.emissiveTexture, TexelEncoding::Srgb));
    const glm::dvec4 mr = sample(material.metallicRoughnessTexture, TexelEncoding::Linear);
    point.roughness = static_cast<double>(material.roughness) * mr.g;
    point.metallic = static_cast<double>(material.metallic) * mr.b;

    glm::dvec3 n = weights.x * glm::dvec3(mesh.normals[corners[0]]) +
                   weights.y * glm::dvec3(mesh.normals[corners[1]]) +
                   weights.z * glm::dvec3(mesh.normals[corners[2]]);
    const double length = glm::length(n);
    n = length > 1e-19 ? n / length : glm::normalize(faceNormal);
    point.normal = n;
    if (usesNormalTexture(scene, mesh)) {
        const glm::dvec4 tangent = weights.x * glm::dvec4(mesh.tangents[corners[0]]) +
                                   weights.y * glm::dvec4(mesh.tangents[corners[1]]) +
                                   weights.z * glm::dvec4(mesh.tangents[corners[2]]);
        glm::dvec3 t = glm::dvec3(tangent) - n * glm::dot(n, glm::dvec3(tangent));
        const double tangentLength = glm::length(t);
        if (tangentLength > 1e-12) {
            t /= tangentLength;
            const glm::dvec3 b = (tangent.w < 0.0 ? -1.0 : 1.0) * glm::cross(n, t);
            const double scale = static_cast<double>(material.normalScale);
            const glm::dvec3 texel =
                (2.0 * glm::dvec3(sample(material.normalTexture, TexelEncoding::Linear)) - 1.0) *
                glm::dvec3(scale, scale, 1.0);
            const glm::dvec3 mapped = texel.x * t + texel.y * b + texel.z * n;
            const double mappedLength = glm::length(mapped);
            if (mappedLength > 1e-12)
                point.normal = mapped / mappedLength;
        }
    }
    return point;
}

}  // namespace svogi
