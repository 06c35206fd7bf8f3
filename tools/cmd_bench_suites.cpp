// The suites of svogi bench, each a subcommand that measures one question and writes its table
// (and JSON) into --out: the stability suite's edge cases, what each skip of the stage plan saves,
// the two voxelizers side by side, and a moving dynamic object's cost and popping. Each prints a
// line per row as it is done, for the long runs.
#include "core/error.hpp"
#include "core/output_files.hpp"
#include "gpu/platform/context.hpp"
#include "tools/bench_commands.hpp"
#include "tools/dynamic_bench.hpp"
#include "tools/number_arguments.hpp"
#include "tools/scene_arguments.hpp"
#include "tools/stability_suite.hpp"
#include "tools/stage_plan_bench.hpp"
#include "tools/voxelizer_bench.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace svogi::tools {

namespace {

namespace fs = std::filesystem;

CLI::Option* addOutOption(CLI::App& command, std::string& out) {
    return command.add_option("--out", out, "Folder of the table")->capture_default_str();
}

// svogi bench stability: the edge cases of tools/stability_suite.hpp, a line per case and
// volume as it is done, then the table in OUT/stability.md; fails when a row fails.
void addStabilityCommand(CLI::App& bench) {
    struct Command {
        StabilityOptions options;
        std::string out = "out/bench";
    };
    auto c = std::make_shared<Command>();
    CLI::App* command = bench.add_subcommand(
        "stability",
        "The stability suite: edge cases of geometry, grid, cones, lights and "
        "emission through both volumes; writes OUT/stability.md, fails when a row does");
    command
        ->add_option("--max-res", c->options.maxResolution,
                     "Largest grid of the grid rows (4, 8, ... up to it)")
        ->check(CLI::Range(4, 1024))
        ->capture_default_str();
    addOutOption(*command, c->out);
    command->callback([c] {
        checkBenchOutput(c->out);
        if (c->options.meshDir.empty())
            c->options.meshDir = (fs::path(SVOGI_SOURCE_DIR) / "data" / "meshes").string();
        auto context = createHeadlessContext();
        int done = 0, failed = 0;
        const std::vector<StabilityRow> rows =
            runStabilitySuite(c->options, [&](const StabilityRow& row) {
                ++done;
                failed += row.passed ? 0 : 1;
                std::printf("[%3d] %-6s %-18s %s: %s\n", done, row.volume.c_str(),
                            row.group.c_str(), row.name.c_str(), row.outcome.c_str());
                std::fflush(stdout);
            });
        const fs::path dir(c->out);
        fs::create_directories(dir);
        const fs::path table = dir / "stability.md";
        writeFileAtomically(table, stabilityTable(rows));
        std::printf("wrote %s (%zu rows, %d failed)\n", table.string().c_str(), rows.size(),
                    failed);
        SVOGI_CHECK(failed == 0, "bench stability: {} of {} rows failed (see {})", failed,
                    rows.size(), table.string());
    });
}

// svogi bench stage-plan: the time and memory each skip of the stage plan saves, a line per
// scenario and volume as it is done, then the table in OUT/stage_plan.md.
void addStagePlanCommand(CLI::App& bench) {
    struct Command {
        StagePlanBenchOptions options;
        std::string out = "out/bench";
    };
    auto c = std::make_shared<Command>();
    CLI::App* command =
        bench.add_subcommand("stage-plan",
                             "The time and memory each skip of the stage plan saves (the full plan "
                             "against the plan, both volumes); writes OUT/stage_plan.md");
    command->add_option("--res", c->options.resolution, "Voxel resolution")->capture_default_str();
    command
        ->add_option("--repeats", c->options.repeats,
                     "Measured frames per scenario and plan, after one warm-up frame")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    addOutOption(*command, c->out);
    command->callback([c] {
        checkBenchOutput(c->out);
        auto context = createHeadlessContext();
        const std::vector<StagePlanBenchRow> rows =
            runStagePlanBench(c->options, [](const StagePlanBenchRow& r) {
                std::printf(
                    "%-6s %-52s full %7.1f ms (voxels %7.1f) %6.2f MiB, with skips %7.1f ms "
                    "(voxels %7.1f) %6.2f MiB\n",
                    r.volume.c_str(), r.skip.c_str(), r.fullMs, r.fullVoxelMs, r.fullMiB,
                    r.skippedMs, r.skippedVoxelMs, r.skippedMiB);
                std::fflush(stdout);
            });
        const fs::path dir(c->out);
        fs::create_directories(dir);
        const fs::path table = dir / "stage_plan.md";
        writeFileAtomically(table, stagePlanTable(rows, c->options));
        std::printf("wrote %s (%zu rows)\n", table.string().c_str(), rows.size());
    });
}

// svogi bench voxelizers: the rasterizer and the compute voxelizer per scene, resolution and
// mode, a line per row as it is done, then the table in OUT/voxelizers.md and .json.
void addVoxelizersCommand(CLI::App& bench) {
    struct Command {
        VoxelizerBenchOptions options;
        std::string out = "out/bench";
        std::string sponza;
    };
    auto c = std::make_shared<Command>();
    CLI::App* command =
        bench.add_subcommand("voxelizers",
                             "The rasterizer and the compute voxelizer side by side per scene, "
                             "resolution and mode: time, voxels, fragments, memory; writes "
                             "OUT/voxelizers.md and .json");
    command->add_option("--scenes", c->options.scenes, "cornell, cornell_bunny, sponza or files")
        ->delimiter(',')
        ->capture_default_str();
    command->add_option("--res", c->options.resolutions, "Voxel resolutions")
        ->delimiter(',')
        ->capture_default_str();
    command->add_option("--repeats", c->options.repeats, "Measured runs, after a warm-up")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    command->add_option("--sponza", c->sponza, "Sponza's glTF (default ../shared/scenes/sponza)");
    addOutOption(*command, c->out);
    command->callback([c] {
        checkBenchOutput(c->out, c->sponza);
        c->options.sponzaPath = benchSponzaPath(c->sponza);
        auto context = createHeadlessContext();
        const std::vector<VoxelizerBenchRow> rows =
            runVoxelizerBench(c->options, [](const VoxelizerBenchRow& r) {
                std::printf(
                    "%-14s %4d^3 %-12s %-7s dense %8.1f ms, fragments %8.1f ms: %llu voxels, "
                    "%llu fragments\n",
                    r.scene.c_str(), r.resolution, r.mode.c_str(), r.method.c_str(), r.denseMs,
                    r.fragmentsMs, r.voxels, r.fragments);
                std::fflush(stdout);
            });
        const fs::path dir(c->out);
        fs::create_directories(dir);
        const fs::path table = dir / "voxelizers.md";
        writeFileAtomically(table, voxelizerTable(rows, c->options));
        writeFileAtomically(dir / "voxelizers.json", voxelizerJson(rows, c->options));
        std::printf("wrote %s and voxelizers.json (%zu rows)\n", table.string().c_str(),
                    rows.size());
    });
}

// svogi bench dynamic: the per-frame cost of a moving dynamic object, partial against full
// update, both volumes, and the motion rows (how gradually the light changes as the Cornell
// box's short block moves in 1/8-voxel steps), a line per row as it is done, then
// OUT/dynamic.md and .json.
void addDynamicCommand(CLI::App& bench) {
    struct Command {
        DynamicBenchOptions options;
        std::string out = "out/bench";
        std::string sponza;
        std::string size;
        bool motionOnly = false;
        bool noMotion = false;
        bool saveImages = false;
        CLI::Option* resOption = nullptr;
    };
    auto c = std::make_shared<Command>();
    CLI::App* command = bench.add_subcommand(
        "dynamic",
        "A moving dynamic object's per-frame cost, partial against full update, "
        "both volumes, and how gradually the light changes as the Cornell box's "
        "short block moves in 1/8-voxel steps; writes OUT/dynamic.md and .json");
    command->add_option("--scenes", c->options.scenes, "Scenes of the cost rows")
        ->delimiter(',')
        ->capture_default_str();
    c->resOption =
        command->add_option("--res", c->options.resolutions, "Resolutions (the motion rows: 64)")
            ->delimiter(',')
            ->capture_default_str();
    command->add_option("--volumes", c->options.volumes, "dense, octree")
        ->delimiter(',')
        ->capture_default_str();
    command->add_option("--frames", c->options.frames, "Moved frames per cost row")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    command->add_option("--size", c->size, "Square image size NxN (default 128x128)");
    command->add_flag("--save-images", c->saveImages,
                      "Also write the motion rows' frames and masks to OUT/motion_frames");
    command->add_flag("--motion-only", c->motionOnly,
                      "Only the motion rows (docs/dynamic_objects.md)");
    command->add_flag("--no-motion", c->noMotion, "Leave out the motion rows");
    command->add_flag("!--no-interleaved-cones", c->options.interleavedCones,
                      "Every pixel traces the same diffuse cone set");
    command
        ->add_option("--temporal-history", c->options.temporalHistory,
                     "The motion rows run without temporal accumulation and with this share of "
                     "the last frame's light kept (0: only without; svogi render "
                     "--temporal-history)")
        ->check(finiteFloat())
        ->capture_default_str();
    command->add_option("--sponza", c->sponza, "Sponza's glTF (default ../shared/scenes/sponza)");
    addOutOption(*command, c->out);
    command->callback([c] {
        checkBenchOutput(c->out, c->sponza);
        DynamicBenchOptions& o = c->options;
        SVOGI_CHECK(!(c->motionOnly && c->noMotion),
                    "bench dynamic: --motion-only and --no-motion leave nothing to measure");
        SVOGI_CHECK(o.temporalHistory >= 0.0f && o.temporalHistory < 1.0f,
                    "bench dynamic: --temporal-history {} must be in [0, 1)", o.temporalHistory);
        if (c->resOption->count() > 0)
            o.motionResolutions = o.resolutions;
        if (!c->size.empty()) {
            const auto [width, height] = parseImageSize(c->size);
            SVOGI_CHECK(width == height, "bench dynamic: --size {} is not square", c->size);
            o.imageSize = width;
        }
        o.sponzaPath = benchSponzaPath(c->sponza);
        o.cost = !c->motionOnly;
        o.motion = !c->noMotion;
        const fs::path dir(c->out);
        if (c->saveImages)
            o.motionFramesDir = (dir / "motion_frames").string();
        auto context = createHeadlessContext();
        const std::vector<DynamicBenchRow> rows = runDynamicBench(o, [](const DynamicBenchRow& r) {
            std::printf(
                "%-8s %4d^3 %-6s %-7s voxels %8.1f ms, light %8.1f ms, frame %8.1f ms, "
                "%7.2f MiB (kept %6.2f), vs full %.1e\n",
                r.scene.c_str(), r.resolution, r.volume.c_str(), r.update.c_str(), r.voxelMs,
                r.lightMs, r.frameMs, r.mib, r.keptMiB, r.differenceFromFull);
            std::fflush(stdout);
        });
        const std::vector<DynamicMotionRow> motionRows =
            runDynamicMotion(o, [](const DynamicMotionRow& r) {
                const MotionMetrics& m = r.metrics;
                std::printf(
                    "motion %-8s %4d^3 %-6s %s, history %.3g: path ratio %s, p99 step %.2f%%, "
                    "max step %.1f%% of the image mean (%zu of %zu static pixels change)%s%s\n",
                    r.scene.c_str(), r.resolution, r.volume.c_str(),
                    r.interleavedCones ? "interleaved cones" : "shared cones",
                    static_cast<double>(r.temporalHistory),
                    m.pathRatio ? fmt::format("{:.3f}", *m.pathRatio).c_str() : "-",
                    100.0 * m.p99Step, 100.0 * m.maxStep, m.changingPixels, m.staticPixels,
                    m.note.empty() ? "" : "; ", m.note.c_str());
                std::fflush(stdout);
            });
        fs::create_directories(dir);
        const fs::path table = dir / "dynamic.md";
        writeFileAtomically(table, dynamicTable(rows, motionRows, o));
        writeFileAtomically(dir / "dynamic.json", dynamicJson(rows, motionRows, o));
        std::printf("wrote %s and dynamic.json (%zu rows, %zu motion rows)\n",
                    table.string().c_str(), rows.size(), motionRows.size());
    });
}

}  // namespace

void addBenchSuiteCommands(CLI::App& bench) {
    addStabilityCommand(bench);
    addStagePlanCommand(bench);
    addVoxelizersCommand(bench);
    addDynamicCommand(bench);
}

}  // namespace svogi::tools
