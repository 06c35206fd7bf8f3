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
#include "core/stage_names.hpp"
#include "gpu/dense/dense_frame_volume.hpp"
#include "gpu/frame/frame_aovs.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/platform/context.hpp"
#include "gpu/platform/device_info.hpp"
#include "tools/bench_commands.hpp"
#include "tools/bench_matrix.hpp"
#include "tools/commands.hpp"
#include "tools/scene_arguments.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace svogi::tools {

namespace {

namespace fs = std::filesystem;

constexpr const char* kCellSchema = "svogi-bench-cell/1";

struct BenchCommand {
    BenchMatrixOptions matrix;
    std::string size = "256x256";
    bool gpu = false;
    bool variations = true;
    std::vector<int> cells;  // empty: all
    int warmup = 1;
    int repeats = 3;
    std::string out = "out/bench";
    std::string sponza;
    bool saveImages = false;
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
    std::size_t voxelBytes = 0, totalBytes = 0;
    for (const auto& [name, bytes] : report["memory_bytes"].items()) {
        totalBytes += bytes.get<std::size_t>();
        if (name == "dense_volume" || name == "voxelize_accumulator" || name == "octree_volume" ||
            name == "octree_inject")
            voxelBytes += bytes.get<std::size_t>();
    }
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

double median(const nlohmann::json& record, const char* key) {
    return record[key]["median"].get<double>();
}

// summary.md and summary.csv over every cell record in `dir`.
void writeSummary(const fs::path& dir) {
    SVOGI_CHECK(fs::is_directory(dir), "bench: {} is not a folder of cell records", dir.string());
    std::vector<nlohmann::json> records;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (!name.starts_with("cell_") || entry.path().extension() != ".json")
            continue;
        std::ifstream f(entry.path());
        nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
        SVOGI_CHECK(!j.is_discarded() && j.value("schema", "") == kCellSchema,
                    "bench: {} is not a {} record", entry.path().string(), kCellSchema);
        records.push_back(std::move(j));
    }
    SVOGI_CHECK(!records.empty(), "bench: no cell records in {}", dir.string());
    std::sort(records.begin(), records.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
        return a["cell"]["index"].get<int>() < b["cell"]["index"].get<int>();
    });

    std::ostringstream csv;
    csv << "index,scene,resolution,volume,filtering,setting,width,height,frame_ms,frame_p25,"
           "frame_p75,static_build_ms,relight_ms,trace_ms,voxel_structure_bytes,total_bytes,"
           "bytes_per_occupied_voxel,occupied_voxels,mean_r,mean_g,mean_b,device,commit\n";
    for (const auto& r : records) {
        const auto& c = r["cell"];
        csv << fmt::format(
            "{},{},{},{},{},{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{},{},{},{},{:.6f},"
            "{:.6f},{:.6f},\"{}\",{}\n",
            c["index"].get<int>(), c["scene"].get<std::string>(), c["resolution"].get<int>(),
            c["volume"].get<std::string>(), c["filtering"].get<std::string>(),
            c["setting"].get<std::string>(), c["width"].get<int>(), c["height"].get<int>(),
            median(r, "frame_ms"), r["frame_ms"]["p25"].get<double>(),
            r["frame_ms"]["p75"].get<double>(), median(r, "static_build_ms"),
            median(r, "relight_ms"), median(r, "trace_ms"),
            r["voxel_structure_bytes"].get<std::size_t>(), r["total_bytes"].get<std::size_t>(),
            r["bytes_per_occupied_voxel"].is_null()
                ? std::string()
                : fmt::format("{:.1f}", r["bytes_per_occupied_voxel"].get<double>()),
            r["occupancy"]["occupied_voxels"].get<std::size_t>(),
            r["image_mean_rgb"][0].get<double>(), r["image_mean_rgb"][1].get<double>(),
            r["image_mean_rgb"][2].get<double>(), r["device"]["renderer"].get<std::string>(),
            r["commit"].get<std::string>());
    }

