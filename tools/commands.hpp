#pragma once
// One function per subcommand (pbrt's imgtool): each registers its options on the shared
// CLI11 app and sets the callback that runs it. Errors are thrown as svogi::Error and
// reported once, in main.

namespace CLI {
class App;
}

namespace svogi::tools {

void addInfoCommand(CLI::App& app);
void addSceneCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
void addViewCommand(CLI::App& app);  // tools/cmd_view.cpp, the viewer in tools/viewer/
#ifdef SVOGI_HAVE_VALIDATION
void addValidateCommand(CLI::App& app);  // tools/validation/cmd_validate.cpp
void addExportCommand(CLI::App& app);    // tools/validation/cmd_export.cpp
#endif

}  // namespace svogi::tools
