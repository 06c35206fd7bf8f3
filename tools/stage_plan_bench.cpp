#include "tools/stage_plan_bench.hpp"

#include "core/scene/cornell_box.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/platform/gl.hpp"
#include "gpu/platform/gpu_timer.hpp"

#include <fmt/format.h>

#include <chrono>

namespace svogi::tools {

namespace {

// One scenario: the options of its frames, and what changes before each frame.
struct Scenario {
    std::string skip;
    std::string description;
    std::function<void(RenderOptions&)> configure;
    std::function<void(RenderPipeline&, int frame)> change;
};

void rebuildAll(RenderPipeline& p, int) {
    p.markGeometryChanged();
}

std::vector<Scenario> scenarios() {
    auto mode = [](ConeTraceMode m, DirectShadows shadows = DirectShadows::ShadowMaps) {
        return [m, shadows](RenderOptions& o) {
            o.cone.mode = m;
            o.cone.directShadows = shadows;
        };
    };
    return {
        {"direct view: no voxel stage, no volume", "mode direct (shadow maps), full frames",
         mode(ConeTraceMode::Direct), rebuildAll},
        {"direct view, no shadows: no voxels, no shadow maps", "mode direct --shadows none",
         mode(ConeTraceMode::Direct, DirectShadows::None), rebuildAll},
        {"ao view: no shadow maps, opacity only", "mode ao, full frames", mode(ConeTraceMode::Ao),
         rebuildAll},
        {"indirect view: no direct light, no specular cone", "mode indirect, full frames",
         mode(ConeTraceMode::Indirect), rebuildAll},
        {"specular view: no diffuse cones, no direct light", "mode specular, full frames",
         mode(ConeTraceMode::Specular), rebuildAll},
        {"coarse levels no cone reaches", "mode gi, cone reach 0.1 of the volume, full frames",
         [](RenderOptions& o) { o.cone.maxDistance = 0.1f; }, rebuildAll},
        {"moved ranged light: its box only", "mode gi, the ranged spot moves every frame",
         mode(ConeTraceMode::Gi),
         [](RenderPipeline& p, int frame) {
             p.scene().lights[1].position.x += frame % 2 == 0 ? 0.02f : -0.02f;
             p.markLightsChanged();
         }},
    };
}

double totalMiB(const RenderPipeline& p) {
    return static_cast<double>(p.memoryTotalBytes()) / 1048576.0;
}

struct Measured {
    double frameMs = 0.0, voxelMs = 0.0, traceMs = 0.0, mib = 0.0;
};

// Mean wall time of `repeats` frames after a first one, split into the voxel and light stages
// and the trace (G-buffer and cone trace), and the memory held after them.
Measured measure(const Scene& scene, const RenderOptions& options, const Scenario& scenario,
                 int repeats) {
    RenderPipeline pipeline(scene, options);
    pipeline.renderFrame();  // shader compilation at first use, allocation
    GpuTimer& timer = pipeline.timer();
    timer.collect(true);
    timer.reset();
    timer.setFinishBrackets(true);
    double total = 0.0;
    for (int r = 0; r < repeats; ++r) {
        scenario.change(pipeline, r);
        glFinish();
        const auto t0 = std::chrono::steady_clock::now();
        pipeline.renderFrame();
        glFinish();
        total += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                     .count();
    }
    timer.collect(true);
    Measured m{total / repeats, 0.0, 0.0, totalMiB(pipeline)};
    for (const StageTiming& st : timer.results())
        (st.stage == "gbuffer" || st.stage == "cone_trace" || st.stage == "indirect_filter"
             ? m.traceMs
             : m.voxelMs) += st.cpuMsTotal / repeats;
    return m;
}

}  // namespace

std::vector<StagePlanBenchRow> runStagePlanBench(
    const StagePlanBenchOptions& options,
    const std::function<void(const StagePlanBenchRow&)>& progress) {
    const Scene scene = makeStagePlanCornellBox();
    std::vector<StagePlanBenchRow> rows;
    for (const Scenario& s : scenarios())
        for (const VolumeKind volume : {VolumeKind::Octree, VolumeKind::Dense}) {
            RenderOptions o;
            o.volume = volume;
            o.resolution = options.resolution;
            o.width = o.height = options.imageSize;
            s.configure(o);
            StagePlanBenchRow row{
                .skip = s.skip, .scenario = s.description, .volume = toString(volume)};
            o.skipUnneeded = false;
            const Measured full = measure(scene, o, s, options.repeats);
            o.skipUnneeded = true;
            const Measured skipped = measure(scene, o, s, options.repeats);
            row.fullMs = full.frameMs;
            row.skippedMs = skipped.frameMs;
            row.fullVoxelMs = full.voxelMs;
            row.skippedVoxelMs = skipped.voxelMs;
            row.fullTraceMs = full.traceMs;
            row.skippedTraceMs = skipped.traceMs;
            row.fullMiB = full.mib;
            row.skippedMiB = skipped.mib;
            progress(row);
            rows.push_back(row);
        }
    return rows;
}

std::string stagePlanTable(const std::vector<StagePlanBenchRow>& rows,
                           const StagePlanBenchOptions& options) {
    std::string t = fmt::format(
        "Scene: the stage-plan Cornell box (core/scene/cornell_box.hpp makeStagePlanCornellBox), "
        "{}^3, {}x{} pixels, {} frames per plan after one warm-up. Times: wall clock, glFinish "
        "around each frame and each stage; \"voxels\" are the voxel and light stages (voxelize "
        "or build, shadow maps, injection, filter), \"trace\" the G-buffer and the cone trace; "
        "memory: the GPU structures after the frames. Each cell is full plan -> with skips.\n\n"
        "| skip | frames | volume | frame ms | voxels ms | trace ms | frame time saved | MiB | "
        "memory saved |\n|---|---|---|---:|---:|---:|---:|---:|---:|\n",
        options.resolution, options.imageSize, options.imageSize, options.repeats);
    for (const StagePlanBenchRow& r : rows)
        t += fmt::format(
            "| {} | {} | {} | {:.0f} -> {:.0f} | {:.0f} -> {:.0f} | {:.0f} -> {:.0f} "
            "| {:.0f}% | {:.2f} -> {:.2f} | {:.2f} MiB |\n",
            r.skip, r.scenario, r.volume, r.fullMs, r.skippedMs, r.fullVoxelMs, r.skippedVoxelMs,
            r.fullTraceMs, r.skippedTraceMs, 100.0 * (1.0 - r.skippedMs / std::max(r.fullMs, 1e-9)),
            r.fullMiB, r.skippedMiB, r.fullMiB - r.skippedMiB);
    return t;
}

}  // namespace svogi::tools
