#pragma once
// Reading a glTF file into a tinygltf::Model for the glTF loader (internal to core/): the GLB
// container is checked before tinygltf sees it, images are kept encoded, and tinygltf's
// errors and warnings become svogi::Error and spdlog warnings naming the file.

#include <tiny_gltf.h>

#include <filesystem>
#include <string>

namespace svogi {

/// The model in `bytes` (a .gltf's JSON or a .glb, told apart by the GLB magic), with its
/// external buffers and images loaded relative to `path`. Every image's bytes are kept
/// encoded (Image::as_is); decode them with tinygltf::LoadImageData. Throws Error naming
/// `path` and the problem.
tinygltf::Model parseGltfModel(const std::filesystem::path& path, const std::string& bytes);

/// The first line of a tinygltf message, shortened: some quote a whole data: URI.
std::string firstErrorLine(const std::string& message);

}  // namespace svogi
