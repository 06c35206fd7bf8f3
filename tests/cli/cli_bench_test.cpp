// svogi bench end to end on a two-cell matrix: the cell list, one JSON record per cell that the
// schema below accepts (with figures that are consistent with each other), the summary, a
// single cell run alone (how a scheduler splits a sweep), and bad settings.
#include "cli_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace svogi::clitest;
using nlohmann::json;

namespace {

// The options that make the matrix two cells: the Cornell box at 16^3, isotropic, both volumes.
const std::vector<std::string> kTwoCellOptions = {
    "--scenes",    "cornell",   "--res",           "16",     "--volumes", "dense,octree",
    "--filtering", "isotropic", "--no-variations", "--size", "32x32"};

std::vector<std::string> command(std::vector<std::string> args,
                                 const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

// svogi bench list-cells over the two cells, then `more`.
std::vector<std::string> listTwoCells(const std::vector<std::string>& more = {}) {
    return command(command({"bench", "list-cells"}, kTwoCellOptions), more);
}

// svogi bench matrix over the two cells, two measured frames each, then `more`.
std::vector<std::string> benchTwoCells(const std::vector<std::string>& more) {
    return command(command({"bench", "matrix", "--warmup", "0", "--repeats", "2"}, kTwoCellOptions),
                   more);
}

json readJson(const fs::path& p) {
    std::ifstream f(p);
    return json::parse(f);
}

// A summary of `n` samples: ordered quantiles.
void expectSummary(const json& s, int n, const std::string& what) {
    ASSERT_TRUE(s.is_object()) << what;
    for (const char* key : {"n", "median", "min", "max", "p25", "p75", "mean"})
        ASSERT_TRUE(s.contains(key) && s[key].is_number()) << what << " lacks " << key;
    EXPECT_EQ(s["n"].get<int>(), n) << what;
    const double lo = s["min"], p25 = s["p25"], med = s["median"], p75 = s["p75"], hi = s["max"];
    EXPECT_LE(lo, p25) << what;
    EXPECT_LE(p25, med) << what;
    EXPECT_LE(med, p75) << what;
    EXPECT_LE(p75, hi) << what;
    EXPECT_GE(lo, 0.0) << what;
}

// The schema of a cell record (svogi-bench-cell/1), and what its figures must satisfy.
void expectValidCellRecord(const json& r, const std::string& volume, int repeats) {
    ASSERT_EQ(r.value("schema", ""), "svogi-bench-cell/1");
    const json& c = r["cell"];
    EXPECT_EQ(c["scene"], "cornell");
    EXPECT_EQ(c["resolution"], 16);
    EXPECT_EQ(c["volume"], volume);
    EXPECT_EQ(c["filtering"], "isotropic");
    EXPECT_EQ(c["setting"], "default");
    EXPECT_EQ(c["width"], 32);
    EXPECT_EQ(c["height"], 32);
    EXPECT_TRUE(r["device"]["renderer"].is_string());
    EXPECT_FALSE(r["device"]["renderer"].get<std::string>().empty());
    EXPECT_TRUE(r["commit"].is_string());
    EXPECT_EQ(r["repeats"], repeats);
    for (const char* figure : {"static_build_ms", "relight_ms", "trace_ms", "frame_ms"})
        expectSummary(r[figure], repeats, figure);
    // Each repeat's frame contains its build, relight and trace, so its median is no smaller.
    for (const char* part : {"static_build_ms", "relight_ms", "trace_ms"})
        EXPECT_GE(r["frame_ms"]["median"].get<double>(), r[part]["median"].get<double>()) << part;
    EXPECT_GT(r["frame_ms"]["median"].get<double>(), 0.0);
    ASSERT_TRUE(r["stages"].is_object());
    const std::vector<std::string> expected =
        volume == "dense"
            ? std::vector<std::string>{"voxelize",     "voxelize_resolve", "shadow_maps",
                                       "inject_light", "mip_filter",       "gbuffer",
                                       "cone_trace"}
            : std::vector<std::string>{"voxelize_fragments", "octree_build", "octree_leaves",
                                       "octree_cells",       "shadow_maps",  "octree_inject",
                                       "octree_filter",      "gbuffer",      "cone_trace"};
    for (const std::string& stage : expected) {
        ASSERT_TRUE(r["stages"].contains(stage)) << stage;
        expectSummary(r["stages"][stage]["wall_ms"], repeats, stage);
        expectSummary(r["stages"][stage]["gpu_ms"], repeats, stage);
        EXPECT_TRUE(r["stages"][stage]["gpu_samples"].is_number_unsigned()) << stage;
    }
    // Memory: the voxel structures are the volume's entries of memory_bytes.
    std::size_t voxelBytes = 0, total = 0;
    for (const auto& [name, bytes] : r["memory_bytes"].items()) {
        total += bytes.get<std::size_t>();
        if (name == "dense_volume" || name == "voxelize_accumulator" || name == "octree_volume" ||
            name == "octree_inject")
            voxelBytes += bytes.get<std::size_t>();
    }
    EXPECT_GT(voxelBytes, 0u);
    EXPECT_EQ(r["voxel_structure_bytes"].get<std::size_t>(), voxelBytes);
    EXPECT_EQ(r["total_bytes"].get<std::size_t>(), total);
    const std::size_t occupied = r["occupancy"]["occupied_voxels"].get<std::size_t>();
    EXPECT_GT(occupied, 100u);
    EXPECT_LT(occupied, 16u * 16u * 16u);
    EXPECT_NEAR(r["bytes_per_occupied_voxel"].get<double>(),
                static_cast<double>(voxelBytes) / static_cast<double>(occupied), 1e-6);
    if (volume == "octree") {
        EXPECT_GT(r["occupancy"]["nodes"].get<std::size_t>(), occupied / 8);
        EXPECT_GT(r["occupancy"]["fragments"].get<std::size_t>(), 0u);
    }
    ASSERT_EQ(r["image_mean_rgb"].size(), 3u);
    EXPECT_GT(r["image_mean_rgb"][0].get<double>(), 0.01);  // the box is lit
}

}  // namespace

TEST(CliBench, ListsTheCellsOfTheMatrix) {
    RunResult r = runSvogi(listTwoCells());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out,
              "0\tcornell res 16 dense isotropic default\n"
              "1\tcornell res 16 octree isotropic default\n");
    // The default matrix: 3 scenes x 3 resolutions x (dense, octree) x (anisotropic,
    // isotropic) plus 7 one-at-a-time variations of the bunny scene x 4.
    r = runSvogi({"bench", "list-cells"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 36 + 28);
    EXPECT_NE(r.out.find("2\tcornell res 64 octree anisotropic default\n"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("59\tcornell_bunny res 128 octree isotropic step_factor=1\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("63\tcornell_bunny res 128 octree isotropic shadows=cones\n"),
              std::string::npos)
        << r.out;
}

// --brick-formats: every octree cell once per format, the other formats' cells after the
// first's (a one-format matrix numbers its cells as before); an unknown format is named.
TEST(CliBench, BrickFormatsRepeatTheOctreeCells) {
    RunResult r = runSvogi(listTwoCells({"--brick-formats", "rgba16f,compact"}));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out,
              "0\tcornell res 16 dense isotropic default\n"
              "1\tcornell res 16 octree isotropic default\n"
              "2\tcornell res 16 octree isotropic default compact bricks\n");
    r = runSvogi(listTwoCells({"--brick-formats", "compact"}));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out,
              "0\tcornell res 16 dense isotropic default\n"
              "1\tcornell res 16 octree isotropic default compact bricks\n");
    r = runSvogi(listTwoCells({"--brick-formats", "rgb9e5"}));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("bench: brick format 'rgb9e5': unknown brick format"), std::string::npos)
        << r.err;
}

