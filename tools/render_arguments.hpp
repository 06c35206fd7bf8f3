#pragma once
// The rendering options shared by svogi render and svogi view: the volume, the voxels, the
// view mode, the cones, the shadows and the memory budget, registered on a subcommand and
// turned into RenderOptions (the image size is each command's own: --size).

#include "gpu/frame/render_pipeline.hpp"

#include <string>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace svogi::tools {

struct RenderArguments {
    std::string volume = "octree";
    std::string mode = "gi";
    std::string voxelize = "thin";
    std::string voxelizer = "raster";
    std::string dynamicUpdate = "partial";
    std::string shadows = "maps";
    double memoryBudgetMiB = 0.0;
    RenderOptions options;

    /// Registers the options; `eye` (SceneArguments::addViewTo) excludes --camera.
    void addTo(CLI::App& command, CLI::Option* eye);
    /// The options with the words parsed and validated (svogi::Error naming a bad one).
    RenderOptions resolve() const;
};

}  // namespace svogi::tools
