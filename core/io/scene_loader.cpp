#include "core/io/scene_loader.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace svogi {

Scene loadScene(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw Error(FileLoc{path.string()}, "file not found");
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".gltf" || ext == ".glb")
        return loadGltf(path);
    if (ext == ".obj")
        return loadObj(path);
    if (ext == ".ply")
        return loadPly(path);
    if (ext == ".off")
        return loadOff(path);
    throw Error(FileLoc{path.string()},
                fmt::format("unknown scene file extension '{}' (expected .gltf, .glb, .obj, "
                            ".ply, .off)",
                            path.extension().string()));
}

}  // namespace svogi
