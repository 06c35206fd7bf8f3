#include "core/scene/scene.hpp"

#include "core/error.hpp"
#include "core/scene/position_precision.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace svogi {

const char* toString(AlphaMode mode) {
    switch (mode) {
        case AlphaMode::Opaque:
            return "OPAQUE";
        case AlphaMode::Mask:
            return "MASK";
        case AlphaMode::Blend:
            return "BLEND";
    }
    return "?";
}

const char* toString(LightType type) {
    switch (type) {
        case LightType::Point:
            return "point";
        case LightType::Directional:
            return "directional";
        case LightType::Spot:
            return "spot";
    }
    return "?";
}

Bounds3f Mesh::bounds() const {
    Bounds3f b;
    for (const glm::vec3& p : positions)
        b.expand(p);
    return b;
}

size_t Scene::triangleCount() const {
    size_t n = 0;
    for (const Mesh& m : meshes)
        n += m.triangleCount();
    return n;
}

size_t Scene::vertexCount() const {
    size_t n = 0;
    for (const Mesh& m : meshes)
        n += m.positions.size();
    return n;
}

Bounds3f Scene::bounds() const {
    Bounds3f b;
    for (const Mesh& m : meshes)
        b.expand(m.bounds());
    return b;
}

void Scene::validate() const {
    const FileLoc loc{source.empty() ? name : source.string()};
    if (triangleCount() == 0)
        throw Error(loc, "scene has no triangles");
    for (size_t mi = 0; mi < meshes.size(); ++mi) {
        const Mesh& m = meshes[mi];
        const std::string what = fmt::format("mesh {} '{}'", mi, m.name);
        if (m.indices.size() % 3 != 0)
            throw Error(loc, fmt::format("{}: index count {} is not a multiple of 3", what,
                                         m.indices.size()));
        for (size_t v = 0; v < m.positions.size(); ++v) {
            const glm::vec3& p = m.positions[v];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                throw Error(loc, fmt::format("{}: vertex {} has a non-finite position ({}, {}, {})",
                                             what, v, p.x, p.y, p.z));
        }
        for (size_t i = 0; i < m.indices.size(); ++i)
            if (m.indices[i] >= m.positions.size())
                throw Error(loc, fmt::format("{}: index {} = {} is out of range ({} vertices)",
                                             what, i, m.indices[i], m.positions.size()));
        if (!m.normals.empty() && m.normals.size() != m.positions.size())
            throw Error(loc, fmt::format("{}: {} normals for {} vertices", what, m.normals.size(),
                                         m.positions.size()));
        const auto checkCount = [&](size_t count, const char* attribute) {
            if (count != 0 && count != m.positions.size())
                throw Error(loc, fmt::format("{}: {} {} for {} vertices", what, count, attribute,
                                             m.positions.size()));
        };
        checkCount(m.uvs.size(), "uvs");
        checkCount(m.uvs1.size(), "second-set uvs");
        checkCount(m.colors.size(), "vertex colours");
        checkCount(m.tangents.size(), "tangents");
        if (m.material >= materials.size())
            throw Error(loc, fmt::format("{}: material {} does not exist ({} materials)", what,
                                         m.material, materials.size()));
    }
    // After the positions are known finite: a size float32 cannot work with fails here, before
    // any GPU work, rather than as a black image or a camera error.
    if (const auto why = whyOutsideFloatRange(bounds()))
        throw Error(loc, *why);
    // A non-finite attribute is bad input like a non-finite position: an infinite texture
    // coordinate crashed the CPU reference's texel lookup, and on the GPU it is an undefined
    // read, a silently wrong image. After the range check, since normals a loader computed
    // from coordinates too large would be the symptom, not the cause.
    for (size_t mi = 0; mi < meshes.size(); ++mi) {
        const Mesh& m = meshes[mi];
        const auto checkFinite = [&](const auto& values, const char* attribute) {
            for (size_t v = 0; v < values.size(); ++v)
                for (int c = 0; c < values[v].length(); ++c)
                    if (!std::isfinite(values[v][c]))
                        throw Error(loc, fmt::format("mesh {} '{}': vertex {} has a non-finite {} "
                                                     "({})",
                                                     mi, m.name, v, attribute, values[v][c]));
        };
        checkFinite(m.normals, "normal");
        checkFinite(m.uvs, "texture coordinate");
        checkFinite(m.uvs1, "second-set texture coordinate");
        checkFinite(m.colors, "vertex colour");
        checkFinite(m.tangents, "tangent");
    }
    for (const Material& mat : materials)
        for (const auto& [ref, use] :
             {std::pair{&mat.baseColorTexture, "base colour"},
              std::pair{&mat.emissiveTexture, "emissive"},
              std::pair{&mat.metallicRoughnessTexture, "metallic-roughness"},
              std::pair{&mat.normalTexture, "normal"}}) {
            if (ref->texture >= static_cast<int>(textures.size()))
                throw Error(loc, fmt::format("material '{}': {} texture {} does not exist",
                                             mat.name, use, ref->texture));
            if (ref->texCoord != 0 && ref->texCoord != 1)
                throw Error(loc, fmt::format("material '{}': {} texture reads texCoord {} (0 "
                                             "and 1 are supported)",
                                             mat.name, use, ref->texCoord));
        }
}

