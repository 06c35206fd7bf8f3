#include "core/io/gltf_materials.hpp"

#include "core/printable_text.hpp"

#include <spdlog/spdlog.h>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <optional>

namespace svogi {

namespace {

// GL enums of glTF samplers (glTF 2.0, 5.26).
constexpr int kNearest = 9728;
constexpr int kLinear = 9729;
constexpr int kNearestMipmapNearest = 9984;
constexpr int kLinearMipmapNearest = 9985;
constexpr int kNearestMipmapLinear = 9986;
constexpr int kLinearMipmapLinear = 9987;
constexpr int kClampToEdge = 33071;
constexpr int kMirroredRepeat = 33648;
constexpr int kRepeat = 10497;

const tinygltf::Value* findMember(const tinygltf::Value& object, const char* key) {
    if (!object.IsObject() || !object.Has(key))
        return nullptr;
    return &object.Get(key);
}

// A JSON array of two numbers, or nothing.
std::optional<glm::vec2> vec2Member(const tinygltf::Value& object, const char* key) {
    const tinygltf::Value* v = findMember(object, key);
    if (v == nullptr || !v->IsArray() || v->ArrayLen() != 2 || !v->Get(0).IsNumber() ||
        !v->Get(1).IsNumber())
        return std::nullopt;
    return glm::vec2(static_cast<float>(v->Get(0).GetNumberAsDouble()),
                     static_cast<float>(v->Get(1).GetNumberAsDouble()));
}

TextureWrap wrapMode(int gl, const std::string& path, int sampler) {
    switch (gl) {
        case kRepeat:
            return TextureWrap::Repeat;
        case kClampToEdge:
            return TextureWrap::ClampToEdge;
        case kMirroredRepeat:
            return TextureWrap::MirroredRepeat;
        default:
            spdlog::warn("{}: sampler {} has unknown wrap mode {}; using REPEAT", path, sampler,
                         gl);
            return TextureWrap::Repeat;
    }
}

void applySampler(TextureRef& ref, const std::string& path, const tinygltf::Model& model,
                  int sampler) {
    if (sampler < 0)
        return;  // no sampler: repeat, linear, mipmaps (the TextureRef defaults)
    if (static_cast<size_t>(sampler) >= model.samplers.size()) {
        spdlog::warn("{}: sampler {} does not exist ({} samplers); using the default", path,
                     sampler, model.samplers.size());
        return;
    }
    const tinygltf::Sampler& s = model.samplers[static_cast<size_t>(sampler)];
    ref.wrapS = wrapMode(s.wrapS, path, sampler);
    ref.wrapT = wrapMode(s.wrapT, path, sampler);
    if (s.magFilter == kNearest)
        ref.magFilter = TextureFilter::Nearest;
    else if (s.magFilter != kLinear && s.magFilter != -1)
        spdlog::warn("{}: sampler {} has unknown magFilter {}; using LINEAR", path, sampler,
                     s.magFilter);
    switch (s.minFilter) {
        case -1:  // undefined: the TextureRef defaults
        case kLinearMipmapNearest:
        case kLinearMipmapLinear:
            break;
        case kNearest:
            ref.minFilter = TextureFilter::Nearest;
            ref.mipmaps = false;
            break;
        case kLinear:
            ref.mipmaps = false;
            break;
        case kNearestMipmapNearest:
        case kNearestMipmapLinear:
            ref.minFilter = TextureFilter::Nearest;
            break;
        default:
            spdlog::warn("{}: sampler {} has unknown minFilter {}; using LINEAR_MIPMAP_LINEAR",
                         path, sampler, s.minFilter);
    }
}

// KHR_texture_transform on a textureInfo: offset, rotation, scale and a texCoord override.
void applyTextureTransform(TextureRef& ref, const tinygltf::ExtensionMap& extensions) {
    const auto ext = extensions.find("KHR_texture_transform");
    if (ext == extensions.end())
        return;
    const tinygltf::Value& t = ext->second;
    if (const auto offset = vec2Member(t, "offset"))
        ref.offset = *offset;
    if (const auto scale = vec2Member(t, "scale"))
        ref.scale = *scale;
    if (const tinygltf::Value* r = findMember(t, "rotation"); r && r->IsNumber())
        ref.rotation = static_cast<float>(r->GetNumberAsDouble());
    if (const tinygltf::Value* c = findMember(t, "texCoord"); c && c->IsNumber())
        ref.texCoord = c->GetNumberAsInt();
}

float floatOr(double value, float fallback) {
    const auto f = static_cast<float>(value);
    return std::isfinite(f) ? f : fallback;
}

}  // namespace

TextureRef gltfTextureRef(const std::string& path, const tinygltf::Model& model,
                          GltfTextureDecoder& textures, int index, int texCoord,
                          const tinygltf::ExtensionMap& extensions, const std::string& use) {
    TextureRef ref;
    if (index < 0)
        return ref;
    ref.texCoord = texCoord;
    applyTextureTransform(ref, extensions);
    if (ref.texCoord < 0 || ref.texCoord > 1) {
        spdlog::warn(
            "{}: {} texture samples TEXCOORD_{}; svogi reads TEXCOORD_0 and TEXCOORD_1 "
            "only, so the texture is ignored",
            path, use, ref.texCoord);
        return TextureRef{};
    }
    ref.texture = textures.textureFor(index);
    if (ref.texture < 0)
        return TextureRef{};
    applySampler(ref, path, model, model.textures[static_cast<size_t>(index)].sampler);
    return ref;
}

Material gltfDefaultMaterial() {
    Material m;
    m.name = "default";
    m.metallic = 1.0f;
    m.roughness = 1.0f;
    return m;
}

std::vector<Material> convertGltfMaterials(const std::string& path, const tinygltf::Model& model,
                                           GltfTextureDecoder& textures) {
    std::vector<Material> materials;
    for (size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& g = model.materials[i];
        const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
        Material m;
        m.name = g.name.empty() ? fmt::format("material{}", i) : g.name;
        const std::string what = fmt::format("material '{}'", printableText(m.name));
        const auto ref = [&](const auto& info, const char* use) {
            return gltfTextureRef(path, model, textures, info.index, info.texCoord, info.extensions,
                                  fmt::format("{} {}", what, use));
        };
        if (pbr.baseColorFactor.size() == 4)
            m.baseColorFactor = glm::vec4(glm::make_vec4(pbr.baseColorFactor.data()));
        m.metallic = floatOr(pbr.metallicFactor, 1.0f);
        m.roughness = floatOr(pbr.roughnessFactor, 1.0f);
        m.baseColorTexture = ref(pbr.baseColorTexture, "base colour");
        m.metallicRoughnessTexture = ref(pbr.metallicRoughnessTexture, "metallic-roughness");
        m.emissiveTexture = ref(g.emissiveTexture, "emissive");
        m.normalTexture = ref(g.normalTexture, "normal");
        m.normalScale = floatOr(g.normalTexture.scale, 1.0f);
        if (g.emissiveFactor.size() >= 3)
            m.emissiveFactor = glm::vec3(glm::make_vec3(g.emissiveFactor.data()));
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
            spdlog::warn("{}: {} has unknown alphaMode '{}'; using OPAQUE", path, what,
                         printableText(g.alphaMode));
        }
        m.alphaCutoff = static_cast<float>(g.alphaCutoff);
        m.doubleSided = g.doubleSided;
        materials.push_back(std::move(m));
    }
    return materials;
}

}  // namespace svogi
