#pragma once
// glTF textures decoded into Scene::textures for the glTF loader (internal to core/): each
// glTF texture once, however many materials and uses share it; PNG and JPEG images through
// tinygltf's decoder (images arrive encoded, core/io/load_gltf_model.hpp).

#include "core/io/load_gltf_accessor.hpp"
#include "core/scene/scene.hpp"

#include <tiny_gltf.h>

#include <filesystem>
#include <unordered_map>
#include <vector>

namespace svogi {

class GltfTextureDecoder {
  public:
    /// Decoded textures are appended to `textures`; `reader` reports errors naming the file.
    GltfTextureDecoder(std::filesystem::path path, const tinygltf::Model& model,
                       const GltfAccessorReader& reader, std::vector<Texture>& textures)
        : m_path(std::move(path)), m_model(model), m_reader(reader), m_textures(textures) {}

    /// The Scene::textures index of glTF texture `gltfTexture`, decoding it on first use; -1
    /// (with a warning) for a texture without a PNG or JPEG source. Throws for a texture or
    /// image that does not exist or cannot be decoded.
    int textureFor(int gltfTexture);

  private:
    Texture decode(int gltfTexture, int imageIndex) const;

    std::filesystem::path m_path;
    const tinygltf::Model& m_model;
    const GltfAccessorReader& m_reader;
    std::vector<Texture>& m_textures;
    std::unordered_map<int, int> m_indices;  // glTF texture -> Scene::textures (-1: none)
};

}  // namespace svogi
