#pragma once
// A scene's statistics as JSON (for `svogi scene --json` and for every report) and as text.

#include "core/scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace svogi {

/// Counts (triangles, degenerate and duplicate triangles as core/scene/geometry_audit.hpp defines
/// them, vertices, meshes, materials, textures, lights, cameras), bounds, and
/// one entry per material, light and camera.
nlohmann::json describeScene(const Scene& scene);
/// The same as a human-readable block of text.
std::string formatSceneDescription(const nlohmann::json& description);

}  // namespace svogi
