#pragma once
// What every scene loader shares (internal to core/, not part of the public interface):
// reading an input file whole, the default material, and the last step before returning.

#include "core/scene/scene.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace svogi {

/// Why `path` cannot be read as an input file ("file not found", "is a directory, not a
/// file", "is a device, not a file", or why it could not be examined, e.g. a name too long),
/// or nothing for a regular file or a pipe. Never throws: a path an input names (mtllib,
/// map_Kd) can be anything.
std::optional<std::string> whyNotAnInputFile(const std::filesystem::path& path);

/// The file's bytes. Throws Error(FileLoc{path}, "file not found") when it does not exist,
/// and an Error naming the file when it cannot be read.
std::string readInputFile(const std::filesystem::path& path);

/// White, opaque, fully rough, named `name`: what a format without materials gets.
Material makeDefaultMaterial(const std::string& name = "default");

/// The end of every loader: drops meshes without triangles, runs Scene::validate() (so that
/// the computations after it see only valid indices), refuses a scene whose triangles are all
/// degenerate and warns about degenerate and duplicate ones (checkGeometry,
/// core/scene/geometry_audit.hpp), then computes vertex normals for the meshes that have none.
void finishScene(Scene& scene);

}  // namespace svogi
