// svogi info [--json]: the OpenGL device svogi runs on (headless EGL context): strings,
// limits, the extensions later stages choose paths by, and the EGL platform and vendor.
#include "gpu/platform/context.hpp"
#include "gpu/platform/device_info.hpp"
#include "tools/commands.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

namespace svogi::tools {

void addInfoCommand(CLI::App& app) {
    struct Options {
        bool json = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command =
        app.add_subcommand("info", "Print the OpenGL device, its limits and extensions");
    command->add_flag("--json", options->json, "Print JSON instead of text");
    command->callback([options] {
        const std::unique_ptr<GpuContext> context = createHeadlessContext();
        const DeviceInfo info = queryDeviceInfo(*context);
        const std::string text = options->json ? toJson(info).dump(2) + "\n" : toText(info);
        std::fputs(text.c_str(), stdout);
    });
}

}  // namespace svogi::tools
