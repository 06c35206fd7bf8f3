// glTF 2.0 through tinygltf: the default scene's node hierarchy with its transforms, triangle
// primitives (one Mesh each, in world space; strips and fans as triangles) with their vertex
// attributes and morph targets at their default weights, materials (core/io/gltf_materials.hpp),
// KHR_lights_punctual (radius from the light's extras) and perspective cameras. What is
// supported, ignored or refused: docs/gltf_support.md.

#include "core/error.hpp"
#include "core/io/gltf_attribute_types.hpp"
#include "core/io/gltf_extensions.hpp"
#include "core/io/gltf_materials.hpp"
#include "core/io/gltf_morph_targets.hpp"
#include "core/io/gltf_textures.hpp"
#include "core/io/gltf_topology.hpp"
#include "core/io/load_common.hpp"
#include "core/io/load_gltf_accessor.hpp"
#include "core/io/load_gltf_model.hpp"
#include "core/io/scene_loader.hpp"
#include "core/printable_text.hpp"
#include "core/scene/mesh_tangents.hpp"

#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <tiny_gltf.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <set>

namespace svogi {

namespace {

glm::mat4 nodeMatrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::dmat4 m;
        std::memcpy(glm::value_ptr(m), node.matrix.data(), sizeof(m));  // both column-major
        return glm::mat4(m);
    }
    glm::dvec3 t(0.0), s(1.0);
    glm::dquat r(1.0, 0.0, 0.0, 0.0);
    if (node.translation.size() == 3)
        t = glm::make_vec3(node.translation.data());
    if (node.scale.size() == 3)
        s = glm::make_vec3(node.scale.data());
    if (node.rotation.size() == 4)
        r = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const glm::dmat4 m = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(glm::normalize(r)) *
                         glm::scale(glm::dmat4(1.0), s);
    return glm::mat4(m);
}

glm::vec3 toVec3(const std::vector<double>& v, glm::vec3 fallback) {
    return v.size() >= 3 ? glm::vec3(glm::make_vec3(v.data())) : fallback;
}

glm::vec3 safeNormalize(const glm::vec3& v, const glm::vec3& fallback) {
    const float len = glm::length(v);
    return len > 0.0f && std::isfinite(len) ? v / len : fallback;
}

const tinygltf::Value* findMember(const tinygltf::Value& object, const char* key) {
    if (!object.IsObject() || !object.Has(key))
        return nullptr;
    return &object.Get(key);
}

// extras {"svogi_dynamic": true} (or a non-zero number) on a node or a mesh.
bool isMarkedDynamic(const tinygltf::Value& extras) {
    const tinygltf::Value* v = findMember(extras, "svogi_dynamic");
    if (v == nullptr)
        return false;
    if (v->IsBool())
        return v->Get<bool>();
    return v->IsNumber() && v->GetNumberAsDouble() != 0.0;
}

class GltfConverter {
  public:
    GltfConverter(const std::filesystem::path& path, const tinygltf::Model& model)
        : m_path(path),
          m_model(model),
          m_accessors(path.string(), model),
          m_textures(path, model, m_accessors, m_scene.textures),
          m_quantized(usesMeshQuantization(model)) {}
    Scene convert();

  private:
    [[noreturn]] void fail(const std::string& message) const { m_accessors.fail(message); }
    void walkNodes();
    void addNode(const tinygltf::Node& node, const glm::mat4& world);
    void addPrimitive(const tinygltf::Primitive& p, std::string name, const glm::mat4& world,
                      bool dynamic, const std::vector<float>& morphWeights);
    // A vertex attribute of `components` floats per vertex, `vertices` of them, with the
    // component types its semantic allows (and KHR_mesh_quantization's when the file uses it).
    std::vector<float> readAttribute(int accessor, const char* semantic, int components,
                                     size_t vertices, const std::string& primitive) const;
    void addLight(int index, const std::string& nodeName, const glm::mat4& world);
    void addCamera(int index, const std::string& nodeName, const glm::mat4& world);
    uint32_t defaultMaterial();
    void generateMissingTangents();