bool TextureRef::hasTransform() const {
    return offset != glm::vec2(0.0f) || rotation != 0.0f || scale != glm::vec2(1.0f);
}

glm::vec2 TextureRef::transformUv(glm::vec2 uv) const {
    // KHR_texture_transform: translation * rotation * scale. The rotation is the one glTF
    // viewers apply and the TextureTransformTest sample model checks (its green marker):
    // u' = c u + s v, v' = -s u + c v, counter-clockwise in the image, whose v axis points
    // down. The extension's README writes the transpose in its GLSL, which turns the other
    // way (its red marker); KhronosGroup/glTF issue 1563 records the discrepancy.
    const glm::vec2 scaled = uv * scale;
    const float c = std::cos(rotation), s = std::sin(rotation);
    return glm::vec2(c * scaled.x + s * scaled.y, -s * scaled.x + c * scaled.y) + offset;
}

Camera selectCamera(const Scene& scene, int index) {
    if (scene.cameras.empty() && index == 0) {
        spdlog::info("scene '{}' has no camera: using a default camera framing its bounds",
                     scene.name);
        return makeDefaultCamera(scene.bounds());
    }
    SVOGI_CHECK(index >= 0 && index < static_cast<int>(scene.cameras.size()),
                "camera {} does not exist: scene '{}' has {} camera(s)", index, scene.name,
                scene.cameras.size());
    return scene.cameras[static_cast<std::size_t>(index)];
}

Camera makeDefaultCamera(const Bounds3f& bounds) {
    Camera c;
    c.name = "default";
    const glm::vec3 centre = bounds.center();
    // Relative floors only: a scene 1e-4 m across is framed as one 1 m across (an absolute
    // floor of 1 mm framed it at a seventh of the image). A scene that is one point gets 1 mm.
    const float size = 0.5f * glm::length(bounds.extent());
    const float radius = size > 0.0f ? size : 1e-3f;
    c.yfov = 0.6981317f;  // 40 degrees
    // The bounding sphere's outline, a circle about the image centre, spans kFramedFraction of
    // the half-frame: a margin on every side, since the bounds' corners lie on the sphere (it
    // was tangent to the frame, and a tall object's top and bottom touched it). The camera
    // does not know the image's aspect ratio (0: the image's, core/scene/scene.hpp), so the circle
    // is fitted to the smaller field of view of a square image, the vertical one: an image
    // wider than tall keeps the margin in both directions, one taller than wide (aspect below
    // kFramedFraction) may crop the sides. The outline's half-angle is alpha, with
    // tan(alpha) = kFramedFraction tan(yfov / 2), at the distance radius / sin(alpha).
    constexpr float kFramedFraction = 0.85f;
    const float alpha = std::atan(kFramedFraction * std::tan(0.5f * c.yfov));
    const float distance = radius / std::sin(alpha);
    const glm::vec3 dir = glm::normalize(glm::vec3(0.0f, 0.25f, 1.0f));
    c.position = centre + dir * distance;
    c.target = centre;
    c.znear = 0.01f * radius;
    return c;
}

void computeVertexNormals(Mesh& mesh) {
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        // The cross product's length is twice the area: area weighting for free.
        const glm::vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a],
                                       mesh.positions[c] - mesh.positions[a]);
        mesh.normals[a] += n;
        mesh.normals[b] += n;
        mesh.normals[c] += n;
    }
    for (glm::vec3& n : mesh.normals) {
        const float len = glm::length(n);
        n = len > 0.0f ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
    }
}

}  // namespace svogi
