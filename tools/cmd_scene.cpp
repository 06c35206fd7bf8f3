// svogi scene SCENE [--json]: what a scene holds (triangles, vertices, materials, lights,
// cameras, bounds), after the loader's checks.
#include "core/scene/scene_report.hpp"
#include "tools/commands.hpp"
#include "tools/scene_arguments.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

namespace svogi::tools {

void addSceneCommand(CLI::App& app) {
    struct Options {
        SceneArguments scene;
        bool json = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand("scene", "Load a scene and print its statistics");
    options->scene.addTo(*command);
    command->add_flag("--json", options->json, "Print JSON instead of text");
    command->callback([options] {
        const nlohmann::json description = describeScene(options->scene.load());
        const std::string text =
            options->json ? description.dump(2) + "\n" : formatSceneDescription(description);
        std::fputs(text.c_str(), stdout);
    });
}

}  // namespace svogi::tools