    std::ostringstream md;
    const nlohmann::json& first = records.front();
    md << fmt::format(
        "# svogi bench\n\nDevice: {} ({}); commit {}; {} warm-up frame(s), {} repeats per cell; "
        "times are medians in ms of glFinish-bracketed wall time [p25, p75].\n\n",
        first["device"]["renderer"].get<std::string>(),
        first["device"]["version"].get<std::string>(), first["commit"].get<std::string>(),
        first["warmup_frames"].get<int>(), first["repeats"].get<int>());
    md << "## Cells\n\n| # | scene | res | volume | filtering | setting | static build | relight "
          "| trace | frame | voxel MiB | B / occupied voxel |\n|---|---|---|---|---|---|---|---|---"
          "|---|---|---|\n";
    for (const auto& r : records) {
        const auto& c = r["cell"];
        md << fmt::format(
            "| {} | {} | {} | {} | {} | {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} [{:.1f}, {:.1f}] | "
            "{:.1f} | {} |\n",
            c["index"].get<int>(), c["scene"].get<std::string>(), c["resolution"].get<int>(),
            c["volume"].get<std::string>(), c["filtering"].get<std::string>(),
            c["setting"].get<std::string>(), median(r, "static_build_ms"), median(r, "relight_ms"),
            median(r, "trace_ms"), median(r, "frame_ms"), r["frame_ms"]["p25"].get<double>(),
            r["frame_ms"]["p75"].get<double>(),
            static_cast<double>(r["voxel_structure_bytes"].get<std::size_t>()) / 1048576.0,
            r["bytes_per_occupied_voxel"].is_null()
                ? std::string("-")
                : fmt::format("{:.0f}", r["bytes_per_occupied_voxel"].get<double>()));
    }

    // Octree over dense, same scene, resolution, setting and filtering: the same features.
    md << "\n## Octree / dense, same run\n\nRatios of medians (the octree over the dense volume "
          "with the same filtering); below 1: the octree is cheaper.\n\n| scene | res | "
          "setting | filtering | static build | relight | trace | frame | voxel memory "
          "|\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& oct : records) {
        const auto& oc = oct["cell"];
        if (oc["volume"] != "octree")
            continue;
        for (const auto& den : records) {
            const auto& dc = den["cell"];
            if (dc["volume"] != "dense" || dc["scene"] != oc["scene"] ||
                dc["resolution"] != oc["resolution"] || dc["setting"] != oc["setting"] ||
                dc["filtering"] != oc["filtering"])
                continue;
            auto ratio = [&](const char* key) {
                const double d = median(den, key);
                return d > 0.0 ? fmt::format("{:.2f}", median(oct, key) / d) : std::string("-");
            };
            md << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {:.2f} |\n",
                              oc["scene"].get<std::string>(), oc["resolution"].get<int>(),
                              oc["setting"].get<std::string>(), dc["filtering"].get<std::string>(),
                              ratio("static_build_ms"), ratio("relight_ms"), ratio("trace_ms"),
                              ratio("frame_ms"),
                              static_cast<double>(oct["voxel_structure_bytes"].get<std::size_t>()) /
                                  static_cast<double>(std::max<std::size_t>(
                                      den["voxel_structure_bytes"].get<std::size_t>(), 1)));
        }
    }
    OutputFiles files;  // both or neither
    files.write(dir / "summary.csv", csv.str());
    files.write(dir / "summary.md", md.str());
    files.commit();
    std::printf("wrote %s and %s (%zu cells)\n", (dir / "summary.md").string().c_str(),
                (dir / "summary.csv").string().c_str(), records.size());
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
    for (std::size_t i = 0; i < chosen.size(); ++i) {
        const BenchCell& cell = chosen[i];
        const nlohmann::json record = runCell(cell, *this, device, commit);
        const fs::path path = cellPath(dir, cell.index);
        writeFileAtomically(path, record.dump(2) + "\n");
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf(
            "[%zu/%zu] cell %d %s: frame %.1f ms (static %.1f, relight %.1f, trace %.1f), "
            "%.1f MiB voxels; %.0f s so far\n",
            i + 1, chosen.size(), cell.index, cell.label().c_str(), median(record, "frame_ms"),
            median(record, "static_build_ms"), median(record, "relight_ms"),
            median(record, "trace_ms"),
            static_cast<double>(record["voxel_structure_bytes"].get<std::size_t>()) / 1048576.0,
            elapsed);
        std::fflush(stdout);
    }
    if (chosen.size() > 1)
        writeSummary(dir);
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
    c.sizeOption =
        command.add_option("--size", c.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    command.add_flag("--gpu", c.gpu,
                     "The GPU matrix: resolutions 128 to 1024 (variations at 256), 1920x1080, 5 "
                     "repeats, unless --res, --variation-res, --size or --repeats are given");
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
    CLI::App* summarize = bench.add_subcommand(
        "summarize", "Write summary.md and summary.csv from the cell records in --out");
    summarize->add_option("--out", *out, "Folder of the cell records")->capture_default_str();
    summarize->callback([out] { writeSummary(fs::path(*out)); });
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
