#include "core/io/gltf_attribute_types.hpp"

#include "core/io/load_gltf_accessor.hpp"

namespace svogi {

namespace {

using R = GltfAccessorReader;
constexpr uint32_t kNormalizedUnsigned = R::kUByteNormalized | R::kUShortNormalized;
constexpr uint32_t kNormalizedSigned = R::kByteNormalized | R::kShortNormalized;
constexpr uint32_t kUnsigned = R::kUByte | R::kUShort;
constexpr uint32_t kSigned = R::kByte | R::kShort;

bool isSet(std::string_view semantic, std::string_view prefix) {
    return semantic.starts_with(prefix);
}

}  // namespace

uint32_t coreComponentTypes(std::string_view semantic, GltfAttributeUse use) {
    if (isSet(semantic, "TEXCOORD_") || isSet(semantic, "COLOR_"))
        return R::kFloat | kNormalizedUnsigned |
               (use == GltfAttributeUse::MorphTarget ? kNormalizedSigned : 0u);
    return R::kFloat;  // POSITION, NORMAL, TANGENT
}

uint32_t quantizationComponentTypes(std::string_view semantic, GltfAttributeUse use) {
    uint32_t types = 0;
    if (semantic == "POSITION")
        types = use == GltfAttributeUse::Vertex
                    ? kSigned | kNormalizedSigned | kUnsigned | kNormalizedUnsigned
                    : kSigned | kNormalizedSigned;
    else if (semantic == "NORMAL" || semantic == "TANGENT")
        types = kNormalizedSigned;
    else if (isSet(semantic, "TEXCOORD_"))
        types = use == GltfAttributeUse::Vertex
                    ? kSigned | kNormalizedSigned | kUnsigned | kNormalizedUnsigned
                    : kSigned | kNormalizedSigned;
    return types & ~coreComponentTypes(semantic, use);
}

}  // namespace svogi
