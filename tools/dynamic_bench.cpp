#include "tools/dynamic_bench.hpp"

#include "core/compare/image_metrics.hpp"
#include "core/compare/motion_metrics.hpp"
#include "core/error.hpp"
#include "core/grid/voxel_grid_map.hpp"
#include "core/io/image.hpp"
#include "core/io/scene_loader.hpp"
#include "core/scene/cornell_box.hpp"
#include "core/scene/dynamic_objects.hpp"
#include "core/scene/scene_lighting.hpp"
#include "core/stage_names.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/octree/octree_frame_volume.hpp"
#include "gpu/octree/octree_volume.hpp"
#include "gpu/platform/gl.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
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
                    "bench dynamic: Sponza not found at {} (--sponza PATH)", o.sponzaPath);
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
        fmt::format("bench dynamic: unknown scene '{}' (expected cornell or sponza)", name));
}

// The voxel stages, and the light stages a moved object also costs (core/stage_names.hpp).
bool isVoxelStage(const std::string& stage) {
    return stageGroup(stage) == StageGroup::Voxels;
}

bool isLightStage(const std::string& stage) {
    const StageGroup group = stageGroup(stage);
    return group == StageGroup::ShadowMaps || group == StageGroup::Light ||
           group == StageGroup::Bounce;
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
    } else if (octreeOf(pipeline.frameVolume()).hasDynamicPart()) {
        // The static fragment records, the static octree and its leaves' sums.
        const OctreeVolume& octree = octreeOf(pipeline.frameVolume());
        const std::size_t records =
            std::size_t(octree.staticFragmentCount()) * octree.fragments().wordsPerFragment() * 4;
        row.keptMiB = static_cast<double>(records + octree.staticPartBytes()) / 1048576.0;
    }
    const StageDecision& voxels =
        pipeline.decision(o.volume == VolumeKind::Dense ? "voxelize" : "voxelize_fragments");
    row.voxelization = voxels.detail.empty() ? "everything" : voxels.detail;
    return pipeline.readImage();
}

// The G-buffer's positions of the last frame, top row first (as readImage gives the image).
std::vector<glm::vec4> seenPositions(const RenderPipeline& pipeline) {
    const GBufferStage& gbuffer = pipeline.gbuffer();
    const std::vector<float> texels = gbuffer.position().downloadValues<float>(GL_RGBA, GL_FLOAT);
    const std::size_t width = static_cast<std::size_t>(gbuffer.width());
    const std::size_t height = static_cast<std::size_t>(gbuffer.height());
    SVOGI_CHECK(texels.size() == width * height * 4, "bench dynamic: G-buffer of {} values",
                texels.size());
    std::vector<glm::vec4> positions(width * height);
    for (std::size_t y = 0; y < height; ++y)  // GL's row 0 is the bottom
        std::memcpy(&positions[(height - 1 - y) * width].x, &texels[y * width * 4],
                    width * sizeof(glm::vec4));
    return positions;
}

// The dynamic meshes' triangles where the pipeline drew them this frame.
std::vector<glm::vec3> dynamicTriangles(RenderPipeline& pipeline) {
    std::vector<glm::vec3> corners;
    const Scene& scene = pipeline.scene();
    for (const std::size_t index : dynamicMeshIndices(scene)) {
        const Mesh& mesh = scene.meshes[index];
        for (const std::uint32_t vertex : mesh.indices)
            corners.push_back(mesh.positions[vertex]);
    }
    return corners;
}

std::string motionName(const DynamicMotionRow& row) {
    return fmt::format("motion_{}_{}_{}{}{}", row.scene, row.volume, row.resolution,
                       row.interleavedCones ? "" : "_shared_cones",
                       row.temporalHistory > 0.0f
                           ? fmt::format("_history{:.3g}", row.temporalHistory)
                           : std::string());
}

