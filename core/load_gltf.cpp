// glTF 2.0 through tinygltf: the default scene's node hierarchy with its transforms, triangle
// primitives (one Mesh each, in world space), metallic-roughness materials with base colour
// textures, KHR_materials_emissive_strength, KHR_lights_punctual (radius from the light's
// extras) and perspective cameras.

#include "core/error.hpp"
#include "core/load_common.hpp"
#include "core/load_gltf_accessor.hpp"
#include "core/load_gltf_model.hpp"
#include "core/load_texture.hpp"
#include "core/printable_text.hpp"
#include "core/scene_loader.hpp"

#include <spdlog/spdlog.h>
#include <tiny_gltf.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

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
        : m_path(path), m_model(model), m_accessors(path.string(), model) {}
    Scene convert();

  private:
    [[noreturn]] void fail(const std::string& message) const { m_accessors.fail(message); }
    void convertMaterials();
    int textureFor(int gltfTexture);
    Texture decodeTexture(int gltfTexture, int imageIndex) const;
    void walkNodes();
    void addNode(const tinygltf::Node& node, const glm::mat4& world);
    void addPrimitive(const tinygltf::Primitive& p, std::string name, const glm::mat4& world,
                      bool dynamic);
    void addLight(int index, const std::string& nodeName, const glm::mat4& world);
    void addCamera(int index, const std::string& nodeName, const glm::mat4& world);
    uint32_t defaultMaterial();

    std::filesystem::path m_path;
    const tinygltf::Model& m_model;
    GltfAccessorReader m_accessors;
    Scene m_scene;
    std::unordered_map<int, int> m_textures;  // glTF texture -> Scene::textures (-1: none)
    int m_defaultMaterial = -1;
    size_t m_skippedPrimitives = 0;
};

Scene GltfConverter::convert() {
    m_scene.name = m_path.stem().string();
    m_scene.source = m_path;
    convertMaterials();
    walkNodes();
    if (m_scene.triangleCount() == 0 && m_skippedPrimitives > 0)
        fail(
            fmt::format("scene has no triangles: its {} primitives are all points or lines or "
                        "strips, which are skipped",
                        m_skippedPrimitives));
    if (m_scene.materials.empty())
        m_scene.materials.push_back(makeDefaultMaterial());
    finishScene(m_scene);
    return std::move(m_scene);
}

void GltfConverter::convertMaterials() {
    for (size_t i = 0; i < m_model.materials.size(); ++i) {
        const tinygltf::Material& g = m_model.materials[i];
        const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
        Material m;
        m.name = g.name.empty() ? fmt::format("material{}", i) : g.name;
        if (pbr.baseColorFactor.size() == 4)
            m.baseColorFactor = glm::vec4(glm::make_vec4(pbr.baseColorFactor.data()));
        m.metallic = static_cast<float>(pbr.metallicFactor);
        m.roughness = static_cast<float>(pbr.roughnessFactor);
        if (pbr.baseColorTexture.index >= 0) {
            if (pbr.baseColorTexture.texCoord != 0)
                spdlog::warn("{}: material '{}' samples TEXCOORD_{}; svogi reads TEXCOORD_0 only",
                             m_path.string(), printableText(m.name), pbr.baseColorTexture.texCoord);
            m.baseColorTexture.texture = textureFor(pbr.baseColorTexture.index);
        }
        m.emissiveFactor = toVec3(g.emissiveFactor, glm::vec3(0.0f));
        const auto ext = g.extensions.find("KHR_materials_emissive_strength");
        if (ext != g.extensions.end())
            if (const tinygltf::Value* s = findMember(ext->second, "emissiveStrength");
                s && s->IsNumber())
                m.emissiveStrength = static_cast<float>(s->GetNumberAsDouble());
        if (g.alphaMode == "MASK") {
            m.alphaMode = AlphaMode::Mask;
        } else if (g.alphaMode == "BLEND") {
            m.alphaMode = AlphaMode::Blend;
        } else if (g.alphaMode != "OPAQUE") {
            spdlog::warn("{}: material '{}' has unknown alphaMode '{}'; using OPAQUE",
                         m_path.string(), printableText(m.name), printableText(g.alphaMode));
        }
        m.alphaCutoff = static_cast<float>(g.alphaCutoff);
        m.doubleSided = g.doubleSided;
        m_scene.materials.push_back(std::move(m));
    }
}

int GltfConverter::textureFor(int gltfTexture) {
    const auto cached = m_textures.find(gltfTexture);
    if (cached != m_textures.end())
        return cached->second;
    if (gltfTexture < 0 || static_cast<size_t>(gltfTexture) >= m_model.textures.size())
        fail(fmt::format("texture {} does not exist ({} textures)", gltfTexture,
                         m_model.textures.size()));
    const int source = m_model.textures[static_cast<size_t>(gltfTexture)].source;
    int index = -1;
    if (source < 0) {
        // Only KTX2 or WebP sources (extensions): nothing tinygltf can decode.
        spdlog::warn("{}: texture {} has no PNG or JPEG source; it is ignored", m_path.string(),
                     gltfTexture);
    } else {
        if (static_cast<size_t>(source) >= m_model.images.size())
            fail(fmt::format("texture {}: image {} does not exist", gltfTexture, source));
        index = static_cast<int>(m_scene.textures.size());
        m_scene.textures.push_back(decodeTexture(gltfTexture, source));
    }
    m_textures.emplace(gltfTexture, index);
    return index;
}