TEST(CliBench, TwoCellMatrixWritesRecordsTheSchemaAccepts) {
    const fs::path dir = tempDir() / "bench_two";
    fs::remove_all(dir);
    const RunResult r = runSvogi(benchTwoCells({"--out", dir.string()}));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("[1/2] cell 0 cornell res 16 dense isotropic default: frame"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("[2/2] cell 1"), std::string::npos) << r.out;
    expectValidCellRecord(readJson(dir / "cell_0000.json"), "dense", 2);
    expectValidCellRecord(readJson(dir / "cell_0001.json"), "octree", 2);

    std::ifstream csv(dir / "summary.csv");
    std::vector<std::string> lines;
    for (std::string line; std::getline(csv, line);)
        lines.push_back(line);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_TRUE(lines[0].starts_with("index,scene,resolution,volume,filtering,setting"));
    EXPECT_TRUE(lines[2].starts_with("1,cornell,16,octree,isotropic,default,32,32,"));
    const std::string md = readFile(dir / "summary.md");
    EXPECT_NE(md.find("| cornell | 16 | default | isotropic |"), std::string::npos) << md;

    // bench summarize rebuilds the summary from the records alone.
    fs::remove(dir / "summary.md");
    const RunResult s = runSvogi({"bench", "summarize", "--out", dir.string()});
    ASSERT_EQ(s.exitCode, 0) << s.err;
    EXPECT_EQ(readFile(dir / "summary.md"), md);
}

