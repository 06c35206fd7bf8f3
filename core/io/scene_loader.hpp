#pragma once
// Scene loaders. Every loader throws svogi::Error naming the file (and line, for text
// formats) and the problem, and returns a scene that has passed Scene::validate().

#include "core/scene/scene.hpp"

#include <filesystem>

namespace svogi {

/// Loads by file extension: .gltf, .glb, .obj, .ply, .off (case-insensitive).
Scene loadScene(const std::filesystem::path& path);

/// glTF 2.0 (.gltf with external or data-URI buffers, or .glb) through tinygltf: node
/// transforms, KHR_lights_punctual (light radius from the light's extras.radius),
/// cameras, KHR_materials_emissive_strength, base colour textures, MASK alpha.
Scene loadGltf(const std::filesystem::path& path);
/// Wavefront OBJ with its MTL (Kd, Ke, Ns/Pr, map_Kd, d); polygons are fan-triangulated.
Scene loadObj(const std::filesystem::path& path);
/// PLY, ASCII or binary (little or big endian): vertex x y z [nx ny nz] [u v | s t], faces.
Scene loadPly(const std::filesystem::path& path);
/// OFF (Object File Format, as used by CGAL's data sets), ASCII.
Scene loadOff(const std::filesystem::path& path);

}  // namespace svogi
