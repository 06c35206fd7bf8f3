// svogi: the command-line program. Every error ends here, as one line and a non-zero exit.
#include "core/error.hpp"
#include "tools/commands.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    CLI::App app{"svogi: sparse voxel octree global illumination (and the dense baseline)"};
    app.require_subcommand(1);
    bool verbose = false;
    app.add_flag("-v,--verbose", verbose, "Log debug messages (GL debug output included)");
    app.parse_complete_callback(
        [&] { spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info); });
    svogi::tools::addInfoCommand(app);
    svogi::tools::addSceneCommand(app);
    svogi::tools::addRenderCommand(app);
    svogi::tools::addBenchCommand(app);
    svogi::tools::addViewCommand(app);
#ifdef SVOGI_HAVE_VALIDATION
    svogi::tools::addValidateCommand(app);
    svogi::tools::addExportCommand(app);
#endif
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const svogi::Error& e) {
        std::fprintf(stderr, "svogi: error: %s\n", e.what());
        // Where in svogi it was raised (and the failed check) is for developers: -v only.
        if (verbose)
            std::fprintf(stderr, "svogi: raised at %s\n", e.developerDetail().c_str());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "svogi: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
