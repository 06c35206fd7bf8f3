#pragma once
// svogi bench stage-plan (docs/stage_plan.md): what each skip of the renderer's stage
// plan saves. Each row is one scenario of frames, rendered through both volumes twice in the
// same run, with the full plan (RenderOptions::skipUnneeded false) and with the plan's skips;
// it gives the mean frame time (wall clock, glFinish around each frame) and the GPU memory the
// structures hold after the frames, for both. The images the two give are the same bit for bit
// (tests/gpu/stage_plan_test.cpp); the bench measures only the cost.

#include <functional>
#include <string>
#include <vector>

namespace svogi::tools {

struct StagePlanBenchOptions {
    int resolution = 64;
    int imageSize = 128;  ///< square images
    int repeats = 3;      ///< measured frames per scenario and plan, after one warm-up frame
};

struct StagePlanBenchRow {
    std::string skip;      ///< what the plan leaves out
    std::string scenario;  ///< the frames measured
    std::string volume;
    double fullMs = 0.0, skippedMs = 0.0;            ///< mean frame
    double fullVoxelMs = 0.0, skippedVoxelMs = 0.0;  ///< its voxel and light stages
    double fullTraceMs = 0.0, skippedTraceMs = 0.0;  ///< its G-buffer and cone trace
    double fullMiB = 0.0, skippedMiB = 0.0;
};

/// Runs every scenario on the current GL context; `progress` gets each row as it is done.
std::vector<StagePlanBenchRow> runStagePlanBench(
    const StagePlanBenchOptions& options,
    const std::function<void(const StagePlanBenchRow&)>& progress);

/// The rows as a Markdown table.
std::string stagePlanTable(const std::vector<StagePlanBenchRow>& rows,
                           const StagePlanBenchOptions& options);

}  // namespace svogi::tools
