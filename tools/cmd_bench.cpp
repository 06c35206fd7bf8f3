// svogi bench matrix: the octree against the dense baseline over a matrix of cells (tools/
// bench_matrix.hpp), with `bench list-cells` and `bench summarize` beside it; `svogi bench`
// itself only holds the modes (tools/bench_commands.hpp). Each cell renders warm-up frames, then
// `repeats` full frames in one process, every stage bracketed by glFinish and a steady clock
// (GpuTimer's bench mode, with the GPU timer queries beside it), and writes its own JSON record:
// the median and spread of every stage, of the static build, the relight and the trace, and of the
// frame; memory per structure; occupancy (voxels, nodes, bricks, fragments); the device and the
// commit. A run of several cells (or `bench summarize`) also writes summary.md and summary.csv over
// every record in the folder; tools/bench_plots.py draws the plots.
#include "core/compare/image_metrics.hpp"
#include "core/compare/sample_statistics.hpp"
#include "core/error.hpp"
#include "core/io/image.hpp"
#include "core/io/mitsuba_export.hpp"
#include "core/output_files.hpp"
#include "core/scene/scene_lighting.hpp"
#include "core/stage_names.hpp"
#include "gpu/dense/dense_frame_volume.hpp"
#include "gpu/frame/frame_aovs.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/platform/context.hpp"
#include "gpu/platform/device_info.hpp"
#include "tools/bench_commands.hpp"
#include "tools/bench_matrix.hpp"
#include "tools/bench_scale.hpp"
#include "tools/bench_summary.hpp"
#include "tools/commands.hpp"
#include "tools/scene_arguments.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>

#include <unistd.h>

namespace svogi::tools {

namespace {

namespace fs = std::filesystem;

struct BenchCommand {
    BenchMatrixOptions matrix;
    std::string size = "256x256";
    bool gpu = false;
    bool variations = true;
    std::vector<int> cells;  // empty: all
    nlohmann::json sweep;    // what every record of this sweep shares (bench_summary.hpp)
    nlohmann::json host;     // where this run's records are made (hostRecord)
    int warmup = 1;
    int repeats = 3;
    std::string out = "out/bench";
    std::string sponza;
    bool saveImages = false;
    /// bench scale: a cell a volume refuses (svogi::Error) is kept in scale.json and the sweep
    /// goes on (tools/bench_scale.hpp); the matrix stops at the first error.
    bool scale = false;
    double memoryBudgetMiB = 0.0;  ///< 0: the default budget (RenderOptions)
    // Options the --gpu preset must not override when given.
    CLI::Option* resOption = nullptr;
    CLI::Option* sizeOption = nullptr;
    CLI::Option* repeatsOption = nullptr;
    CLI::Option* variationResOption = nullptr;