Texture GltfConverter::decodeTexture(int gltfTexture, int imageIndex) const {
    const tinygltf::Image& image = m_model.images[static_cast<size_t>(imageIndex)];
    const bool isFile = !image.uri.empty() && image.uri.rfind("data:", 0) != 0;
    const std::string label =
        isFile ? fmt::format("image {} '{}'", imageIndex, printableText(image.uri))
               : fmt::format("image {}", imageIndex);
    // tinygltf keeps an external image it could not read as a uri without data.
    if (image.image.empty())
        fail(fmt::format("texture {}: {} could not be loaded (file not found or empty)",
                         gltfTexture, label));
    tinygltf::Image decoded;
    const unsigned char* pixels = image.image.data();
    if (image.as_is) {
        std::string err, warn;
        if (image.image.size() > static_cast<size_t>(std::numeric_limits<int>::max()) ||
            !tinygltf::LoadImageData(&decoded, imageIndex, &err, &warn, 0, 0, image.image.data(),
                                     static_cast<int>(image.image.size()), nullptr))
            fail(fmt::format("texture {}: cannot decode {}: {}", gltfTexture, label,
                             err.empty() ? std::string("unknown format") : firstErrorLine(err)));
        pixels = decoded.image.data();
    } else {
        decoded.width = image.width;
        decoded.height = image.height;
        decoded.component = image.component;
        decoded.bits = image.bits;
    }
    Texture t;
    t.name = !image.name.empty() ? image.name
             : isFile            ? image.uri
                                 : fmt::format("image{}", imageIndex);
    if (isFile)
        t.source = m_path.parent_path() / image.uri;
    t.width = decoded.width;
    t.height = decoded.height;
    t.rgba8 =
        convertToRgba8(pixels, decoded.width, decoded.height, decoded.component, decoded.bits);
    if (t.rgba8.empty())
        fail(fmt::format("texture {}: {} has an unsupported layout ({}x{}, {} channels of {} bits)",
                         gltfTexture, label, decoded.width, decoded.height, decoded.component,
                         decoded.bits));
    return t;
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
        for (size_t p = 0; p < mesh.primitives.size(); ++p)
            addPrimitive(mesh.primitives[p],
                         mesh.primitives.size() == 1 ? base : fmt::format("{}#{}", base, p), world,
                         dynamic);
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
        m_scene.materials.push_back(makeDefaultMaterial());
    }
    return static_cast<uint32_t>(m_defaultMaterial);
}

void GltfConverter::addPrimitive(const tinygltf::Primitive& p, std::string name,
                                 const glm::mat4& world, bool dynamic) {
    if (p.mode != TINYGLTF_MODE_TRIANGLES) {
        spdlog::warn("{}: primitive '{}' has mode {}, not triangles (4); it is skipped",
                     m_path.string(), printableText(name), p.mode);
        ++m_skippedPrimitives;
        return;
    }
    using Components = GltfAccessorReader::Components;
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
    const std::vector<float> pos =
        m_accessors.readFloats(position, 3, Components::FloatOnly, "POSITION");
    const size_t n = pos.size() / 3;
    mesh.positions.resize(n);
    for (size_t v = 0; v < n; ++v)
        mesh.positions[v] =
            glm::vec3(world * glm::vec4(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0f));

    const glm::mat3 linear(world);
    const float det = glm::determinant(linear);
    const bool invertible = std::abs(det) > 1e-20f && std::isfinite(det);
    if (const int normal = attribute("NORMAL"); normal >= 0 && invertible) {
        const std::vector<float> nrm =
            m_accessors.readFloats(normal, 3, Components::FloatOnly, "NORMAL");
        if (nrm.size() != pos.size())
            fail(fmt::format("primitive '{}': {} normals for {} positions", mesh.name,
                             nrm.size() / 3, n));
        const glm::mat3 normalMatrix = glm::inverseTranspose(linear);
        mesh.normals.resize(n);
        for (size_t v = 0; v < n; ++v)
            mesh.normals[v] =
                safeNormalize(normalMatrix * glm::vec3(nrm[3 * v], nrm[3 * v + 1], nrm[3 * v + 2]),
                              glm::vec3(0.0f, 1.0f, 0.0f));
    }
    if (const int uv = attribute("TEXCOORD_0"); uv >= 0) {
        const std::vector<float> t =
            m_accessors.readFloats(uv, 2, Components::FloatOrNormalizedUnsigned, "TEXCOORD_0");
        if (t.size() / 2 != n)
            fail(fmt::format("primitive '{}': {} texture coordinates for {} positions", mesh.name,
                             t.size() / 2, n));
        mesh.uvs.resize(n);
        for (size_t v = 0; v < n; ++v)
            mesh.uvs[v] = {t[2 * v], t[2 * v + 1]};
    }
    if (p.indices >= 0) {
        mesh.indices = m_accessors.readIndices(p.indices);
    } else {
        if (n > std::numeric_limits<uint32_t>::max())
            fail(fmt::format("primitive '{}' has too many vertices", mesh.name));
        mesh.indices.resize(n);
        for (size_t v = 0; v < n; ++v)
            mesh.indices[v] = static_cast<uint32_t>(v);
    }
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