TEST(CliBench, OneCellRunsAlone) {
    const fs::path dir = tempDir() / "bench_one";
    fs::remove_all(dir);
    const RunResult r = runSvogi(benchTwoCells({"--cell", "1", "--out", dir.string()}));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(fs::exists(dir / "cell_0000.json"));
    EXPECT_FALSE(fs::exists(dir / "summary.md"));
    expectValidCellRecord(readJson(dir / "cell_0001.json"), "octree", 2);
}

TEST(CliBench, VoxelizerComparisonGivesBothMethodsTheSameConservativeSet) {
    // The Cornell box at 16^3, one run per row: the rows, their JSON, and what the methods must
    // agree on: the conservative set C exactly (the Cornell box has no ties), the thin sets not
    // (the rasterizer's one voxel per pixel centre inside the compute voxelizer's 6-separating
    // set, which is never smaller).
    const fs::path dir = tempDir() / "bench_voxelizers";
    fs::remove_all(dir);
    const RunResult r = runSvogi({"bench", "voxelizers", "--scenes", "cornell", "--res", "16",
                                  "--repeats", "1", "--out", dir.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "voxelizers.md"));
    std::ifstream f(dir / "voxelizers.json");
    const nlohmann::json j = nlohmann::json::parse(f);
    EXPECT_EQ(j["schema"], "svogi-bench-voxelizers/1");
    ASSERT_EQ(j["rows"].size(), 4u);
    std::map<std::string, nlohmann::json> rows;
    for (const auto& row : j["rows"])
        rows[row["mode"].get<std::string>() + "/" + row["method"].get<std::string>()] = row;
    EXPECT_EQ(rows["conservative/compute"]["voxels"], rows["conservative/raster"]["voxels"]);
    EXPECT_EQ(rows["conservative/compute"]["fragments"], rows["conservative/raster"]["fragments"]);
    EXPECT_EQ(rows["conservative/compute"]["differing_voxels"], 0);
    EXPECT_GE(rows["thin/compute"]["voxels"].get<int>(), rows["thin/raster"]["voxels"].get<int>());
    EXPECT_GT(rows["thin/raster"]["voxels"].get<int>(), 500);
    for (const auto& [name, row] : rows)
        EXPECT_GT(row["dense_ms"].get<double>(), 0.0) << name;
}

