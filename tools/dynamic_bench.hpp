#pragma once
// svogi bench --dynamic (bench/README.md "Step 10: dynamic objects"): what a moving dynamic
// object costs per frame when only it is re-voxelized (--dynamic-update partial) against a full
// re-voxelization and rebuild (full), through both volumes in the same run. Each row moves the
// scene's dynamic meshes along a path, one point per frame after a first frame that builds
// everything, and gives the mean per moved frame of the voxel stages, the light stages and the
// whole frame (wall clock, glFinish around each frame and stage), the GPU memory after the
// frames, and how far the last partial frame is from the last full one (the same scene).

#include <functional>
#include <string>
#include <vector>

namespace svogi::tools {

struct DynamicBenchOptions {
    std::vector<std::string> scenes = {"cornell", "sponza"};
    std::vector<int> resolutions = {64, 128};
    int imageSize = 128;  ///< square images
    int frames = 4;       ///< moved frames per row, after the first
    std::string sponzaPath;
};

struct DynamicBenchRow {
    std::string scene, volume, update;
    std::string dynamicMeshes;  ///< what moves
    int resolution = 0;
    std::size_t triangles = 0, dynamicTriangles = 0;
    double voxelMs = 0.0;  ///< voxelize (+ resolve) or fragments and the octree's static stages
    double lightMs = 0.0;  ///< shadow maps, injection, filter
    double frameMs = 0.0;
    double mib = 0.0;
    double keptMiB = 0.0;  ///< the static part kept for the partial update
    /// Mean absolute difference of the last frame from the last full-update frame, relative to
    /// its mean (0 for the full rows themselves).
    double differenceFromFull = 0.0;
    std::string voxelization;  ///< what the last frame's voxel stage did
};

/// Runs the rows on the current GL context; `progress` gets each as it is done.
std::vector<DynamicBenchRow> runDynamicBench(
    const DynamicBenchOptions& options,
    const std::function<void(const DynamicBenchRow&)>& progress);

std::string dynamicTable(const std::vector<DynamicBenchRow>& rows,
                         const DynamicBenchOptions& options);
std::string dynamicJson(const std::vector<DynamicBenchRow>& rows,
                        const DynamicBenchOptions& options);

}  // namespace svogi::tools
