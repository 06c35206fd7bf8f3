// svogi render SCENE: a headless frame of voxel cone tracing, written as EXR or PNG, with a
// per-stage table (GPU and CPU ms), GPU memory per structure, and an optional JSON report.
#include "core/compare/image_metrics.hpp"
#include "core/error.hpp"
#include "core/io/image.hpp"
#include "core/io/image_channels.hpp"
#include "core/output_files.hpp"
#include "core/scene/dynamic_objects.hpp"
#include "gpu/frame/black_frame_check.hpp"
#include "gpu/frame/frame_aovs.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/platform/context.hpp"
#include "gpu/platform/device_info.hpp"
#include "gpu/platform/gl.hpp"
#include "tools/commands.hpp"
#include "tools/render_arguments.hpp"
#include "tools/scene_arguments.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

namespace svogi::tools {

namespace {

struct RenderCommand {
    SceneArguments scene;
    RenderArguments render;
    std::string size = "512x512";
    std::string out;
    std::string report;
    std::string aovs;  // the layers for compositing, one multi-channel EXR
    std::string path;  // the dynamic meshes' path, "X,Y,Z;..."
    int frames = 1;

    void run();
};

std::string formatBytes(std::size_t bytes) {
    return fmt::format("{:.2f} MiB", static_cast<double>(bytes) / 1048576.0);
}

void RenderCommand::run() {
    RenderOptions options = render.resolve();
    std::tie(options.width, options.height) = parseImageSize(size);
    if (!out.empty()) {
        const std::string ext = std::filesystem::path(out).extension().string();
        SVOGI_CHECK(ext == ".exr" || ext == ".png", "--out {}: expected a .exr or .png file", out);
    }
    SVOGI_CHECK(aovs.empty() || std::filesystem::path(aovs).extension() == ".exr",
                "--aovs {}: expected a .exr file (the layers are channels of one EXR)", aovs);
    options.validate();  // before loading: bad settings fail fast
    SVOGI_CHECK(frames >= 1 && frames <= 100000, "--frames {}: expected 1 to 100000 frames",
                frames);
    const std::optional<ObjectPath> motion =
        path.empty() ? std::nullopt : std::optional(ObjectPath::parse(path, "--path"));

    // Every output is checked before any work, against the inputs and each other (docs/usage.md,
    // "Outputs"); the loaded scene's own files (textures) are checked once they are known.
    OutputPlan outputs;
    scene.addInputsTo(outputs);
    if (!out.empty())
        outputs.addOutputFile("--out", out);
    if (!report.empty())
        outputs.addOutputFile("--report", report);
    if (!aovs.empty())
        outputs.addOutputFile("--aovs", aovs);
    outputs.check();

    const Scene loaded = scene.load();
    outputs.addInputs(loaded);
    outputs.check();
    SVOGI_CHECK(!motion || hasDynamicMeshes(loaded),
                "--path moves the dynamic meshes, and scene '{}' has none: mark them with "
                "--dynamic NAME or the glTF extras \"svogi_dynamic\"",
                scene.scene);
    if (motion)
        options.gridBounds = sceneBoundsAlong(loaded, *motion);
    auto context = createHeadlessContext();
    RenderPipeline pipeline(loaded, options);
    // Frames along the path: frame f puts the dynamic meshes at its point f / (frames - 1);
    // each frame's wall time (glFinish on both sides) and what its voxel stages did.
    nlohmann::json frameLog = nlohmann::json::array();
    for (int f = 0; f < frames; ++f) {
        if (motion)
            pipeline.setDynamicOffset(motion->atFrame(f, frames));
        glFinish();
        const auto t0 = std::chrono::steady_clock::now();
        pipeline.renderFrame();
        glFinish();
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        const StageDecision& voxels = pipeline.decision(
            options.volume == VolumeKind::Dense ? "voxelize" : "voxelize_fragments");
        const std::string did = !voxels.ran             ? "no voxelization"
                                : voxels.detail.empty() ? "full voxelization"
                                                        : voxels.detail;
        if (frames > 1)
            std::printf("frame %d/%d: %.1f ms, %s\n", f + 1, frames, ms, did.c_str());
        frameLog.push_back({{"frame", f}, {"ms", ms}, {"voxelization", did}});
    }
    const Image image = pipeline.readImage();
    nlohmann::json r = pipeline.report();
    // A black frame says why it may be black (core/compare/black_frame.hpp), on stderr.
    const BlackFrameCheck black = checkBlackFrame(pipeline, image);
    r["black_frame"] = black.toJson();
    if (!black.warning.empty())
        std::fprintf(stderr, "svogi: warning: %s\n", black.warning.c_str());
    r["frame_times"] = frameLog;
    const glm::dvec3 mean = meanRgb(image);
    r["image"] = {{"width", image.width()},
                  {"height", image.height()},
                  {"mean_rgb", {mean.x, mean.y, mean.z}}};

    std::printf("%s", pipeline.timer().toTable().c_str());
    std::printf("stages:");
    for (const StageDecision& d : pipeline.stagePlan())
        std::printf(" %s%s", d.stage.c_str(), d.ran ? "" : " (skipped)");
    std::printf("\n");
    for (const StageDecision& d : pipeline.stagePlan()) {
        if (!d.ran)
            std::printf("  skipped %-18s %s\n", d.stage.c_str(), describe(d.reason).c_str());
        else if (!d.detail.empty())
            std::printf("  ran     %-18s %s\n", d.stage.c_str(), d.detail.c_str());
    }
    if (!pipeline.memoryLeftOut().empty()) {
        std::printf("GPU memory left out:\n");
        for (const MemoryLeftOut& m : pipeline.memoryLeftOut())
            std::printf("  %-22s %s: %s\n", m.structure.c_str(),
                        m.bytes ? formatBytes(*m.bytes).c_str() : "(sized when built)",
                        describe(m).c_str());
    }
    std::printf("GPU memory:\n");
    for (const auto& [name, bytes] : r["memory_bytes"].items())
        std::printf("  %-22s %s\n", name.c_str(), formatBytes(bytes.get<std::size_t>()).c_str());
    SVOGI_CHECK(image.isFinite(), "the rendered image has NaN or infinite pixels");
    if (const std::size_t repeats = r["scene"]["repeated_triangles_not_drawn"]; repeats > 0)
        std::printf(
            "left out %zu exact repeats of triangles (the same corners in the same "
            "order in one mesh): each is drawn once\n",
            repeats);
    std::printf("image mean (linear RGB): %.5f %.5f %.5f\n", mean.x, mean.y, mean.z);
    // Both outputs go to temporaries first: either both are in place or neither is.
    OutputFiles files;
    if (!aovs.empty()) {
        // After the report was taken: the layers' traces are not the frame's times.
        const ImageChannels layers = renderAovs(pipeline);
        r["aovs"] = {{"file", aovs}, {"channels", layers.names}};
        files.write(aovs, encodeExrChannels(aovs, layers));
    }
    if (!out.empty())
        files.write(out, encodeImage(out, image));
    if (!report.empty())
        files.write(report, r.dump(2) + "\n");
    files.commit();
    if (!out.empty())
        std::printf("wrote %s (%dx%d)\n", out.c_str(), image.width(), image.height());
    if (!aovs.empty())
        std::printf("wrote %s (%zu channels)\n", aovs.c_str(), r["aovs"]["channels"].size());
    if (!report.empty())
        std::printf("wrote %s\n", report.c_str());
}

}  // namespace

void addRenderCommand(CLI::App& app) {
    auto c = std::make_shared<RenderCommand>();
    CLI::App* command =
        app.add_subcommand("render", "Render a frame headless with voxel cone tracing");
    c->scene.addTo(*command);
    c->scene.addLightingTo(*command);
    CLI::Option* eye = c->scene.addViewTo(*command);
    // A sequence (--path, --frames) accumulates its gather over frames by default; the viewer
    // keeps the library's 0, so that a changed setting shows at once.
    c->render.options.cone.temporalHistory = kSequenceTemporalHistory;
    c->render.addTo(*command, eye);
    command->add_option("--size", c->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    command->add_option("--out", c->out, "Image to write (.exr linear, .png sRGB)");
    command->add_option("--report", c->report, "Write a JSON report");
    command->add_option("--aovs", c->aovs,
                        "Write the frame, its terms (direct, indirect, specular, ao) and the "
                        "G-buffer (albedo, N, Z, emission) as channels of one EXR");
    c->scene.addDynamicTo(*command);
    command->add_option("--path", c->path,
                        "Move the dynamic meshes along X,Y,Z;X,Y,Z;... (metres from where they "
                        "were loaded), one point per frame evenly over --frames");
    command->add_option("--frames", c->frames, "Frames to render (the image is the last one)")
        ->capture_default_str();
    command->callback([c] { c->run(); });
}

}  // namespace svogi::tools
