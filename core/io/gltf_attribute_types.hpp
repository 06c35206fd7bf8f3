#pragma once
// Which component types each glTF vertex attribute may use (internal to core/): glTF 2.0's
// table (3.7.2.1 for attributes, 3.7.2.2 for morph targets) and the types
// KHR_mesh_quantization adds to it (the extension's own table).

#include <cstdint>
#include <string_view>

namespace svogi {

/// Where an attribute accessor is used: the primitive's own attributes or a morph target's
/// displacements.
enum class GltfAttributeUse { Vertex, MorphTarget };

/// The GltfAccessorReader::ComponentType mask that `semantic` ("POSITION", "NORMAL",
/// "TANGENT", "TEXCOORD_n", "COLOR_n") may use in core glTF 2.0.
uint32_t coreComponentTypes(std::string_view semantic, GltfAttributeUse use);
/// The types KHR_mesh_quantization allows for `semantic` beyond the core ones.
uint32_t quantizationComponentTypes(std::string_view semantic, GltfAttributeUse use);

}  // namespace svogi
