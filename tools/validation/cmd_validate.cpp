// svogi validate SCENE: the GPU voxelizer against the exact CPU references (CGAL, OpenVDB, the
// 6-separating definition) for one mode and resolution; prints the comparison, writes it as
// JSON and, with --images, slice pictures of the extra and missed voxels.
#include "core/error.hpp"
#include "core/output_files.hpp"
#include "gpu/platform/context.hpp"
#include "gpu/platform/device_info.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "tools/commands.hpp"
#include "tools/scene_arguments.hpp"
#include "tools/validation/voxelizer_validation.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

namespace svogi::tools {

namespace {

struct ValidateCommand {
    SceneArguments scene;
    std::string mode = "conservative";
    std::string voxelizer = "raster";
    std::string report;
    std::string images;
    double memoryBudgetMiB = 2048.0;
    double cpuMemoryBudgetMiB =
        static_cast<double>(CpuWorkLimits::defaultMemoryBudgetBytes()) / 1048576.0;
    bool strict = false;
    bool quiet = false;
    ValidationOptions options;

    void run();
};

void ValidateCommand::run() {
    options.mode = parseValidationMode(mode);
    options.method = parseVoxelizeMethod(voxelizer, "--voxelizer");
    options.setBudgetsMiB(memoryBudgetMiB, cpuMemoryBudgetMiB);
    options.imagesDirectory = images;
    options.progress = !quiet;
    options.validate();  // before loading: bad settings fail fast
    // The outputs fail before the work, not after it (docs/usage.md, "Outputs").
    OutputPlan outputs;
    scene.addInputsTo(outputs);
    if (!report.empty())
        outputs.addOutputFile("--report", report);
    if (!images.empty())
        outputs.addOutputFolder("--images", images);
    outputs.check();

    const Scene loaded = scene.load();
    outputs.addInputs(loaded);
    outputs.check();
    // The slice images are written as they are made; a run that fails removes the folder
    // again when it made it, and the report is put in place last.
    OutputFiles files;
    if (!images.empty())
        files.createWorkFolder(images);
    auto context = createHeadlessContext();
    ValidationResult result = validateVoxelizer(loaded, options);
    result.report["device"] = toJson(queryDeviceInfo(*context));
    std::printf("%s", validationSummary(result).c_str());
    if (!report.empty())
        files.write(report, result.report.dump(2) + "\n");
    files.commit();
    if (!report.empty())
        std::printf("wrote %s\n", report.c_str());
    if (strict && !result.passed)
        throw Error(fmt::format("--strict: the {} mode's rule does not hold", mode));
}

}  // namespace

void addValidateCommand(CLI::App& app) {
    auto c = std::make_shared<ValidateCommand>();
    CLI::App* command = app.add_subcommand(
        "validate", "Compare the GPU voxelizer with exact CPU references (CGAL, OpenVDB)");
    c->scene.addTo(*command);
    command->add_option("--res", c->options.resolution, "Voxels per side (a power of two)")
        ->capture_default_str();
    command->add_option("--mode", c->mode, "thin|conservative|solid")->capture_default_str();
    command
        ->add_option("--voxelizer", c->voxelizer,
                     "raster|compute: the rasterizer or the compute voxelizer (thin and "
                     "conservative modes)")
        ->capture_default_str();
    command->add_option("--report", c->report, "Write the comparison as JSON");
    command->add_option("--images", c->images,
                        "Folder for slice images (PNG) with extra and missed voxels marked");
    command->add_option("--memory-budget", c->memoryBudgetMiB, "GPU memory for the voxelizer, MiB")
        ->capture_default_str();
    command
        ->add_option("--cpu-memory-budget", c->cpuMemoryBudgetMiB,
                     "CPU memory for each reference structure, MiB (default: a quarter of the "
                     "machine's memory, at most 4096)")
        ->capture_default_str();
    command
        ->add_option("--time-limit", c->options.timeLimitSeconds,
                     "Stop with an error after this many seconds of validation (0: no limit)")
        ->capture_default_str();
    command->add_flag("--strict", c->strict, "Exit with status 1 when the mode's rule fails");
    command->add_flag("--quiet", c->quiet, "No progress lines");
    command->callback([c] { c->run(); });
}

}  // namespace svogi::tools
