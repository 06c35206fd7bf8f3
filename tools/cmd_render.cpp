// svogi render SCENE: a headless frame of voxel cone tracing, written as EXR or PNG, with a
// per-stage table (GPU and CPU ms), GPU memory per structure, and an optional JSON report.
#include "core/error.hpp"
#include "core/image.hpp"
#include "core/image_metrics.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/platform/context.hpp"
#include "gpu/platform/device_info.hpp"
#include "tools/commands.hpp"
#include "tools/render_arguments.hpp"
#include "tools/scene_arguments.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

namespace svogi::tools {

namespace {

struct RenderCommand {
    SceneArguments scene;
    RenderArguments render;
    std::string size = "512x512";
    std::string out;
    std::string report;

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
    options.validate();  // before loading: bad settings fail fast

    const Scene loaded = scene.load();
    auto context = createHeadlessContext();
    RenderPipeline pipeline(loaded, options);
    pipeline.renderFrame();
    const Image image = pipeline.readImage();
    nlohmann::json r = pipeline.report();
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
            std::printf("  skipped %-18s %s\n", d.stage.c_str(), d.reason.c_str());
        else if (!d.detail.empty())
            std::printf("  ran     %-18s %s\n", d.stage.c_str(), d.detail.c_str());
    }
    if (!pipeline.memoryLeftOut().empty()) {
        std::printf("GPU memory left out:\n");
        for (const MemoryLeftOut& m : pipeline.memoryLeftOut())
            std::printf("  %-22s %s: %s\n", m.structure.c_str(),
                        m.bytes ? formatBytes(*m.bytes).c_str() : "(sized when built)",
                        m.reason.c_str());
    }
    std::printf("GPU memory:\n");
    for (const auto& [name, bytes] : r["memory_bytes"].items())
        std::printf("  %-22s %s\n", name.c_str(), formatBytes(bytes.get<std::size_t>()).c_str());
    SVOGI_CHECK(image.isFinite(), "the rendered image has NaN or infinite pixels");
    std::printf("image mean (linear RGB): %.5f %.5f %.5f\n", mean.x, mean.y, mean.z);
    if (!out.empty()) {
        writeImage(out, image);
        std::printf("wrote %s (%dx%d)\n", out.c_str(), image.width(), image.height());
    }
    if (!report.empty()) {
        std::ofstream f(report);
        SVOGI_CHECK(f.good(), "cannot write the report {}", report);
        f << r.dump(2) << "\n";
        std::printf("wrote %s\n", report.c_str());
    }
}

}  // namespace

void addRenderCommand(CLI::App& app) {
    auto c = std::make_shared<RenderCommand>();
    CLI::App* command =
        app.add_subcommand("render", "Render a frame headless with voxel cone tracing");
    c->scene.addTo(*command);
    c->scene.addLightingTo(*command);
    CLI::Option* eye = c->scene.addViewTo(*command);
    c->render.addTo(*command, eye);
    command->add_option("--size", c->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    command->add_option("--out", c->out, "Image to write (.exr linear, .png sRGB)");
    command->add_option("--report", c->report, "Write a JSON report");
    command->callback([c] { c->run(); });
}

}  // namespace svogi::tools
