#include "core/io/gltf_extensions.hpp"

#include "core/error.hpp"
#include "core/printable_text.hpp"

#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>

namespace svogi {

namespace {

// Long lists of names from the file stay readable and bounded in one line.
constexpr size_t kMaxListText = 400;

std::string listed(const std::vector<std::string>& names) {
    return printableText(fmt::format("{}", fmt::join(names, ", ")), kMaxListText);
}

bool contains(const std::vector<std::string>& names, std::string_view name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

const std::vector<std::string_view>& supportedGltfExtensions() {
    static const std::vector<std::string_view> kSupported = {
        "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_mesh_quantization",
        "KHR_texture_transform"};
    return kSupported;
}

bool isSupportedGltfExtension(std::string_view name) {
    const auto& s = supportedGltfExtensions();
    return std::find(s.begin(), s.end(), name) != s.end();
}

void refuseUnsupportedRequiredExtensions(const std::string& path, const tinygltf::Model& model) {
    std::vector<std::string> refused;
    for (const std::string& name : model.extensionsRequired)
        if (!isSupportedGltfExtension(name) && !contains(refused, name))
            refused.push_back(name);
    if (refused.empty())
        return;
    throw Error(FileLoc{path},
                fmt::format("the file requires the glTF extension{} {}, which svogi does not "
                            "support (it supports {}; docs/gltf_support.md)",
                            refused.size() == 1 ? "" : "s", listed(refused),
                            fmt::join(supportedGltfExtensions(), ", ")));
}

void warnAboutIgnoredGltfFeatures(const std::string& path, const tinygltf::Model& model) {
    std::vector<std::string> ignored;
    for (const std::string& name : model.extensionsUsed)
        if (!isSupportedGltfExtension(name) && !contains(ignored, name))
            ignored.push_back(name);
    if (!ignored.empty())
        spdlog::warn("{}: glTF extension{} ignored (optional, not supported by svogi): {}", path,
                     ignored.size() == 1 ? "" : "s", listed(ignored));

    std::vector<std::string> features;
    const auto occluded =
        std::count_if(model.materials.begin(), model.materials.end(),
                      [](const tinygltf::Material& m) { return m.occlusionTexture.index >= 0; });
    if (occluded > 0)
        features.push_back(
            fmt::format("occlusion textures ({} material{})", occluded, occluded == 1 ? "" : "s"));
    if (!model.skins.empty())
        features.push_back(fmt::format("skins ({}: meshes keep their stored vertex positions)",
                                       model.skins.size()));
    if (!model.animations.empty())
        features.push_back(fmt::format("animations ({})", model.animations.size()));
    if (!features.empty())
        spdlog::warn(
            "{}: not rendered: {}; svogi shows the static pose (node transforms and "
            "default morph weights as stored)",
            path, fmt::format("{}", fmt::join(features, ", ")));
}

bool usesMeshQuantization(const tinygltf::Model& model) {
    return contains(model.extensionsUsed, "KHR_mesh_quantization") ||
           contains(model.extensionsRequired, "KHR_mesh_quantization");
}

}  // namespace svogi