    /// The matrix the options describe (--gpu's preset applied).
    std::vector<BenchCell> cellsOfMatrix();
    void run();
};

std::string gitCommit() {
    const std::string command = fmt::format(
        "git -C '{}' describe --always --dirty --abbrev=12 2>/dev/null", SVOGI_SOURCE_DIR);
    std::string out;
    if (FILE* pipe = ::popen(command.c_str(), "r")) {
        std::array<char, 128> buffer{};
        while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr)
            out += buffer.data();
        ::pclose(pipe);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r'))
        out.pop_back();
    return out.empty() ? "unknown" : out;
}

// The machine a record was made on, and its scheduler job: a Slurm array task as
// "ARRAYJOB_TASK", another Slurm job by its id, else empty (bench/slurm_matrix.sh).
nlohmann::json hostRecord() {
    std::array<char, 256> name{};
    if (::gethostname(name.data(), name.size() - 1) != 0)
        name[0] = '\0';
    const auto env = [](const char* key) {
        const char* value = std::getenv(key);
        return std::string(value != nullptr ? value : "");
    };
    std::string job = env("SLURM_JOB_ID");
    if (!env("SLURM_ARRAY_JOB_ID").empty() && !env("SLURM_ARRAY_TASK_ID").empty())
        job = env("SLURM_ARRAY_JOB_ID") + "_" + env("SLURM_ARRAY_TASK_ID");
    return {{"name", name[0] != '\0' ? std::string(name.data()) : std::string("unknown")},
            {"job", job}};
}

// Voxels the volume holds: octree leaves, or dense voxels with non-zero opacity.
std::size_t occupiedVoxels(const RenderPipeline& p, const nlohmann::json& report) {
    if (report["volume"].contains("occupied_leaves"))
        return report["volume"]["occupied_leaves"].get<std::size_t>();
    const std::vector<std::uint8_t> albedo =
        denseVolumeOf(p.frameVolume())
            .albedo.downloadValues<std::uint8_t>(GL_RGBA, GL_UNSIGNED_BYTE);
    std::size_t occupied = 0;
    for (std::size_t i = 3; i < albedo.size(); i += 4)
        occupied += albedo[i] != 0 ? 1 : 0;
    return occupied;
}

// --save-images: the measured frame (gi) and the direct and indirect terms alone, as EXR beside
// the record, for tools/error_vs_time.py. A mode change re-runs only the G-buffer and the cone
// trace (the voxels are those of the measured frame).
nlohmann::json saveTermImages(RenderPipeline& pipeline, const Image& gi, const fs::path& dir,
                              int index) {
    nlohmann::json files = nlohmann::json::object();
    const auto save = [&](const char* term, const Image& image) {
        const std::string name = fmt::format("cell_{:04d}_{}.exr", index, term);
        writeImage(dir / name, image);
        files[term] = name;
    };
    save("gi", gi);
    save("direct", renderTerm(pipeline, ConeTraceMode::Direct));
    save("indirect", renderTerm(pipeline, ConeTraceMode::Indirect));
    return files;
}

// --save-images: each scene of the run once as a Mitsuba 3 scene (OUT/mitsuba/NAME), with the
// cells' camera and image size, so that tools/error_vs_time.py renders the reference of exactly
// the scene the cells rendered.
void exportBenchScenes(const std::vector<BenchCell>& cells, const BenchCommand& c) {
    std::set<std::string> done;
    for (const BenchCell& cell : cells) {
        if (!done.insert(cell.scene).second)
            continue;
        const Scene scene = loadBenchScene(cell.scene, SVOGI_SOURCE_DIR, c.sponza);
        const fs::path folder = fs::path(c.out) / "mitsuba" / fs::path(cell.scene).stem();
        const MitsubaExportResult r =
            writeMitsubaScene(scene, folder, {.width = cell.width, .height = cell.height});
        std::printf("wrote %s (%d meshes, %d emitters)\n", r.sceneFile.string().c_str(), r.meshes,
                    r.emitters);
    }
}

nlohmann::json runCell(const BenchCell& cell, const BenchCommand& c, const nlohmann::json& device,
                       const std::string& commit) {
    const Scene scene = loadBenchScene(cell.scene, SVOGI_SOURCE_DIR, c.sponza);
    RenderOptions o;
    o.volume = parseVolumeKind(cell.volume);
    o.resolution = cell.resolution;
    o.width = cell.width;
    o.height = cell.height;
    o.mip.anisotropic = cell.anisotropic;
    o.cone.diffuseCones = cell.cones;
    o.cone.diffuseApertureDeg = cell.apertureDeg;
    o.cone.stepFactor = cell.stepFactor;
    o.cone.directShadows = parseDirectShadows(cell.shadows);
    o.brickFormat = cell.brickFormat;
    o.memoryBudgetBytes = static_cast<std::size_t>(c.memoryBudgetMiB * 1048576.0);
    o.validate();
    RenderPipeline pipeline(scene, o);
    GpuTimer& timer = pipeline.timer();
    timer.setFinishBrackets(true);

    std::map<std::string, std::vector<double>> wall, gpuMs;
    std::map<std::string, std::uint64_t> gpuSamples;
    std::vector<double> frame, staticBuild, relight, trace;
    for (int r = 0; r < c.warmup + c.repeats; ++r) {
        timer.reset();
        pipeline.markGeometryChanged();  // every frame is a full one: build, relight, trace
        glFinish();
        const auto t0 = std::chrono::steady_clock::now();
        pipeline.renderFrame();
        glFinish();
        const double frameMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        timer.collect(true);
        if (frameMs > 10000.0) {  // a large grid on llvmpipe: minutes per cell
            std::printf("  cell %d: frame %d of %d took %.1f s\n", cell.index, r + 1,
                        c.warmup + c.repeats, frameMs / 1000.0);
            std::fflush(stdout);
        }
        if (r < c.warmup)
            continue;  // shader compilation at first use, caches, allocation
        frame.push_back(frameMs);
        double s = 0.0, l = 0.0, t = 0.0;
        for (const StageTiming& st : timer.results()) {
            wall[st.stage].push_back(st.cpuMsTotal);
            gpuMs[st.stage].push_back(st.gpuMsTotal);
            gpuSamples[st.stage] += st.samples;
            // The groups of core/stage_names.hpp. The relight is what a moved light costs the
            // volume, injection and filtering; the shadow maps it also needs are the same for
            // both volumes and stay a stage of their own.
            const StageGroup group = stageGroup(st.stage);
            s += group == StageGroup::Voxels ? st.cpuMsTotal : 0.0;
            l += group == StageGroup::Light ? st.cpuMsTotal : 0.0;
            t += group == StageGroup::Trace ? st.cpuMsTotal : 0.0;
        }
        staticBuild.push_back(s);
        relight.push_back(l);
        trace.push_back(t);
    }

    nlohmann::json report = pipeline.report();
    nlohmann::json stages = nlohmann::json::object();
    for (const auto& [name, samples] : wall) {
        stages[name] = {{"wall_ms", summarize(samples).toJson()},
                        {"gpu_ms", summarize(gpuMs[name]).toJson()},
                        {"gpu_samples", gpuSamples[name]}};
    }
    const std::size_t voxelBytes = pipeline.frameVolume().voxelStructureBytes();
    const std::size_t totalBytes = pipeline.memoryTotalBytes();
    const std::size_t occupied = occupiedVoxels(pipeline, report);
    nlohmann::json occupancy = {{"occupied_voxels", occupied}};
    const nlohmann::json& volume = report["volume"];
    for (const char* key : {"fragments", "nodes_per_level", "tiles", "leaf_slots"})
        if (volume.contains(key))
            occupancy[key] = volume[key];
    if (volume.contains("nodes_per_level")) {
        std::size_t nodes = 0;
        for (const auto& n : volume["nodes_per_level"])
            nodes += n.get<std::size_t>();
        occupancy["nodes"] = nodes;
        occupancy["bricks"] = nodes;  // one 3x3x3 brick per node slot
    }

    const Image image = pipeline.readImage();
    const glm::dvec3 mean = meanRgb(image);
    nlohmann::json images = nlohmann::json::object();
    if (c.saveImages)
        images = saveTermImages(pipeline, image, fs::path(c.out), cell.index);

    return {{"schema", kCellSchema},
            {"cell", cell.toJson()},
            {"device", device},
            {"commit", commit},
            {"host", c.host},
            {"sweep", c.sweep},
            {"warmup_frames", c.warmup},
            {"repeats", c.repeats},
            {"timing",
             "each stage bracketed by glFinish and a steady clock (wall_ms); GPU "
             "timer queries beside it (gpu_ms; llvmpipe's miss compute dispatches)"},
            {"stages", stages},
            {"static_build_ms", summarize(staticBuild).toJson()},
            {"relight_ms", summarize(relight).toJson()},
            {"trace_ms", summarize(trace).toJson()},
            {"frame_ms", summarize(frame).toJson()},
            {"memory_bytes", report["memory_bytes"]},
            {"voxel_structure_bytes", voxelBytes},
            {"total_bytes", totalBytes},
            {"bytes_per_occupied_voxel",
             occupied > 0
                 ? nlohmann::json(static_cast<double>(voxelBytes) / static_cast<double>(occupied))
                 : nlohmann::json(nullptr)},
            {"occupancy", occupancy},
            {"stage_plan", report["stage_plan"]},
            {"image_mean_rgb", {mean.x, mean.y, mean.z}},
            {"images", images},
            {"options", report["options"]}};
}

fs::path cellPath(const fs::path& dir, int index) {
    return dir / fmt::format("cell_{:04d}.json", index);
}

std::vector<BenchCell> BenchCommand::cellsOfMatrix() {
    if (gpu) {
        // For an NVIDIA machine (bench/README.md): larger grids and images, more repeats;
        // options given on the command line keep their values.
        if (resOption->count() == 0)
            matrix.resolutions = {128, 256, 512, 1024};
        if (variationResOption->count() == 0)
            matrix.variationResolution = 256;
        if (sizeOption->count() == 0)
            size = "1920x1080";
        if (repeatsOption != nullptr && repeatsOption->count() == 0)
            repeats = 5;
    }
    std::tie(matrix.width, matrix.height) = parseImageSize(size);
    if (!variations)
        matrix.variationScenes.clear();
    return benchMatrix(matrix);
}

void BenchCommand::run() {
    // The output folder is checked before any work (docs/usage.md, "Outputs"); each file in it is
    // written whole as it is done, so that a long run that fails keeps the cells it finished.
    checkBenchOutput(out, sponza);
    sponza = benchSponzaPath(sponza);
    const std::vector<BenchCell> all = cellsOfMatrix();
    sweep = {{"matrix", matrix.toJson()}, {"cells", all.size()}};
    host = hostRecord();
    SVOGI_CHECK(warmup >= 0 && repeats >= 1 && repeats <= 1000,
                "bench matrix: --warmup {} and --repeats {}: need warmup >= 0 and 1 to 1000 "
                "repeats",
                warmup, repeats);
    std::vector<BenchCell> chosen;
    for (int k : cells) {
        SVOGI_CHECK(k >= 0 && k < static_cast<int>(all.size()),
                    "--cell {}: the matrix has cells 0 to {}", k, all.size() - 1);
        chosen.push_back(all[static_cast<std::size_t>(k)]);
    }
    if (cells.empty())
        chosen = all;

    const fs::path dir(out);
    fs::create_directories(dir);
    if (saveImages)
        exportBenchScenes(chosen, *this);
    auto context = createHeadlessContext();
    const nlohmann::json device = toJson(queryDeviceInfo(*context));
    const std::string commit = gitCommit();
    spdlog::set_level(spdlog::level::warn);  // the stage log of every first frame is noise here
    const auto start = std::chrono::steady_clock::now();
    std::vector<ScaleOutcome> outcomes;
    for (std::size_t i = 0; i < chosen.size(); ++i) {
        const BenchCell& cell = chosen[i];
        nlohmann::json record;
        try {
            record = runCell(cell, *this, device, commit);
        } catch (const Error& e) {
            if (!scale)
                throw;
            // Where a volume stops is a result of the sweep: kept with its reason.
            outcomes.push_back({cell, {}, e.what()});
            std::printf("[%zu/%zu] cell %d %s: refused: %s\n", i + 1, chosen.size(), cell.index,
                        cell.label().c_str(), e.what());
            std::fflush(stdout);
            continue;
        }
        const fs::path path = cellPath(dir, cell.index);
        outcomes.push_back({cell, path.filename().string(), {}});
        writeFileAtomically(path, record.dump(2) + "\n");
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf(
            "[%zu/%zu] cell %d %s: frame %.1f ms (static %.1f, relight %.1f, trace %.1f), "
            "%.1f MiB voxels; %.0f s so far\n",
            i + 1, chosen.size(), cell.index, cell.label().c_str(),
            recordMedian(record, "frame_ms"), recordMedian(record, "static_build_ms"),
            recordMedian(record, "relight_ms"), recordMedian(record, "trace_ms"),
            static_cast<double>(record["voxel_structure_bytes"].get<std::size_t>()) / 1048576.0,
            elapsed);
        std::fflush(stdout);
    }
    if (scale) {
        const Scene scene = loadBenchScene(chosen.front().scene, SVOGI_SOURCE_DIR, sponza);
        const fs::path index = dir / "scale.json";
        writeFileAtomically(
            index, scaleIndex(outcomes, hasVoxelEmission(scene), device, commit).dump(2) + "\n");
        const auto ran = std::count_if(outcomes.begin(), outcomes.end(),
                                       [](const ScaleOutcome& o) { return o.refusal.empty(); });
        std::printf("wrote %s (%zu cells: %zu ran, %zu refused)\n", index.string().c_str(),
                    outcomes.size(), static_cast<std::size_t>(ran),
                    outcomes.size() - static_cast<std::size_t>(ran));
        SVOGI_CHECK(ran > 0, "bench scale: every cell was refused (see {})", index.string());
        if (ran > 1)
            writeSummary(dir, {dir});
        return;
    }
    if (chosen.size() > 1)
        writeSummary(dir, {dir});
}

// The options that say which cells the matrix has, for `bench matrix` and `bench list-cells`.
void addMatrixOptions(CLI::App& command, BenchCommand& c) {
    command
        .add_option("--scenes", c.matrix.scenes, "cornell, cornell_bunny, sponza or scene files")
        ->delimiter(',')
        ->capture_default_str();
    c.resOption = command.add_option("--res", c.matrix.resolutions, "Voxel resolutions")
                      ->delimiter(',')
                      ->capture_default_str();
    command.add_option("--volumes", c.matrix.volumes, "dense, octree")
        ->delimiter(',')
        ->capture_default_str();
    command.add_option("--filtering", c.matrix.filterings, "anisotropic, isotropic")
        ->delimiter(',')
        ->capture_default_str();
    command
        .add_option("--variation-scenes", c.matrix.variationScenes,
                    "Scenes of the one-at-a-time quality variations")
        ->delimiter(',')
        ->capture_default_str();
    c.variationResOption = command
                               .add_option("--variation-res", c.matrix.variationResolution,
                                           "Resolution of the quality variations")
                               ->capture_default_str();
    command.add_flag("!--no-variations", c.variations, "Leave out the quality variations");
    command
        .add_option("--brick-formats", c.matrix.brickFormats,
                    "The octree cells' brick formats, rgba16f or compact (docs/octree.md, "
                    "\"Brick formats\"): each octree cell once per format, the others' after the "
                    "first's")
        ->delimiter(',')
        ->capture_default_str();
    c.sizeOption =
        command.add_option("--size", c.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    command.add_flag("--gpu", c.gpu,
                     "The GPU matrix: resolutions 128 to 1024 (variations at 256), 1920x1080, 5 "
                     "repeats, unless --res, --variation-res, --size or --repeats are given");
}

// svogi bench scale: one scene over a run of resolutions, as matrix cells with no variations
// (tools/bench_scale.hpp).
void addScaleCommand(CLI::App& bench) {
    auto c = std::make_shared<BenchCommand>();
    c->scale = true;
    c->out = "out/bench_scale";
    c->matrix.resolutions = {64, 128, 256, 512, 1024, 2048};
    c->matrix.variationScenes.clear();  // scene, filtering and brick format: set in the callback
    auto scene = std::make_shared<std::string>("sponza");
    auto filtering = std::make_shared<std::string>("anisotropic");
    auto brickFormat = std::make_shared<std::string>("rgba16f");
    CLI::App* command = bench.add_subcommand(
        "scale",
        "The scale curve: one scene from small grids to past where the volumes stop, octree "
        "and dense volume: bytes, bytes per occupied voxel, build, relight and trace per "
        "resolution (cell records, and scale.json with the refused cells and the dense "
        "volume's bytes computed); tools/scale_curve.py draws it");
    command->add_option("--scene", *scene, "cornell, cornell_bunny, sponza or a scene file")
        ->capture_default_str();
    command->add_option("--res", c->matrix.resolutions, "Voxel resolutions")
        ->delimiter(',')
        ->capture_default_str();
    command->add_option("--volumes", c->matrix.volumes, "dense, octree")
        ->delimiter(',')
        ->capture_default_str();
    command->add_option("--filtering", *filtering, "anisotropic or isotropic")
        ->capture_default_str();
    command->add_option("--brick-format", *brickFormat, "The octree's bricks: rgba16f or compact")
        ->capture_default_str();
    command->add_option("--size", c->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    command->add_option("--warmup", c->warmup, "Warm-up frames per cell")->capture_default_str();
    command->add_option("--repeats", c->repeats, "Measured frames per cell")->capture_default_str();
    command
        ->add_option("--memory-budget", c->memoryBudgetMiB,
                     "MiB a volume may allocate (0: the default, 4096); a cell over it is "
                     "refused and kept in scale.json")
        ->check(CLI::Range(0.0, 1048576.0))
        ->capture_default_str();
    command->add_option("--out", c->out, "Folder of the cell records and scale.json")
        ->capture_default_str();
    command->add_option("--sponza", c->sponza, "Sponza's glTF (default ../shared/scenes/sponza)");
    command->add_flag("--save-images", c->saveImages,
                      "Also write each cell's gi, direct and indirect images (EXR) and the "
                      "scene as a Mitsuba 3 scene, for tools/error_vs_time.py");
    command->callback([c, scene, filtering, brickFormat] {
        c->matrix.scenes = {*scene};
        c->matrix.filterings = {*filtering};
        c->matrix.brickFormats = {*brickFormat};
        c->run();
    });
}

}  // namespace

std::string benchSponzaPath(const std::string& given) {
    if (!given.empty())
        return given;
    return (fs::path(SVOGI_SOURCE_DIR) / ".." / "shared" / "scenes" / "sponza" / "sponza.gltf")
        .lexically_normal()
        .string();
}

void checkBenchOutput(const std::string& out, const std::string& input) {
    OutputPlan outputs;
    outputs.addOutputFolder("--out", out);
    outputs.addInput(input);
    outputs.check();
}

void addBenchMatrixCommands(CLI::App& bench) {
    auto c = std::make_shared<BenchCommand>();
    CLI::App* matrix = bench.add_subcommand(
        "matrix",
        "The octree against the dense volume over a matrix of cells: one JSON record "
        "per cell, and summary.md and summary.csv over them");
    addMatrixOptions(*matrix, *c);
    matrix->add_option("--cell", c->cells, "Run only these cells (repeatable, or K1,K2)")
        ->delimiter(',');
    matrix->add_option("--warmup", c->warmup, "Warm-up frames per cell")->capture_default_str();
    c->repeatsOption = matrix->add_option("--repeats", c->repeats, "Measured frames per cell")
                           ->capture_default_str();
    matrix->add_option("--out", c->out, "Folder of the cell records and the summary")
        ->capture_default_str();
    matrix->add_option("--sponza", c->sponza, "Sponza's glTF (default ../shared/scenes/sponza)");
    matrix->add_flag("--save-images", c->saveImages,
                     "Also write each cell's gi, direct and indirect images (EXR) and each "
                     "scene as a Mitsuba 3 scene (OUT/mitsuba/NAME), for tools/error_vs_time.py");
    matrix->callback([c] { c->run(); });
    addScaleCommand(bench);

    auto list = std::make_shared<BenchCommand>();
    CLI::App* listCells =
        bench.add_subcommand("list-cells",
                             "Print the matrix's cells (index and label), each one job of "
                             "`bench matrix --cell K`");
    addMatrixOptions(*listCells, *list);
    listCells->callback([list] {
        for (const BenchCell& cell : list->cellsOfMatrix())
            std::printf("%d\t%s\n", cell.index, cell.label().c_str());
    });

    auto out = std::make_shared<std::string>("out/bench");
    auto from = std::make_shared<std::vector<std::string>>();
    CLI::App* summarize = bench.add_subcommand(
        "summarize",
        "Write summary.md and summary.csv into --out from the cell records of one sweep, in "
        "--out or merged from the --from folders (of many jobs or hosts)");
    summarize
        ->add_option("--out", *out, "Folder of the summary (and of the records, without --from)")
        ->capture_default_str();
    summarize->add_option("--from", *from,
                          "Folder of cell records to merge (repeatable); records of another "
                          "commit, other settings or another device are refused");
    summarize->callback([out, from] {
        std::vector<fs::path> folders(from->begin(), from->end());
        if (folders.empty())
            folders.push_back(*out);
        writeSummary(fs::path(*out), folders);
    });
}

void addBenchCommand(CLI::App& app) {
    CLI::App* bench = app.add_subcommand(
        "bench",
        "Benchmarks: the octree against the dense volume over a matrix of cells "
        "(bench matrix) and the suites; svogi bench MODE --help lists a mode's options");
    bench->require_subcommand(1);
    addBenchMatrixCommands(*bench);
    addBenchSuiteCommands(*bench);
}

}  // namespace svogi::tools
