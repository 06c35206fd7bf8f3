#pragma once
// svogi bench dynamic (bench/README.md "Step 10: dynamic objects"): what a moving dynamic
// object costs per frame when only it is re-voxelized (--dynamic-update partial) against a full
// re-voxelization and rebuild (full), through both volumes in the same run. Each row moves the
// scene's dynamic meshes along a path, one point per frame after a first frame that builds
// everything, and gives the mean per moved frame of the voxel stages, the light stages and the
// whole frame (wall clock, glFinish around each frame and stage), the GPU memory after the
// frames, and how far the last partial frame is from the last full one (the same scene).
// The motion rows (issue 26, docs/dynamic_objects.md "Measuring motion") move the Cornell box's
// short block along x by 2 voxels in 16 steps of 1/8 voxel, render the indirect term each step
// and give core/compare/motion_metrics.hpp's path ratio and per-step change over the static pixels.

#include "core/compare/motion_metrics.hpp"
#include "gpu/frame/cone_trace.hpp"

#include <functional>
#include <string>
#include <vector>

namespace svogi::tools {

struct DynamicBenchOptions {
    std::vector<std::string> scenes = {"cornell", "sponza"};
    std::vector<int> resolutions = {64, 128};
    std::vector<std::string> volumes = {"octree", "dense"};  ///< of every row
    int imageSize = 128;                                     ///< square images
    int frames = 4;  ///< moved frames per row, after the first
    std::string sponzaPath;
    bool cost = true;    ///< the cost rows (partial against full)
    bool motion = true;  ///< the motion rows
    /// Resolutions of the motion rows (the cost rows have `resolutions`).
    std::vector<int> motionResolutions = {64};
    int motionSteps = 16;             ///< steps of the motion rows
    double motionStepVoxels = 0.125;  ///< each step's length, in voxels of the grid
    /// ConeTraceOptions::interleavedCones of every row (--no-interleaved-cones).
    bool interleavedCones = true;
    /// The motion rows run at temporal history 0 (the voxels' own popping) and, when this is
    /// above 0, again at this ConeTraceOptions::temporalHistory (--temporal-history).
    float temporalHistory = kSequenceTemporalHistory;
    /// Not empty: the motion rows' frames (EXR) and static-pixel masks (PNG) are written here.
    std::string motionFramesDir;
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

/// One motion row: the short block moved in `steps` steps of `stepLength` along x, mode
/// indirect.
struct DynamicMotionRow {
    std::string scene, volume;
    std::string dynamicMeshes;
    int resolution = 0;
    int steps = 0;
    double voxelSize = 0.0;   ///< the grid's, world units
    double stepLength = 0.0;  ///< world units
    bool interleavedCones = true;
    /// ConeTraceOptions::temporalHistory of the row's frames (0: off).
    float temporalHistory = 0.0f;
    MotionMetrics metrics;
    double frameMs = 0.0;  ///< mean wall clock per moved frame (glFinish around each)
    /// With DynamicBenchOptions::motionFramesDir: the frames and the mask, relative to it.
    std::vector<std::string> frameFiles;
    std::string maskFile;
};

/// Runs the rows on the current GL context; `progress` gets each as it is done.
std::vector<DynamicBenchRow> runDynamicBench(
    const DynamicBenchOptions& options,
    const std::function<void(const DynamicBenchRow&)>& progress);

/// Runs the motion rows (the Cornell box, both volumes, each of motionResolutions).
std::vector<DynamicMotionRow> runDynamicMotion(
    const DynamicBenchOptions& options,
    const std::function<void(const DynamicMotionRow&)>& progress);

/// The Markdown tables of both kinds of row (either may be empty).
std::string dynamicTable(const std::vector<DynamicBenchRow>& rows,
                         const std::vector<DynamicMotionRow>& motionRows,
                         const DynamicBenchOptions& options);
/// The record: "rows" (cost) and "motion" (null for a figure that is absent, with "note").
std::string dynamicJson(const std::vector<DynamicBenchRow>& rows,
                        const std::vector<DynamicMotionRow>& motionRows,
                        const DynamicBenchOptions& options);

}  // namespace svogi::tools
