#include "tools/dynamic_bench.hpp"

#include "core/cornell_box.hpp"
#include "core/dynamic_objects.hpp"
#include "core/error.hpp"
#include "core/image.hpp"
#include "core/image_metrics.hpp"
#include "core/scene_lighting.hpp"
#include "core/scene_loader.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/platform/gl.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

namespace svogi::tools {

namespace {

// A scene, the meshes that move and their path.
struct DynamicScene {
    Scene scene;
    std::string meshes;
    ObjectPath path;
};

DynamicScene loadDynamicScene(const std::string& name, const DynamicBenchOptions& o) {
    if (name == "cornell") {
        Scene scene = makeCornellBox();
        const std::vector<std::string> names = {"short_block"};
        markDynamicMeshes(scene, names);
        // Across the floor, clear of the walls.
        return {std::move(scene), "short_block", ObjectPath::parse("0,0,0;0.1,0,0.05", "path")};
    }
    if (name == "sponza") {
        SVOGI_CHECK(std::filesystem::exists(o.sponzaPath),
                    "bench --dynamic: Sponza not found at {} (--sponza PATH)", o.sponzaPath);
        Scene scene = loadScene(o.sponzaPath);
        if (!hasLightSource(scene))
            scene.lights.push_back(makeDefaultSun());
        // The vases (primitive 8, 9,184 of 262,267 triangles), lifted and carried along the
        // nave.
        const std::vector<std::string> names = {"sponza#8"};
        markDynamicMeshes(scene, names);
        return {std::move(scene), "sponza#8 (vases)",
                ObjectPath::parse("0,0,0;0,1,0;2,1,0", "path")};
    }
    throw Error(
        fmt::format("bench --dynamic: unknown scene '{}' (expected cornell or sponza)", name));
}

bool isVoxelStage(const std::string& stage) {
    static const char* kStages[] = {"voxelize",     "voxelize_resolve", "voxelize_fragments",
                                    "octree_build", "octree_leaves",    "octree_neighbours"};
    return std::find(std::begin(kStages), std::end(kStages), stage) != std::end(kStages);
}

bool isLightStage(const std::string& stage) {
    static const char* kStages[] = {"shadow_maps",   "inject_light",  "mip_filter",
                                    "octree_inject", "octree_filter", "voxel_bounce"};
    return std::find(std::begin(kStages), std::end(kStages), stage) != std::end(kStages);
}

// One row's frames; returns the last image.
Image measure(const DynamicScene& d, RenderOptions o, int frames, DynamicBenchRow& row) {
    o.gridBounds = sceneBoundsAlong(d.scene, d.path);
    RenderPipeline pipeline(d.scene, o);
    pipeline.setDynamicOffset(d.path.atFrame(0, frames + 1));
    pipeline.renderFrame();  // builds everything, compiles the shaders
    GpuTimer& timer = pipeline.timer();
    timer.collect(true);
    timer.reset();
    timer.setFinishBrackets(true);
    double total = 0.0;
    for (int f = 1; f <= frames; ++f) {
        pipeline.setDynamicOffset(d.path.atFrame(f, frames + 1));
        glFinish();
        const auto t0 = std::chrono::steady_clock::now();
        pipeline.renderFrame();
        glFinish();
        total += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                     .count();
    }
    timer.collect(true);
    row.frameMs = total / frames;
    for (const StageTiming& st : timer.results()) {
        if (isVoxelStage(st.stage))
            row.voxelMs += st.cpuMsTotal / frames;
        else if (isLightStage(st.stage))
            row.lightMs += st.cpuMsTotal / frames;
    }
    row.mib = static_cast<double>(pipeline.memoryTotalBytes()) / 1048576.0;
    if (o.volume == VolumeKind::Dense) {
        row.keptMiB = static_cast<double>(
                          pipeline.memoryBytes().value("voxelize_static_sums", std::size_t{0})) /
                      1048576.0;
    } else if (pipeline.octree().hasDynamicPart()) {
        // The static fragment records, the static octree and its leaves' sums.
        const OctreeVolume& octree = pipeline.octree();
        const std::size_t records =
            std::size_t(octree.staticFragmentCount()) * octree.fragments().wordsPerFragment() * 4;
        row.keptMiB = static_cast<double>(records + octree.staticPartBytes()) / 1048576.0;
    }
    const StageDecision& voxels =
        pipeline.decision(o.volume == VolumeKind::Dense ? "voxelize" : "voxelize_fragments");
    row.voxelization = voxels.detail.empty() ? "everything" : voxels.detail;
    return pipeline.readImage();
}

}  // namespace

std::vector<DynamicBenchRow> runDynamicBench(
    const DynamicBenchOptions& options,
    const std::function<void(const DynamicBenchRow&)>& progress) {
    SVOGI_CHECK(options.frames >= 1, "bench --dynamic: {} frames", options.frames);
    std::vector<DynamicBenchRow> rows;
    for (const std::string& name : options.scenes) {
        const DynamicScene d = loadDynamicScene(name, options);
        for (const int resolution : options.resolutions)
            for (const VolumeKind volume : {VolumeKind::Octree, VolumeKind::Dense}) {
                std::optional<Image> fullImage;
                for (const DynamicUpdate update : {DynamicUpdate::Full, DynamicUpdate::Partial}) {
                    RenderOptions o;
                    o.volume = volume;
                    o.resolution = resolution;
                    o.width = o.height = options.imageSize;
                    o.dynamicUpdate = update;
                    DynamicBenchRow row;
                    row.scene = name;
                    row.volume = toString(volume);
                    row.update = toString(update);
                    row.dynamicMeshes = d.meshes;
                    row.resolution = resolution;
                    row.triangles = d.scene.triangleCount();
                    row.dynamicTriangles = dynamicTriangleCount(d.scene);
                    const Image image = measure(d, o, options.frames, row);
                    if (fullImage)
                        row.differenceFromFull = relativeMeanAbsoluteDifference(image, *fullImage);
                    else
                        fullImage = image;
                    progress(row);
                    rows.push_back(row);
                }
            }
    }
    return rows;
}

std::string dynamicTable(const std::vector<DynamicBenchRow>& rows,
                         const DynamicBenchOptions& options) {
    std::string t = fmt::format(
        "Each row: the dynamic meshes move along their path, {} moved frames after one that "
        "builds everything, {}x{} pixels, gi. Times: mean per moved frame, wall clock with "
        "glFinish around each frame and stage; \"voxels\": voxelize and resolve (dense) or the "
        "fragment list, build, leaves and cells (octree); \"light\": shadow maps, injection and "
        "filter. \"kept\": the static part kept for the partial update (dense: the static sums; "
        "octree: the static fragment records, the static octree's node pool and its leaves' sums). "
        "\"vs full\": the last frame's mean absolute "
        "difference from the full update's, relative to its mean.\n\n"
        "| scene | moving (triangles) | res | volume | update | voxels ms | light ms | frame ms "
        "| MiB | kept MiB | vs full | voxel stage did |\n"
        "|---|---|---:|---|---|---:|---:|---:|---:|---:|---:|---|\n",
        options.frames, options.imageSize, options.imageSize);
    for (const DynamicBenchRow& r : rows)
        t += fmt::format(
            "| {} | {} ({} of {}) | {}^3 | {} | {} | {:.1f} | {:.1f} | {:.1f} | {:.2f} | {:.2f} | "
            "{:.1e} | {} |\n",
            r.scene, r.dynamicMeshes, r.dynamicTriangles, r.triangles, r.resolution, r.volume,
            r.update, r.voxelMs, r.lightMs, r.frameMs, r.mib, r.keptMiB, r.differenceFromFull,
            r.voxelization);
    // The ratios within each pair, the figures to quote on llvmpipe.
    t += "\nPartial over full, voxel stages and frame (same run):\n\n| scene | res | volume | "
         "voxels | frame |\n|---|---:|---|---:|---:|\n";
    for (std::size_t i = 0; i + 1 < rows.size(); i += 2)
        t +=
            fmt::format("| {} | {}^3 | {} | {:.2f} | {:.2f} |\n", rows[i].scene, rows[i].resolution,
                        rows[i].volume, rows[i + 1].voxelMs / std::max(rows[i].voxelMs, 1e-9),
                        rows[i + 1].frameMs / std::max(rows[i].frameMs, 1e-9));
    return t;
}

std::string dynamicJson(const std::vector<DynamicBenchRow>& rows,
                        const DynamicBenchOptions& options) {
    nlohmann::json out = {{"schema", "svogi-bench-dynamic/1"},
                          {"frames", options.frames},
                          {"image_size", options.imageSize},
                          {"rows", nlohmann::json::array()}};
    for (const DynamicBenchRow& r : rows)
        out["rows"].push_back({{"scene", r.scene},
                               {"dynamic_meshes", r.dynamicMeshes},
                               {"resolution", r.resolution},
                               {"volume", r.volume},
                               {"update", r.update},
                               {"triangles", r.triangles},
                               {"dynamic_triangles", r.dynamicTriangles},
                               {"voxel_ms", r.voxelMs},
                               {"light_ms", r.lightMs},
                               {"frame_ms", r.frameMs},
                               {"mib", r.mib},
                               {"kept_mib", r.keptMiB},
                               {"difference_from_full", r.differenceFromFull},
                               {"voxelization", r.voxelization}});
    return out.dump(2) + "\n";
}

}  // namespace svogi::tools