    std::filesystem::path m_path;
    const tinygltf::Model& m_model;
    GltfAccessorReader m_accessors;
    Scene m_scene;
    GltfTextureDecoder m_textures;
    bool m_quantized = false;  // KHR_mesh_quantization
    int m_defaultMaterial = -1;
    std::set<int> m_skippedModes;
    size_t m_skippedPrimitives = 0;
};

Scene GltfConverter::convert() {
    m_scene.name = m_path.stem().string();
    m_scene.source = m_path;
    refuseUnsupportedRequiredExtensions(m_path.string(), m_model);
    warnAboutIgnoredGltfFeatures(m_path.string(), m_model);
    m_scene.materials = convertGltfMaterials(m_path.string(), m_model, m_textures);
    walkNodes();
    if (m_scene.triangleCount() == 0 && m_skippedPrimitives > 0) {
        std::vector<std::string> modes;
        for (const int mode : m_skippedModes)
            modes.push_back(gltfModeName(mode));
        fail(fmt::format("scene has no triangles: its {} primitive{} {} {}, which svogi skips",
                         m_skippedPrimitives, m_skippedPrimitives == 1 ? "" : "s",
                         m_skippedPrimitives == 1 ? "is" : "are all", fmt::join(modes, " or ")));
    }
    if (m_scene.materials.empty())
        m_scene.materials.push_back(gltfDefaultMaterial());
    finishScene(m_scene);
    generateMissingTangents();
    return std::move(m_scene);
}

// After finishScene, which computes the normals a file leaves out.
void GltfConverter::generateMissingTangents() {
    size_t generated = 0;
    for (Mesh& mesh : m_scene.meshes) {
        const Material& material = m_scene.materials[mesh.material];
        if (!material.normalTexture.present() || !mesh.tangents.empty())
            continue;
        const std::vector<glm::vec2>& uvs =
            material.normalTexture.texCoord == 1 ? mesh.uvs1 : mesh.uvs;
        if (uvs.empty())
            spdlog::warn(
                "{}: mesh '{}' has a normal texture but no TEXCOORD_{}; its tangents "
                "are arbitrary",
                m_path.string(), printableText(mesh.name), material.normalTexture.texCoord);
        mesh.tangents = generateTangents(
            mesh, uvs.empty() ? std::vector<glm::vec2>(mesh.positions.size()) : uvs);
        ++generated;
    }
    if (generated > 0)
        spdlog::info(
            "{}: generated tangents for {} normal-mapped mesh{} without TANGENT "
            "(per-vertex, in the manner of MikkTSpace)",
            m_path.string(), generated, generated == 1 ? "" : "es");
}

void GltfConverter::walkNodes() {
    std::vector<int> roots;
    int sceneIndex = m_model.defaultScene;
    if (sceneIndex < 0 && !m_model.scenes.empty())
        sceneIndex = 0;
    if (sceneIndex >= static_cast<int>(m_model.scenes.size()))
        fail(fmt::format("default scene {} does not exist", sceneIndex));
    if (sceneIndex >= 0) {
        roots = m_model.scenes[static_cast<size_t>(sceneIndex)].nodes;
    } else {
        // No scenes at all: every node that is nobody's child is a root.
        std::vector<bool> isChild(m_model.nodes.size(), false);
        for (const tinygltf::Node& n : m_model.nodes)
            for (int c : n.children)
                if (c >= 0 && static_cast<size_t>(c) < isChild.size())
                    isChild[static_cast<size_t>(c)] = true;
        for (size_t i = 0; i < isChild.size(); ++i)
            if (!isChild[i])
                roots.push_back(static_cast<int>(i));
    }
    // Depth first with an explicit stack (a deep hierarchy must not overflow the call stack);
    // a node reached twice (a cycle, or a child of two parents) is visited once.
    std::vector<bool> visited(m_model.nodes.size(), false);
    std::vector<std::pair<int, glm::mat4>> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it)
        stack.emplace_back(*it, glm::mat4(1.0f));
    while (!stack.empty()) {
        const auto [index, parent] = stack.back();
        stack.pop_back();
        if (index < 0 || static_cast<size_t>(index) >= m_model.nodes.size())
            fail(fmt::format("node {} does not exist ({} nodes)", index, m_model.nodes.size()));
        if (visited[static_cast<size_t>(index)]) {
            spdlog::warn("{}: node {} is reached more than once; its second use is ignored",
                         m_path.string(), index);
            continue;
        }
        visited[static_cast<size_t>(index)] = true;
        const tinygltf::Node& node = m_model.nodes[static_cast<size_t>(index)];
        const glm::mat4 world = parent * nodeMatrix(node);
        addNode(node, world);
        for (auto c = node.children.rbegin(); c != node.children.rend(); ++c)
            stack.emplace_back(*c, world);
    }
}