// One motion row: the block at offsets k * step along x (k = 0 .. steps), one frame each, the
// first building everything; mode indirect.
DynamicMotionRow measureMotionRow(const Scene& scene, const std::string& meshes, VolumeKind volume,
                                  int resolution, float temporalHistory,
                                  const DynamicBenchOptions& options) {
    DynamicMotionRow row;
    row.scene = "cornell";
    row.volume = toString(volume);
    row.dynamicMeshes = meshes;
    row.resolution = resolution;
    row.steps = options.motionSteps;
    row.interleavedCones = options.interleavedCones;
    row.temporalHistory = temporalHistory;
    // The step is a fraction of the voxel of the grid the frames use; the path must not widen
    // that grid (the pipeline places it around the scene and the path's sweep), or the voxel
    // the step was measured in would not be the one rendered.
    const double voxel = VoxelGridMap::around(scene.bounds(), resolution).voxelSize();
    row.voxelSize = voxel;
    row.stepLength = options.motionStepVoxels * voxel;
    const ObjectPath path(
        {glm::vec3(0.0f), glm::vec3(static_cast<float>(row.stepLength * row.steps), 0.0f, 0.0f)});
    RenderOptions o;
    o.volume = volume;
    o.resolution = resolution;
    o.width = o.height = options.imageSize;
    o.cone.mode = ConeTraceMode::Indirect;
    o.cone.interleavedCones = options.interleavedCones;
    o.cone.temporalHistory = temporalHistory;
    o.gridBounds = sceneBoundsAlong(scene, path);
    Bounds3f gridBox = scene.bounds();
    gridBox.expand(o.gridBounds);
    const double rendered = VoxelGridMap::around(gridBox, resolution).voxelSize();
    SVOGI_CHECK(std::abs(rendered - voxel) <= 1e-9 * voxel,
                "bench dynamic: the motion path widens the {}^3 grid (voxel {} -> {})", resolution,
                voxel, rendered);

    RenderPipeline pipeline(scene, o);
    std::vector<Image> frames;
    std::vector<MotionFrameGeometry> geometry;
    double movedMs = 0.0;
    for (int k = 0; k <= row.steps; ++k) {
        pipeline.setDynamicOffset(path.atFrame(k, row.steps + 1));
        glFinish();
        const auto t0 = std::chrono::steady_clock::now();
        pipeline.renderFrame();
        glFinish();
        if (k > 0)
            movedMs +=
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                    .count();
        frames.push_back(pipeline.readImage());
        geometry.push_back({seenPositions(pipeline), dynamicTriangles(pipeline)});
    }
    row.frameMs = movedMs / row.steps;
    // A static point beside the block stays in; 1/1000 of a voxel is far above the positions'
    // float round-off and far below anything the voxels resolve.
    const std::vector<std::uint8_t> mask = staticGeometryMask(geometry, 1e-3 * voxel);
    row.metrics = measureMotion(frames, mask);

    if (!options.motionFramesDir.empty()) {
        const std::filesystem::path dir(options.motionFramesDir);
        const std::string name = motionName(row);
        for (std::size_t k = 0; k < frames.size(); ++k) {
            row.frameFiles.push_back(fmt::format("{}_{:02d}.exr", name, k));
            writeImage(dir / row.frameFiles.back(), frames[k]);
        }
        row.maskFile = name + "_mask.png";
        std::vector<std::uint8_t> grey(mask.size());
        std::transform(mask.begin(), mask.end(), grey.begin(),
                       [](std::uint8_t v) { return static_cast<std::uint8_t>(v != 0 ? 255 : 0); });
        writePng8(dir / row.maskFile, options.imageSize, options.imageSize, 1, grey);
    }
    return row;
}

std::vector<VolumeKind> volumeKinds(const DynamicBenchOptions& options) {
    std::vector<VolumeKind> kinds;
    for (const std::string& name : options.volumes)
        kinds.push_back(parseVolumeKind(name));
    SVOGI_CHECK(!kinds.empty(), "bench dynamic: no volume");
    return kinds;
}

// A motion figure for the tables: "-" where it is absent.
std::string ratioText(const std::optional<double>& ratio) {
    return ratio ? fmt::format("{:.3f}", *ratio) : std::string("-");
}

std::string costTable(const std::vector<DynamicBenchRow>& rows,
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

}  // namespace

std::vector<DynamicMotionRow> runDynamicMotion(
    const DynamicBenchOptions& options,
    const std::function<void(const DynamicMotionRow&)>& progress) {
    std::vector<DynamicMotionRow> rows;
    if (!options.motion)
        return rows;
    SVOGI_CHECK(options.motionSteps >= 1, "bench dynamic: {} motion steps", options.motionSteps);
    SVOGI_CHECK(options.motionStepVoxels > 0.0 && std::isfinite(options.motionStepVoxels),
                "bench dynamic: motion steps of {} voxel", options.motionStepVoxels);
    if (!options.motionFramesDir.empty())
        std::filesystem::create_directories(options.motionFramesDir);
    const DynamicScene d = loadDynamicScene("cornell", options);
    // Without history (what the voxels do) and with it (what a sequence shows by default).
    std::vector<float> histories = {0.0f};
    if (options.temporalHistory > 0.0f)
        histories.push_back(options.temporalHistory);
    for (const int resolution : options.motionResolutions)
        for (const VolumeKind volume : volumeKinds(options))
            for (const float history : histories) {
                DynamicMotionRow row =
                    measureMotionRow(d.scene, d.meshes, volume, resolution, history, options);
                progress(row);
                rows.push_back(std::move(row));
            }
    return rows;
}

