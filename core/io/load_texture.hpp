#pragma once
// Base-colour textures for the loaders: any decoded pixel layout to Texture's RGBA8, and image
// files read with OpenImageIO (the OBJ/MTL path; glTF images are decoded by tinygltf).

#include "core/scene/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace svogi {

/// RGBA8 from width * height pixels of `channels` (1 grey, 2 grey + alpha, 3 RGB, 4 RGBA)
/// components of `bitsPerChannel` 8 or 16 (native-endian uint16); missing alpha becomes 255.
/// Returns an empty vector for a layout it does not know.
std::vector<uint8_t> convertToRgba8(const uint8_t* pixels, int width, int height, int channels,
                                    int bitsPerChannel);

/// Reads an image file into an RGBA8 texture (straight alpha, row 0 at the top). Throws
/// Error naming the file when it is missing or cannot be decoded.
Texture loadTextureFile(const std::filesystem::path& path);

}  // namespace svogi