void GltfConverter::addNode(const tinygltf::Node& node, const glm::mat4& world) {
    if (node.mesh >= 0) {
        if (static_cast<size_t>(node.mesh) >= m_model.meshes.size())
            fail(fmt::format("node '{}': mesh {} does not exist", printableText(node.name),
                             node.mesh));
        const tinygltf::Mesh& mesh = m_model.meshes[static_cast<size_t>(node.mesh)];
        const std::string base = mesh.name.empty() ? fmt::format("mesh{}", node.mesh) : mesh.name;
        // A dynamic object (docs/dynamic_objects.md): the node's or the mesh's extras say so.
        const bool dynamic = isMarkedDynamic(node.extras) || isMarkedDynamic(mesh.extras);
        const std::vector<float> weights = defaultMorphWeights(node, mesh);
        for (size_t p = 0; p < mesh.primitives.size(); ++p)
            addPrimitive(mesh.primitives[p],
                         mesh.primitives.size() == 1 ? base : fmt::format("{}#{}", base, p), world,
                         dynamic, weights);
    }
    if (node.camera >= 0)
        addCamera(node.camera, node.name, world);
    const auto lights = node.extensions.find("KHR_lights_punctual");
    if (lights != node.extensions.end())
        if (const tinygltf::Value* l = findMember(lights->second, "light"); l && l->IsNumber())
            addLight(l->GetNumberAsInt(), node.name, world);
}

uint32_t GltfConverter::defaultMaterial() {
    if (m_defaultMaterial < 0) {
        m_defaultMaterial = static_cast<int>(m_scene.materials.size());
        m_scene.materials.push_back(gltfDefaultMaterial());
    }
    return static_cast<uint32_t>(m_defaultMaterial);
}

std::vector<float> GltfConverter::readAttribute(int accessor, const char* semantic, int components,
                                                size_t vertices,
                                                const std::string& primitive) const {
    const uint32_t quantizedTypes = quantizationComponentTypes(semantic, GltfAttributeUse::Vertex);
    std::vector<float> values =
        m_accessors.readFloats(accessor, components,
                               coreComponentTypes(semantic, GltfAttributeUse::Vertex) |
                                   (m_quantized ? quantizedTypes : 0u),
                               semantic, m_quantized ? 0u : quantizedTypes);
    if (vertices != 0 && values.size() / static_cast<size_t>(components) != vertices)
        fail(fmt::format("primitive '{}': {} {} values for {} positions", primitive,
                         values.size() / static_cast<size_t>(components), semantic, vertices));
    return values;
}