std::vector<DynamicBenchRow> runDynamicBench(
    const DynamicBenchOptions& options,
    const std::function<void(const DynamicBenchRow&)>& progress) {
    SVOGI_CHECK(options.frames >= 1, "bench dynamic: {} frames", options.frames);
    std::vector<DynamicBenchRow> rows;
    if (!options.cost)
        return rows;
    for (const std::string& name : options.scenes) {
        const DynamicScene d = loadDynamicScene(name, options);
        for (const int resolution : options.resolutions)
            for (const VolumeKind volume : volumeKinds(options)) {
                std::optional<Image> fullImage;
                for (const DynamicUpdate update : {DynamicUpdate::Full, DynamicUpdate::Partial}) {
                    RenderOptions o;
                    o.volume = volume;
                    o.resolution = resolution;
                    o.width = o.height = options.imageSize;
                    o.dynamicUpdate = update;
                    o.cone.interleavedCones = options.interleavedCones;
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
                         const std::vector<DynamicMotionRow>& motionRows,
                         const DynamicBenchOptions& options) {
    std::string t;
    if (!rows.empty())
        t = costTable(rows, options);
    if (motionRows.empty())
        return t;
    if (!t.empty())
        t += "\n";
    t += fmt::format(
        "Motion (docs/dynamic_objects.md, \"Measuring motion\"): the Cornell box's {} moves "
        "along x in {} steps of {} voxel, one frame each, {}x{} pixels, mode indirect. Over the "
        "static pixels whose indirect luminance changes (\"changing\": the sum of its steps "
        "above {} of the image mean; the block's own pixels in any frame are left out): \"path "
        "ratio\" is the sum of the per-step changes over the change from the first to the last "
        "frame (1 for a monotonic change), \"p99 step\" and \"max step\" the 99th "
        "percentile and the largest change of one pixel in one step, in % of the image mean. "
        "Targets (issue 26): path ratio <= 1.2, p99 step <= 1%.\n\n"
        "| scene | res | volume | interleaved cones | temporal history | step | static px | "
        "changing px | path ratio | p99 step % | max step % | frame ms | note |\n"
        "|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n",
        motionRows.front().dynamicMeshes, options.motionSteps, options.motionStepVoxels,
        options.imageSize, options.imageSize, MotionMetricsOptions{}.changeThreshold);
    for (const DynamicMotionRow& r : motionRows) {
        const MotionMetrics& m = r.metrics;
        t += fmt::format(
            "| {} | {}^3 | {} | {} | {:.3g} | {:.4g} | {} | {} | {} | {:.2f} | {:.1f} | {:.0f} "
            "| {} |\n",
            r.scene, r.resolution, r.volume, r.interleavedCones ? "yes" : "no",
            static_cast<double>(r.temporalHistory), r.stepLength, m.staticPixels, m.changingPixels,
            ratioText(m.pathRatio), 100.0 * m.p99Step, 100.0 * m.maxStep, r.frameMs, m.note);
    }
    return t;
}

std::string dynamicJson(const std::vector<DynamicBenchRow>& rows,
                        const std::vector<DynamicMotionRow>& motionRows,
                        const DynamicBenchOptions& options) {
    nlohmann::json out = {
        {"schema", "svogi-bench-dynamic/1"}, {"frames", options.frames},
        {"image_size", options.imageSize},   {"interleaved_cones", options.interleavedCones},
        {"rows", nlohmann::json::array()},   {"motion", nlohmann::json::array()}};
    const auto optional = [](const std::optional<double>& v) {
        return v ? nlohmann::json(*v) : nlohmann::json();
    };
    for (const DynamicMotionRow& r : motionRows) {
        const MotionMetrics& m = r.metrics;
        out["motion"].push_back({{"scene", r.scene},
                                 {"dynamic_meshes", r.dynamicMeshes},
                                 {"resolution", r.resolution},
                                 {"volume", r.volume},
                                 {"mode", "indirect"},
                                 {"interleaved_cones", r.interleavedCones},
                                 {"temporal_history", r.temporalHistory},
                                 {"steps", r.steps},
                                 {"voxel_size", r.voxelSize},
                                 {"step_length", r.stepLength},
                                 {"step_voxels", r.stepLength / r.voxelSize},
                                 {"direction", {1, 0, 0}},
                                 {"change_threshold", MotionMetricsOptions{}.changeThreshold},
                                 {"frames", m.frames},
                                 {"pixels", m.pixels},
                                 {"static_pixels", m.staticPixels},
                                 {"changing_pixels", m.changingPixels},
                                 {"image_mean", m.imageMean},
                                 {"path_sum", m.pathSum},
                                 {"end_to_end_sum", m.endToEndSum},
                                 {"path_ratio", optional(m.pathRatio)},
                                 {"p99_step", m.p99Step},
                                 {"max_step", m.maxStep},
                                 {"note", m.note},
                                 {"frame_ms", r.frameMs},
                                 {"frame_files", r.frameFiles},
                                 {"mask_file", r.maskFile}});
    }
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
