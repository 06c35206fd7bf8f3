#pragma once
// The cells of `svogi bench`: scenes x resolutions x volume kind x filtering, plus the quality
// settings (cones, aperture, step factor) varied one at a time around the defaults on a few scenes
// at one resolution, not as a full product. A cell is numbered by its place in the list, so that a
// sweep can be split across machines by an existing scheduler (`--list-cells`, `--cell K`).

#include "core/reference/brick_format.hpp"
#include "core/scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace svogi::tools {

/// One benchmark run: a scene and the render settings that matter to the figures.
struct BenchCell {
    int index = 0;                 ///< 0-based place in the matrix
    std::string scene;             ///< "cornell", "cornell_bunny", "sponza" or a file path
    int resolution = 64;           ///< voxels per side
    std::string volume;            ///< "dense" or "octree"
    bool anisotropic = true;       ///< 6-direction filtering
    std::string setting;           ///< "default", or the one varied setting ("cones=3", ...)
    int cones = 6;                 ///< diffuse cones
    float apertureDeg = 60.0f;     ///< diffuse cone aperture
    float stepFactor = 0.5f;       ///< sample spacing in texel layers
    std::string shadows = "maps";  ///< direct light's shadows: "maps" or "cones"
    /// The octree's brick format (core/reference/brick_format.hpp; the dense volume's cells
    /// keep "rgba16f", its textures' format).
    BrickFormat brickFormat = BrickFormat::Rgba16f;
    int width = 256;  ///< image size
    int height = 256;

    /// "cornell_bunny res 128 octree isotropic default", then " compact bricks" for an octree
    /// cell of a brick format other than rgba16f.
    std::string label() const;
    /// The cell's fields as written into its record.
    nlohmann::json toJson() const;
};

/// What the matrix is built from (svogi bench's options).
struct BenchMatrixOptions {
    std::vector<std::string> scenes = {"cornell", "cornell_bunny", "sponza"};
    std::vector<int> resolutions = {64, 128, 256};
    std::vector<std::string> volumes = {"dense", "octree"};
    std::vector<std::string> filterings = {"anisotropic", "isotropic"};
    /// Scenes and resolution of the one-at-a-time quality variations; empty scenes: none.
    std::vector<std::string> variationScenes = {"cornell_bunny"};
    int variationResolution = 128;
    /// The octree cells' brick formats: every octree cell once per format, the first format's
    /// in the cell's place, the others' after all of the first's.
    std::vector<std::string> brickFormats = {"rgba16f"};
    int width = 256;
    int height = 256;

    /// The options as written into every record of a sweep ("sweep": {"matrix"}): records
    /// merge only when their matrices are equal, since the matrix numbers the cells.
    nlohmann::json toJson() const;
};

/// The cells, numbered from 0. Throws svogi::Error for an unknown volume or filtering name, a
/// resolution that is not a power of two, or an empty matrix.
std::vector<BenchCell> benchMatrix(const BenchMatrixOptions& options);

/// The scene a cell names: the built-in Cornell box (with its blocks), the box with the
/// Stanford bunny (data/meshes/bunny00.off under `sourceDir`, no blocks), Sponza
/// (`sponzaPath`, under the default sun, seen from inside the atrium), or any scene file (lit
/// by the default sun when it has no light source). The bench camera is camera 0.
Scene loadBenchScene(const std::string& name, const std::string& sourceDir,
                     const std::string& sponzaPath);

}  // namespace svogi::tools