void GltfConverter::addPrimitive(const tinygltf::Primitive& p, std::string name,
                                 const glm::mat4& world, bool dynamic,
                                 const std::vector<float>& morphWeights) {
    if (!isTriangleMode(p.mode)) {
        spdlog::warn("{}: primitive '{}' has mode {} ({}), not triangles; it is skipped",
                     m_path.string(), printableText(name), p.mode, gltfModeName(p.mode));
        m_skippedModes.insert(p.mode);
        ++m_skippedPrimitives;
        return;
    }
    const auto attribute = [&](const char* semantic) {
        const auto it = p.attributes.find(semantic);
        return it == p.attributes.end() ? -1 : it->second;
    };
    const int position = attribute("POSITION");
    if (position < 0)
        fail(fmt::format("primitive '{}' has no POSITION attribute", name));
    Mesh mesh;
    mesh.name = std::move(name);
    mesh.dynamic = dynamic;
    std::vector<float> pos = readAttribute(position, "POSITION", 3, 0, mesh.name);
    // An optional Draco extension should come with uncompressed accessors; without them the
    // positions would read as zeros and the mesh as degenerate, with no word about why.
    if (p.extensions.count("KHR_draco_mesh_compression") != 0 &&
        m_model.accessors[static_cast<size_t>(position)].bufferView < 0)
        fail(
            fmt::format("primitive '{}' is compressed with KHR_draco_mesh_compression and has "
                        "no uncompressed POSITION data; svogi does not decode Draco",
                        mesh.name));
    const size_t n = pos.size() / 3;
    const auto morph = [&](const char* semantic, size_t stride, std::vector<float>& values) {
        addMorphDisplacements(m_accessors, p, morphWeights, semantic, m_quantized, stride, values,
                              mesh.name);
    };
    morph("POSITION", 3, pos);
    warnAboutUnmorphedAttributes(m_path.string(), p, morphWeights, mesh.name);
    mesh.positions.resize(n);
    for (size_t v = 0; v < n; ++v)
        mesh.positions[v] =
            glm::vec3(world * glm::vec4(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0f));

    const glm::mat3 linear(world);
    const float det = glm::determinant(linear);
    const bool invertible = std::abs(det) > 1e-20f && std::isfinite(det);
    // Without normals the file's tangents are ignored (glTF 2.0, 3.7.2.1): svogi computes
    // normals, and tangents for them when a normal texture needs them.
    if (const int normal = attribute("NORMAL"); normal >= 0 && invertible) {
        std::vector<float> nrm = readAttribute(normal, "NORMAL", 3, n, mesh.name);
        morph("NORMAL", 3, nrm);
        const glm::mat3 normalMatrix = glm::inverseTranspose(linear);
        mesh.normals.resize(n);
        for (size_t v = 0; v < n; ++v)
            mesh.normals[v] =
                safeNormalize(normalMatrix * glm::vec3(nrm[3 * v], nrm[3 * v + 1], nrm[3 * v + 2]),
                              glm::vec3(0.0f, 1.0f, 0.0f));
        if (const int tangent = attribute("TANGENT"); tangent >= 0) {
            std::vector<float> tan = readAttribute(tangent, "TANGENT", 4, n, mesh.name);
            morph("TANGENT", 4, tan);
            // A direction: the linear part itself; a mirror flips the bitangent's side.
            const float mirror = det < 0.0f ? -1.0f : 1.0f;
            mesh.tangents.resize(n);
            for (size_t v = 0; v < n; ++v) {
                const glm::vec3 t =
                    safeNormalize(linear * glm::vec3(tan[4 * v], tan[4 * v + 1], tan[4 * v + 2]),
                                  anyPerpendicular(mesh.normals[v]));
                mesh.tangents[v] = glm::vec4(t, (tan[4 * v + 3] < 0.0f ? -1.0f : 1.0f) * mirror);
            }
        }
    }
    for (const auto& [semantic, uvs] :
         {std::pair{"TEXCOORD_0", &mesh.uvs}, std::pair{"TEXCOORD_1", &mesh.uvs1}})
        if (const int uv = attribute(semantic); uv >= 0) {
            const std::vector<float> t = readAttribute(uv, semantic, 2, n, mesh.name);
            uvs->resize(n);
            for (size_t v = 0; v < n; ++v)
                (*uvs)[v] = {t[2 * v], t[2 * v + 1]};
        }
    if (const int color = attribute("COLOR_0"); color >= 0) {
        const size_t c = m_accessors.components(color, "COLOR_0");
        if (c != 3 && c != 4)
            fail(fmt::format("accessor {} (COLOR_0): type must be VEC3 or VEC4", color));
        const std::vector<float> rgba =
            readAttribute(color, "COLOR_0", static_cast<int>(c), n, mesh.name);
        mesh.colors.resize(n);
        for (size_t v = 0; v < n; ++v)
            mesh.colors[v] = glm::vec4(rgba[c * v], rgba[c * v + 1], rgba[c * v + 2],
                                       c == 4 ? rgba[c * v + 3] : 1.0f);
    }
    std::vector<uint32_t> vertices;
    if (p.indices >= 0) {
        vertices = m_accessors.readIndices(p.indices);
    } else {
        if (n > std::numeric_limits<uint32_t>::max())
            fail(fmt::format("primitive '{}' has too many vertices", mesh.name));
        vertices.resize(n);
        for (size_t v = 0; v < n; ++v)
            vertices[v] = static_cast<uint32_t>(v);
    }
    mesh.indices = triangleListIndices(p.mode, vertices);
    // A mirroring transform turns counter-clockwise triangles clockwise (glTF 2.0, 3.7.4).
    if (det < 0.0f && mesh.indices.size() % 3 == 0)
        for (size_t t = 0; t < mesh.indices.size(); t += 3)
            std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
    if (p.material >= 0) {
        if (static_cast<size_t>(p.material) >= m_model.materials.size())
            fail(fmt::format("primitive '{}': material {} does not exist ({} materials)", mesh.name,
                             p.material, m_model.materials.size()));
        mesh.material = static_cast<uint32_t>(p.material);
    } else {
        mesh.material = defaultMaterial();
    }
    m_scene.meshes.push_back(std::move(mesh));
}

