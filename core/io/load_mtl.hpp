#pragma once
// The MTL half of the OBJ loader: material libraries referenced by `mtllib`.

#include "core/scene/scene.hpp"

#include <filesystem>
#include <string>
#include <unordered_map>

namespace svogi {

/// Where an OBJ's materials go: the scene, and look-ups by material name and texture file.
struct ObjMaterials {
    Scene& scene;
    std::unordered_map<std::string, uint32_t> byName;
    std::unordered_map<std::string, int> textureByPath;
};

/// Appends the materials of an MTL file (newmtl, Kd, d/Tr, Ke, Ns/Pr, Pm, map_Kd, map_d) to
/// `out`, loading each map_Kd texture once. Throws Error("path:line: ...") on parse errors
/// and when a texture file is missing.
void loadMtl(const std::filesystem::path& path, ObjMaterials& out);

}  // namespace svogi