// bench scale keeps going past a resolution a volume refuses and keeps the refusal
// (tools/bench_scale.hpp); a sweep of refusals alone fails, and so does the matrix at the first.
TEST(CliBench, ScaleKeepsTheCellsAVolumeRefuses) {
    const fs::path dir = tempDir() / "bench_scale";
    fs::remove_all(dir);
    const std::vector<std::string> scale = {"bench",     "scale",  "--scene",   "cornell",
                                            "--volumes", "octree", "--size",    "32x32",
                                            "--warmup",  "0",      "--repeats", "1"};
    RunResult r = runSvogi(command(scale, {"--res", "16,4096", "--out", dir.string()}));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("cell 1 cornell res 4096 octree anisotropic default: refused: --res "
                         "4096: the octree holds at most 2048 voxels per side"),
              std::string::npos)
        << r.out;
    const json index = readJson(dir / "scale.json");
    EXPECT_EQ(index["schema"], "svogi-bench-scale/1");
    ASSERT_EQ(index["points"].size(), 2u);
    const json& ran = index["points"][0]["cells"][0];
    EXPECT_EQ(ran["status"], "ran");
    EXPECT_EQ(ran["record"], "cell_0000.json");
    EXPECT_EQ(readJson(dir / "cell_0000.json")["cell"]["resolution"], 16);
    const json& refused = index["points"][1]["cells"][0];
    EXPECT_EQ(refused["status"], "refused");
    EXPECT_FALSE(refused.contains("record"));
    EXPECT_FALSE(fs::exists(dir / "cell_0001.json"));
    // The dense volume's textures grow with the cube of the resolution: 4096^3 computed.
    EXPECT_GT(index["points"][1]["dense_bytes_computed"]["anisotropic"].get<double>(),
              index["points"][0]["dense_bytes_computed"]["anisotropic"].get<double>() * 2.0e6);

    r = runSvogi(command(scale, {"--res", "4096", "--out", (dir / "none").string()}));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("bench scale: every cell was refused"), std::string::npos) << r.err;
    r = runSvogi({"bench", "matrix", "--scenes", "cornell", "--res", "4096", "--volumes", "octree",
                  "--filtering", "isotropic", "--no-variations", "--size", "32x32", "--out",
                  (dir / "matrix").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("2048 voxels per side"), std::string::npos) << r.err;
}

TEST(CliBench, BadSettingsAreClearErrors) {
    RunResult r = runSvogi(benchTwoCells({"--cell", "7", "--out", (tempDir() / "b7").string()}));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--cell 7: the matrix has cells 0 to 1"), std::string::npos) << r.err;
    r = runSvogi({"bench", "list-cells", "--res", "48"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("resolution 48 is not a power of two"), std::string::npos) << r.err;
    r = runSvogi({"bench", "list-cells", "--volumes", "voxels"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("volume 'voxels' is unknown"), std::string::npos) << r.err;
    r = runSvogi({"bench", "summarize", "--out", (tempDir() / "empty_bench").string()});
    EXPECT_EQ(r.exitCode, 1);
}

// The modes are subcommands with their own options (docs/usage.md): a mode given as the flag it
// once was, none, or a misspelt one is a usage error that names the subcommands; a mode's option
// given to another mode is not taken.
TEST(CliBench, ModesAreSubcommandsWithTheirOwnOptions) {
    RunResult r = runSvogi({"bench"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(
        r.err.find("a subcommand is required (matrix, scale, list-cells, summarize, stability, "
                   "stage-plan, voxelizers, dynamic)"),
        std::string::npos)
        << r.err;
    r = runSvogi({"bench", "--stability", "--max-res", "16"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("'--stability' is a subcommand: svogi bench stability"), std::string::npos)
        << r.err;
    r = runSvogi({"bench", "--list-cells"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("svogi bench list-cells"), std::string::npos) << r.err;
    r = runSvogi({"bench", "stabilty"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("unknown subcommand 'stabilty'"), std::string::npos) << r.err;
    r = runSvogi({"bench", "list-cells", "--repeats", "2"});  // a matrix run's option
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("svogi bench list-cells --help"), std::string::npos) << r.err;
    r = runSvogi({"bench", "stability", "--help"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("--max-res"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("--scenes"), std::string::npos) << r.out;
}