void GltfConverter::addLight(int index, const std::string& nodeName, const glm::mat4& world) {
    if (index < 0 || static_cast<size_t>(index) >= m_model.lights.size())
        fail(fmt::format("node '{}': light {} does not exist ({} lights)", nodeName, index,
                         m_model.lights.size()));
    const tinygltf::Light& g = m_model.lights[static_cast<size_t>(index)];
    Light light;
    light.name = !g.name.empty()     ? g.name
                 : !nodeName.empty() ? nodeName
                                     : fmt::format("light{}", index);
    if (g.type == "point") {
        light.type = LightType::Point;
    } else if (g.type == "spot") {
        light.type = LightType::Spot;
        light.innerConeAngle = static_cast<float>(g.spot.innerConeAngle);
        light.outerConeAngle = static_cast<float>(g.spot.outerConeAngle);
    } else if (g.type == "directional") {
        light.type = LightType::Directional;
    } else {
        spdlog::warn("{}: light '{}' has unknown type '{}'; it is skipped", m_path.string(),
                     printableText(light.name), printableText(g.type));
        return;
    }
    light.color = toVec3(g.color, glm::vec3(1.0f));
    light.intensity = static_cast<float>(g.intensity);
    light.range = static_cast<float>(g.range);
    if (const tinygltf::Value* r = findMember(g.extras, "radius"); r && r->IsNumber()) {
        light.radius = static_cast<float>(r->GetNumberAsDouble());
        if (!(light.radius >= 0.0f)) {
            spdlog::warn("{}: light '{}' has radius {}; using 0", m_path.string(),
                         printableText(light.name), light.radius);
            light.radius = 0.0f;
        }
    }
    light.position = glm::vec3(world * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    light.direction = safeNormalize(glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f),
                                    glm::vec3(0.0f, 0.0f, -1.0f));
    m_scene.lights.push_back(std::move(light));
}

void GltfConverter::addCamera(int index, const std::string& nodeName, const glm::mat4& world) {
    if (static_cast<size_t>(index) >= m_model.cameras.size())
        fail(fmt::format("node '{}': camera {} does not exist ({} cameras)", nodeName, index,
                         m_model.cameras.size()));
    const tinygltf::Camera& g = m_model.cameras[static_cast<size_t>(index)];
    Camera camera;
    camera.name = !g.name.empty()     ? g.name
                  : !nodeName.empty() ? nodeName
                                      : fmt::format("camera{}", index);
    if (g.type != "perspective") {
        spdlog::warn("{}: camera '{}' is {}, only perspective cameras are supported; skipped",
                     m_path.string(), printableText(camera.name), printableText(g.type));
        return;
    }
    camera.yfov = static_cast<float>(g.perspective.yfov);
    camera.aspectRatio = static_cast<float>(g.perspective.aspectRatio);
    camera.znear = static_cast<float>(g.perspective.znear);
    camera.zfar = static_cast<float>(g.perspective.zfar);
    const glm::mat3 linear(world);
    camera.position = glm::vec3(world * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    camera.target = camera.position + safeNormalize(linear * glm::vec3(0.0f, 0.0f, -1.0f),
                                                    glm::vec3(0.0f, 0.0f, -1.0f));
    camera.up = safeNormalize(linear * glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    m_scene.cameras.push_back(std::move(camera));
}

}  // namespace

Scene loadGltf(const std::filesystem::path& path) {
    const std::string bytes = readInputFile(path);
    const tinygltf::Model model = parseGltfModel(path, bytes);
    return GltfConverter(path, model).convert();
}

}  // namespace svogi
