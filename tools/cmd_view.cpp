// svogi view SCENE: the interactive viewer (tools/viewer/, docs/viewer.md). The render options
// are svogi render's; --script replays an input script, --record writes one, and
// --screenshot FILE --frames N renders N frames, writes the image and quits.
#include "core/error.hpp"
#include "core/output_files.hpp"
#include "tools/commands.hpp"
#include "tools/number_arguments.hpp"
#include "tools/render_arguments.hpp"
#include "tools/scene_arguments.hpp"
#include "tools/viewer/viewer_app.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>

namespace svogi::tools {

namespace {

struct ViewCommandLine {
    SceneArguments scene;
    RenderArguments render;
    std::string size = "1280x720";
    bool split = false;
    viewer::ViewerOptions viewer;

    void run() {
        viewer.session.render = render.resolve();
        std::tie(viewer.session.render.width, viewer.session.render.height) = parseImageSize(size);
        viewer.session.split = split;
        viewer.session.render.validate();
        for (const std::string* file : {&viewer.screenshot}) {
            if (file->empty())
                continue;
            const std::string ext = std::filesystem::path(*file).extension().string();
            SVOGI_CHECK(ext == ".exr" || ext == ".png",
                        "--screenshot {}: expected a .exr or .png file", *file);
        }
        SVOGI_CHECK(viewer.screenshot.empty() || viewer.frames > 0,
                    "--screenshot {} needs --frames N (the frames to render before it)",
                    viewer.screenshot);
        SVOGI_CHECK(viewer.frames >= 0, "--frames {} is negative", viewer.frames);
        // The outputs are checked before the window opens (docs/usage.md, "Outputs").
        OutputPlan outputs;
        scene.addInputsTo(outputs);
        outputs.addInput(viewer.script);
        for (const auto& [option, path] :
             {std::pair{"--record", &viewer.record}, std::pair{"--screenshot", &viewer.screenshot},
              std::pair{"--stats", &viewer.stats}})
            if (!path->empty())
                outputs.addOutputFile(option, *path);
        outputs.check();
        const Scene loaded = scene.load();
        outputs.addInputs(loaded);
        outputs.check();
        viewer::runViewer(loaded, viewer);
    }
};

}  // namespace

void addViewCommand(CLI::App& app) {
    auto c = std::make_shared<ViewCommandLine>();
    CLI::App* command = app.add_subcommand(
        "view", "Explore a scene in a window: orbit and fly, edit lights, materials and cones");
    c->scene.addTo(*command);
    c->scene.addLightingTo(*command);
    c->scene.addDynamicTo(*command);
    CLI::Option* eye = c->scene.addViewTo(*command);
    c->render.addTo(*command, eye);
    command->add_option("--size", c->size, "Window size WIDTHxHEIGHT")->capture_default_str();
    command->add_flag("--split", c->split, "Dense on the left half, octree on the right");
    command
        ->add_option("--moving-scale", c->viewer.session.movingScale,
                     "Trace resolution while the camera moves, a fraction of each side (never "
                     "below 320x180)")
        ->check(finiteFloat())
        ->capture_default_str();
    command->add_option("--script", c->viewer.script, "Replay an input script (docs/viewer.md)");
    command->add_option("--record", c->viewer.record, "Write the session as an input script");
    command->add_option("--screenshot", c->viewer.screenshot,
                        "After --frames N frames: write the render (.exr or .png) and quit");
    command->add_option("--frames", c->viewer.frames, "Quit after N frames");
    command->add_option("--stats", c->viewer.stats, "Write the frame times as JSON at exit");
    command->add_flag("--profile", c->viewer.session.profile,
                      "Time each stage with glFinish brackets and print the table at exit");
    command->add_flag_callback(
        "--no-panel", [c] { c->viewer.panel = false; }, "Start with the panel hidden (Tab)");
    command->callback([c] { c->run(); });
}

}  // namespace svogi::tools
