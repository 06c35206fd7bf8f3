#pragma once
// What svogi does with a glTF file's extensions and with the core features it does not render
// (internal to core/). glTF 2.0, 3.12: a loader that does not support an extension listed in
// extensionsRequired must not load the file; optional ones it ignores are reported here once.
// docs/gltf_support.md lists every feature and extension with what svogi does with it.

#include <tiny_gltf.h>

#include <string>
#include <string_view>
#include <vector>

namespace svogi {

/// The extensions svogi reads (sorted): KHR_lights_punctual, KHR_materials_emissive_strength,
/// KHR_mesh_quantization, KHR_texture_transform.
const std::vector<std::string_view>& supportedGltfExtensions();
bool isSupportedGltfExtension(std::string_view name);

/// Throws Error naming `path` and every extension in `model.extensionsRequired` that svogi
/// does not support.
void refuseUnsupportedRequiredExtensions(const std::string& path, const tinygltf::Model& model);

/// One warning listing the extensions in extensionsUsed that svogi ignores, and one listing
/// the core features the file uses that svogi does not render (occlusion textures, skins,
/// animations: the static pose is what is rendered). Nothing when there are none.
void warnAboutIgnoredGltfFeatures(const std::string& path, const tinygltf::Model& model);

/// Whether the file uses KHR_mesh_quantization (lists it in extensionsUsed).
bool usesMeshQuantization(const tinygltf::Model& model);

}  // namespace svogi
