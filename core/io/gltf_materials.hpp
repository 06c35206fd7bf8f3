#pragma once
// glTF materials for the glTF loader (internal to core/): metallic-roughness factors and
// textures, emissive (with KHR_materials_emissive_strength) and normal textures, alpha mode,
// each texture's texCoord, sampler (wrap modes and filters) and KHR_texture_transform.

#include "core/io/gltf_textures.hpp"
#include "core/scene/scene.hpp"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace svogi {

/// The file's materials in order, their textures decoded through `textures`.
std::vector<Material> convertGltfMaterials(const std::string& path, const tinygltf::Model& model,
                                           GltfTextureDecoder& textures);

/// glTF's default material, for a primitive without one (glTF 2.0, 3.9.6: a material with
/// every property at its default): base colour 1, metallic 1, roughness 1, no emission.
Material gltfDefaultMaterial();

/// A textureInfo's use of glTF texture `index`: its sampler and, from `extensions`,
/// KHR_texture_transform (whose texCoord replaces `texCoord`). texCoord beyond 1 is warned
/// about and gives no texture (-1). `use` names it in warnings ("material 'm' emissive").
TextureRef gltfTextureRef(const std::string& path, const tinygltf::Model& model,
                          GltfTextureDecoder& textures, int index, int texCoord,
                          const tinygltf::ExtensionMap& extensions, const std::string& use);

}  // namespace svogi
