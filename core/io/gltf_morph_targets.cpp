#include "core/io/gltf_morph_targets.hpp"

#include "core/io/gltf_attribute_types.hpp"
#include "core/printable_text.hpp"

#include <spdlog/spdlog.h>

#include <fmt/ranges.h>

#include <algorithm>
#include <set>

namespace svogi {

std::vector<float> defaultMorphWeights(const tinygltf::Node& node, const tinygltf::Mesh& mesh) {
    size_t targets = 0;
    for (const tinygltf::Primitive& p : mesh.primitives)
        targets = std::max(targets, p.targets.size());
    const std::vector<double>& given = !node.weights.empty() ? node.weights : mesh.weights;
    std::vector<float> weights(targets, 0.0f);
    for (size_t i = 0; i < targets && i < given.size(); ++i)
        weights[i] = static_cast<float>(given[i]);
    return weights;
}

void addMorphDisplacements(const GltfAccessorReader& reader, const tinygltf::Primitive& primitive,
                           const std::vector<float>& weights, const char* semantic, bool quantized,
                           size_t stride, std::vector<float>& values,
                           const std::string& primitiveName) {
    const size_t vertices = values.size() / stride;
    for (size_t t = 0; t < primitive.targets.size() && t < weights.size(); ++t) {
        const float w = weights[t];
        const auto it = primitive.targets[t].find(semantic);
        if (w == 0.0f || it == primitive.targets[t].end())
            continue;
        const std::string use = fmt::format("morph target {} {}", t, semantic);
        const uint32_t quantizedTypes =
            quantizationComponentTypes(semantic, GltfAttributeUse::MorphTarget);
        const std::vector<float> d =
            reader.readFloats(it->second, 3,
                              coreComponentTypes(semantic, GltfAttributeUse::MorphTarget) |
                                  (quantized ? quantizedTypes : 0u),
                              use.c_str(), quantized ? 0u : quantizedTypes);
        if (d.size() / 3 != vertices)
            reader.fail(fmt::format("primitive '{}': {} has {} elements for {} vertices",
                                    primitiveName, use, d.size() / 3, vertices));
        for (size_t v = 0; v < vertices; ++v)
            for (size_t c = 0; c < 3; ++c)
                values[v * stride + c] += w * d[3 * v + c];
    }
}

void warnAboutUnmorphedAttributes(const std::string& path, const tinygltf::Primitive& primitive,
                                  const std::vector<float>& weights,
                                  const std::string& primitiveName) {
    std::set<std::string> ignored;
    for (size_t t = 0; t < primitive.targets.size() && t < weights.size(); ++t)
        if (weights[t] != 0.0f)
            for (const auto& [semantic, accessor] : primitive.targets[t])
                if (semantic != "POSITION" && semantic != "NORMAL" && semantic != "TANGENT")
                    ignored.insert(semantic);
    if (!ignored.empty())
        spdlog::warn(
            "{}: primitive '{}': morph targets displace {}; svogi morphs POSITION, "
            "NORMAL and TANGENT only, the rest keep their base values",
            path, printableText(primitiveName),
            printableText(fmt::format("{}", fmt::join(ignored, ", "))));
}

}  // namespace svogi
