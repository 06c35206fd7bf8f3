// svogi: the command-line program. Every error ends here, as one line on stderr and an exit
// code that says its kind (docs/usage.md, "Errors and exit codes"):
//   0  success (and --help)
//   1  a failed run or bad input: a file that does not load, a setting svogi refuses, a write
//      that fails, memory that runs out
//   2  usage: the command line does not parse (an unknown option or subcommand, a missing
//      argument, a value that is not a number where one is expected, options that conflict)
#include "core/error.hpp"
#include "core/error_line.hpp"
#include "core/library_errors.hpp"
#include "core/setting_names.hpp"
#include "gpu/platform/shader_program.hpp"
#include "tools/commands.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

// The subcommands given ("render", "bench matrix"), for the messages; empty before one parsed.
std::string commandPath(const CLI::App& app) {
    std::string path;
    for (const CLI::App* sub = &app; !sub->get_subcommands().empty();) {
        sub = sub->get_subcommands().front();
        path += (path.empty() ? "" : " ") + sub->get_name();
    }
    return path;
}

void printError(const std::string& message) {
    std::fprintf(stderr, "svogi: error: %s\n", svogi::errorLine(message).c_str());
}

// The command the parse reached: the last subcommand given, or the program.
const CLI::App& deepestCommand(const CLI::App& app) {
    const CLI::App* reached = &app;
    while (!reached->get_subcommands().empty())
        reached = reached->get_subcommands().front();
    return *reached;
}

// CLI11 says only that a subcommand is required, also for a misspelt one, and for a mode given
// as the flag it once was (`svogi bench --stability`, now `svogi bench stability`).
// `rest`: what the parse left (the program's, since its subcommands fall through to it).
std::string missingSubcommandProblem(const CLI::App& reached, const std::vector<std::string>& rest,
                                     const std::string& command) {
    std::string names;
    bool flagIsSubcommand = false;
    const std::string first = rest.empty() ? std::string() : rest.front();
    for (const CLI::App* sub : reached.get_subcommands([](const CLI::App*) { return true; })) {
        names += (names.empty() ? "" : ", ") + sub->get_name();
        flagIsSubcommand = flagIsSubcommand || first == "--" + sub->get_name();
    }
    const std::string prefix = command.empty() ? "svogi" : "svogi " + command;
    if (rest.empty())
        return fmt::format("a subcommand is required ({})", names);
    if (flagIsSubcommand)
        return fmt::format("'{}' is a subcommand: {} {}", first, prefix, first.substr(2));
    if (first.starts_with("-"))
        return fmt::format("unknown option '{}' before the subcommand ({})", first, names);
    return fmt::format("unknown subcommand '{}' (expected {})", first, names);
}

// Parses and runs the command; the exit code.
int run(CLI::App& app, int argc, char** argv, const bool& verbose) {
    // Results (tables, JSON, `wrote FILE`, reports) go to stdout and every diagnostic to stderr
    // (docs/usage.md, "Output streams"): spdlog's own default logger writes to stdout, where a
    // loader's warning would break `svogi scene --json` or a piped table. Named, so that its lines
    // read `[time] [svogi] [warning] ...`.
    spdlog::set_default_logger(spdlog::stderr_color_mt("svogi"));
    // The library's messages name each setting as the flag that carries it ("--res 3"); the
    // viewer's set command names its own (core/setting_names.hpp).
    const svogi::SettingNamerScope flags(svogi::flagName);
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);  // --help: the help on stdout, exit 0
    } catch (const CLI::ParseError& e) {
        const std::string command = commandPath(app);
        std::string problem = e.what();
        const CLI::App& reached = deepestCommand(app);
        if (reached.get_require_subcommand_min() > 0 && reached.get_subcommands().empty())
            problem = missingSubcommandProblem(reached, app.remaining(true), command);
        printError(fmt::format("{} (svogi {}{}--help lists the options)", problem, command,
                               command.empty() ? "" : " "));
        return kExitUsage;
    } catch (const svogi::Error& e) {
        printError(e.what());
        // Where in svogi it was raised (and the failed check) is for developers: -v only.
        if (verbose)
            std::fprintf(stderr, "svogi: raised at %s\n", e.developerDetail().c_str());
        return kExitFailure;
    } catch (const std::filesystem::filesystem_error& e) {
        printError(svogi::plainFilesystemError(e));
        return kExitFailure;
    } catch (const std::bad_alloc&) {
        const std::string command = commandPath(app);
        printError(
            fmt::format("out of memory while running svogi{}{}: the input or the settings "
                        "(--res, --size, --shadow-res) ask for more memory than this "
                        "machine has",
                        command.empty() ? "" : " ", command));
        return kExitFailure;
    } catch (const std::exception& e) {
        printError(e.what());
        return kExitFailure;
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"svogi: sparse voxel octree global illumination (and the dense baseline)"};
    app.require_subcommand(1);
    // Before the subcommands: they inherit it, so that -v is taken after a subcommand too.
    app.fallthrough();
    bool verbose = false;
    app.add_flag("-v,--verbose", verbose,
                 "Log debug messages (GL debug output included); before or after the subcommand");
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
    // SVOGI_UNIFORM_CHECKS=1 (the CLI tests set it): a uniform set under a name no stage
    // declares, or read but never set, fails the run as it fails a GPU test
    // (gpu/platform/shader_program.hpp).
    const char* checks = std::getenv("SVOGI_UNIFORM_CHECKS");
    const bool uniformChecks = checks != nullptr && std::string(checks) == "1";
    svogi::enableUniformChecks(uniformChecks);
    const int code = run(app, argc, argv, verbose);
    if (const svogi::UniformProblemStats uniforms = svogi::uniformProblemStats();
        uniformChecks && uniforms.problems > 0) {
        printError(fmt::format("{} uniform problem(s) in this run; the last: {}", uniforms.problems,
                               uniforms.last));
        return code == 0 ? kExitFailure : code;
    }
    return code;
}
