#pragma once
// The rendering options shared by svogi render and svogi view: every setting of the table in
// gpu/frame/render_settings.hpp as a flag (--KEY VALUE; a switch as --KEY or --no-KEY, the one
// that changes its default), plus the command line's own: the camera and the memory budget.
// They are registered on a subcommand and turned into RenderOptions (the image size is each
// command's own: --size).

#include "gpu/frame/render_pipeline.hpp"
#include "gpu/frame/render_settings.hpp"

#include <deque>
#include <string>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace svogi::tools {

struct RenderArguments {
    /// The defaults; a command may change them before addTo (svogi render's temporal history).
    RenderOptions options;
    double memoryBudgetMiB = 0.0;

    /// Registers the options; `eye` (SceneArguments::addViewTo) excludes --camera.
    void addTo(CLI::App& command, CLI::Option* eye);
    /// The options with the given settings applied and validated (svogi::Error naming a bad
    /// one).
    RenderOptions resolve() const;

  private:
    /// A setting of the table, its flag and the value the flag carries (a switch: the value
    /// it turns the setting to); applied when the flag is given.
    struct Flag {
        const RenderSetting* setting = nullptr;
        CLI::Option* option = nullptr;
        std::string value;
    };
    std::deque<Flag> m_flags;  // a deque: CLI11 holds the values' addresses
    CLI::Option* m_isotropic = nullptr;
};

}  // namespace svogi::tools
