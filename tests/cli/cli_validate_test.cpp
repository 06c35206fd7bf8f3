// `svogi validate` end to end on the libcgal-demo bunny: each mode's rule holds and the report
// carries the numbers docs/validation.md quotes; bad settings and an open mesh in solid mode are
// clear errors. The properties themselves are tested at their sources (tests/validation*,
// tests/core); this checks that the command computes and reports them.
#include "cli_test_support.hpp"
#include "tests/test_meshes.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace svogi::clitest;

namespace {

fs::path bunny() {
    return svogi::test::testMeshPath("bunny00");
}

// The command exists only when CGAL and OpenVDB were found (without it, `validate --help`
// prints the program's help, which has no --images); the meshes only after set-up, which
// SVOGI_SKIP_IF_MISSING_DATA checks.
bool skipWithoutValidate() {
    const RunResult help = runSvogi({"validate", "--help"});
    return help.exitCode != 0 || help.out.find("--images") == std::string::npos;
}

// At 32^3 by default; the tests of a command-line path rather than of a rule use 16^3, which
// takes a third of the time in the sanitized build.
nlohmann::json validate(const std::string& mode, const std::vector<std::string>& extra = {},
                        int resolution = 32) {
    const fs::path report = tempDir() / ("validate_" + mode + ".json");
    std::vector<std::string> args = {
        "validate", bunny().string(), "--res",  std::to_string(resolution), "--mode", mode,
        "--report", report.string(),  "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = runSvogi(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("verdict: PASS"), std::string::npos) << r.out;
    std::ifstream f(report);
    return nlohmann::json::parse(f);
}

}  // namespace

TEST(CliValidate, ConservativeModeEqualsCgalOutsideTheTieBand) {
    SVOGI_SKIP_IF_MISSING_DATA(bunny());
    if (skipWithoutValidate())
        GTEST_SKIP() << "no validate command";
    const nlohmann::json r = validate("conservative");
    EXPECT_TRUE(r["verdict"]["passed"].get<bool>());
    EXPECT_EQ(r["ties"]["extra_outside_band"], 0);
    EXPECT_EQ(r["ties"]["missed_outside_band"], 0);
    const nlohmann::json& c = r["references"]["cgal_conservative"];
    EXPECT_GT(c["reference_voxels"].get<int>(), 1000);
    // Any difference is a tie: at most a few voxels, each next to a voxel of the other set.
    EXPECT_LE(c["extra"].get<int>() + c["missed"].get<int>(), 8);
    EXPECT_LE(c["hausdorff_gpu_to_reference_voxels"].get<double>(), 1.0);
    EXPECT_TRUE(r["openvdb"]["inner_in_c"].get<bool>());
    EXPECT_TRUE(r["openvdb"]["c_in_outer"].get<bool>());
    EXPECT_TRUE(r["openvdb"]["refined_equals_c"].get<bool>());
    // C of a closed surface holds water even for a 26-connected flood.
    EXPECT_GT(r["leak_test"]["inside_voxels"].get<int>(), 100);
    EXPECT_FALSE(r["leak_test"]["twenty_six_connected"]["leaks"].get<bool>());
    EXPECT_FALSE(r["leak_test"]["six_connected"]["leaks"].get<bool>());
    // The bunny is one grey material; its voxel normals follow the surface.
    const nlohmann::json& a = r["attributes"];
    EXPECT_EQ(a["voxels"], c["common"]);
    EXPECT_LT(a["albedo_abs_error"]["max"].get<double>(), 1.0 / 255.0 + 1e-6);
    EXPECT_LT(a["normal_error_degrees"]["mean"].get<double>(), 20.0);
}

TEST(CliValidate, ThinModeLiesInsideBothReferences) {
    SVOGI_SKIP_IF_MISSING_DATA(bunny());
    if (skipWithoutValidate())
        GTEST_SKIP() << "no validate command";
    const nlohmann::json r = validate("thin");
    for (const char* reference : {"six_separating", "cgal_conservative"}) {
        const nlohmann::json& c = r["references"][reference];
        EXPECT_EQ(c["extra"], 0) << reference;
        EXPECT_EQ(c["precision"], 1.0) << reference;
        EXPECT_LT(c["recall"].get<double>(), 1.0) << reference;
        EXPECT_GT(c["recall"].get<double>(), 0.5) << reference;
        EXPECT_EQ(c["hausdorff_gpu_to_reference_voxels"], 0.0) << reference;
    }
    // The 6-separating definition keeps a 6-connected flood out (that is what the name says).
    EXPECT_FALSE(r["leak_test_six_separating_reference"]["six_connected"]["leaks"].get<bool>());
}

TEST(CliValidate, ComputeVoxelizerEqualsTheDefinitionsOutsideTheirTieBands) {
    SVOGI_SKIP_IF_MISSING_DATA(bunny());
    if (skipWithoutValidate())
        GTEST_SKIP() << "no validate command";
    // Thin: the compute voxelizer runs the 6-separating test itself, so it must equal the set
    // (not merely lie inside it, as the rasterizer must).
    const nlohmann::json thin = validate("thin", {"--voxelizer", "compute"}, 16);
    EXPECT_EQ(thin["gpu"]["voxelizer"], "compute");
    EXPECT_EQ(thin["ties"]["extra_outside_band"], 0);
    EXPECT_EQ(thin["ties"]["missed_outside_band"], 0);
    EXPECT_EQ(thin["ties"]["extra_outside_c_band"], 0);
    const nlohmann::json& six = thin["references"]["six_separating"];
    EXPECT_GT(six["reference_voxels"].get<int>(), 300);
    EXPECT_LE(six["extra"].get<int>() + six["missed"].get<int>(),
              six["reference_voxels"].get<int>() / 100);
    // Conservative: C outside its band, as the rasterizer's conservative mode.
    const nlohmann::json cons = validate("conservative", {"--voxelizer", "compute"}, 16);
    EXPECT_TRUE(cons["verdict"]["passed"].get<bool>());
    EXPECT_EQ(cons["ties"]["missed_outside_band"], 0);
    EXPECT_TRUE(cons["openvdb"]["refined_equals_c"].get<bool>());
    EXPECT_FALSE(cons["leak_test"]["twenty_six_connected"]["leaks"].get<bool>());
}

TEST(CliValidate, SolidModeMatchesCgalUpToCentresOnTheSurface) {
    SVOGI_SKIP_IF_MISSING_DATA(bunny());
    if (skipWithoutValidate())
        GTEST_SKIP() << "no validate command";
    const nlohmann::json r = validate("solid");
    const nlohmann::json& c = r["references"]["cgal_solid"];
    EXPECT_GT(c["reference_voxels"].get<int>(), 1000);
    EXPECT_EQ(r["ties"]["outside_ties"], 0);
    EXPECT_GT(c["iou"].get<double>(), 0.999);
}

TEST(CliValidate, ImagesMarkTheDifferences) {
    SVOGI_SKIP_IF_MISSING_DATA(bunny());
    if (skipWithoutValidate())
        GTEST_SKIP() << "no validate command";
    const fs::path dir = tempDir() / "validate_images";
    fs::remove_all(dir);
    const nlohmann::json r = validate("thin", {"--images", dir.string()}, 16);
    EXPECT_TRUE(fs::exists(dir / "overview.png"));
    EXPECT_EQ(r["images"]["against"], "six_separating");
    // Thin mode misses voxels of the 6-separating set, so some slices have their own image.
    ASSERT_FALSE(r["images"]["slices"].empty());
    for (const auto& p : r["images"]["slices"])
        EXPECT_TRUE(fs::exists(p.get<std::string>())) << p;
}

TEST(CliValidate, BadSettingsAndOpenMeshesAreClearErrors) {
    SVOGI_SKIP_IF_MISSING_DATA(bunny());
    if (skipWithoutValidate())
        GTEST_SKIP() << "no validate command";
    RunResult r = runSvogi({"validate", bunny().string(), "--mode", "fuzzy"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--mode fuzzy"), std::string::npos) << r.err;
    r = runSvogi({"validate", bunny().string(), "--voxelizer", "fast"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--voxelizer"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("fast"), std::string::npos) << r.err;
    r = runSvogi({"validate", bunny().string(), "--res", "48"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--res 48"), std::string::npos) << r.err;
    r = runSvogi({"validate", (tempDir() / "absent.off").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("absent.off"), std::string::npos) << r.err;
    // Missing folders are made (docs/usage.md, "Outputs"); a file where one is needed is refused.
    const fs::path blocker = tempDir() / "validate_not_a_folder";
    std::ofstream(blocker) << "a file";
    r = runSvogi({"validate", bunny().string(), "--report", (blocker / "r.json").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("validate_not_a_folder is not a folder"), std::string::npos) << r.err;

    // An open mesh (one quad) has no inside: solid mode refuses, the others say so.
    const fs::path quad = tempDir() / "open_quad.obj";
    std::ofstream(quad) << "v 0 0 0\nv 1 0 0\nv 1 1 0.2\nv 0 1 0.1\nf 1 2 3 4\n";
    r = runSvogi({"validate", quad.string(), "--res", "16", "--mode", "solid", "--quiet"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("open mesh"), std::string::npos) << r.err;
    const fs::path report = tempDir() / "open_quad.json";
    r = runSvogi({"validate", quad.string(), "--res", "16", "--mode", "conservative", "--report",
                  report.string(), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("leak test: not available"), std::string::npos) << r.out;
    std::ifstream f(report);
    const nlohmann::json j = nlohmann::json::parse(f);
    EXPECT_FALSE(j["leak_test"]["available"].get<bool>());
    EXPECT_TRUE(j["verdict"]["passed"].get<bool>());
}

// libcgal-demo's cube-shuffled.off: a closed cube whose faces are oriented inconsistently. CGAL's
// solid set orients the soup first; the report and the summary say so, and the GPU's parity fill
// (which does not depend on orientation) matches it.
TEST(CliValidate, InconsistentlyOrientedClosedMeshIsReorientedForSolidMode) {
    const fs::path shuffled = svogi::test::testMeshPath("cube-shuffled");
    SVOGI_SKIP_IF_MISSING_DATA(shuffled);
    if (skipWithoutValidate())
        GTEST_SKIP() << "no validate command";
    const fs::path report = tempDir() / "cube_shuffled.json";
    const RunResult r = runSvogi({"validate", shuffled.string(), "--res", "32", "--mode", "solid",
                                  "--report", report.string(), "--quiet", "--strict"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("re-oriented"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("verdict: PASS"), std::string::npos) << r.out;
    std::ifstream f(report);
    const nlohmann::json j = nlohmann::json::parse(f);
    ASSERT_EQ(j["reoriented_meshes"].size(), 1u);
    const nlohmann::json& c = j["references"]["cgal_solid"];
    // The cube fills most of its grid (one voxel of padding on each side).
    EXPECT_GT(c["reference_voxels"].get<int>(), 20000);
    EXPECT_EQ(j["ties"]["outside_ties"], 0);
    EXPECT_GT(c["iou"].get<double>(), 0.999);
}

// The message of a failed check is for the user; the check's condition is developer detail,
// printed only with -v (runSvogi asserts its absence otherwise, in every CLI test).
TEST(CliValidate, FailedCheckDetailOnlyWithVerbose) {
    const fs::path holes = svogi::test::testMeshPath("elephant-with-holes");
    SVOGI_SKIP_IF_MISSING_DATA(holes);
    if (skipWithoutValidate())
        GTEST_SKIP() << "no validate command";
    RunResult r =
        runSvogi({"validate", holes.string(), "--res", "16", "--mode", "solid", "--quiet"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("open mesh: no solid reference (it has border edges)"), std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    r = runSvogi({"-v", "validate", holes.string(), "--res", "16", "--mode", "solid", "--quiet"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("check failed: o.mode != ValidationMode::Solid"), std::string::npos)
        << r.err;
}

namespace {

// A unit cube as glTF exporters write it (Khronos' Box.gltf has this layout): 4 vertices per
// face with that face's normal, 24 in all, 6 * `faces` indices. The buffer is a .bin beside it.
fs::path splitCubeGltf(const std::string& name, int faces) {
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    const float normals[6][3] = {{0, 0, -1}, {0, 0, 1},  {0, -1, 0},
                                 {0, 1, 0},  {-1, 0, 0}, {1, 0, 0}};
    std::vector<float> positions, normalValues;
    std::vector<std::uint16_t> indices;
    for (int f = 0; f < faces; ++f) {
        const auto base = static_cast<std::uint16_t>(positions.size() / 3);
        for (int c : quads[f]) {
            positions.insert(positions.end(), {float(c & 1), float((c >> 1) & 1), float(c >> 2)});
            normalValues.insert(normalValues.end(), normals[f], normals[f] + 3);
        }
        for (int i : {0, 1, 2, 0, 2, 3})
            indices.push_back(static_cast<std::uint16_t>(base + i));
    }
    std::string bin(reinterpret_cast<const char*>(positions.data()), positions.size() * 4);
    bin.append(reinterpret_cast<const char*>(normalValues.data()), normalValues.size() * 4);
    bin.append(reinterpret_cast<const char*>(indices.data()), indices.size() * 2);
    writeFile(name + ".bin", bin);
    const std::size_t vertices = positions.size() / 3, p = positions.size() * 4;
    const nlohmann::json gltf = {
        {"asset", {{"version", "2.0"}}},
        {"buffers", {{{"uri", name + ".bin"}, {"byteLength", bin.size()}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", p}},
          {{"buffer", 0}, {"byteOffset", p}, {"byteLength", p}},
          {{"buffer", 0}, {"byteOffset", 2 * p}, {"byteLength", indices.size() * 2}}}},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", 5126},
           {"count", vertices},
           {"type", "VEC3"},
           {"min", {0, 0, 0}},
           {"max", {1, 1, 1}}},
          {{"bufferView", 1}, {"componentType", 5126}, {"count", vertices}, {"type", "VEC3"}},
          {{"bufferView", 2},
           {"componentType", 5123},
           {"count", indices.size()},
           {"type", "SCALAR"}}}},
        {"meshes",
         {{{"name", "Cube"},
           {"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}}}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"scenes", {{{"nodes", {0}}}}},
        {"scene", 0}};
    return writeFile(name + ".gltf", gltf.dump());
}

}  // namespace

// Exporters split vertices where normals or UVs differ: the closed cube of 24 vertices is closed
// once its positions are welded, so solid mode has its reference and the surface modes their
// leak test; the summary says how many vertices were welded. Without a face it stays open.
TEST(CliValidate, SplitVertexCubeIsClosedOnceWelded) {
    if (skipWithoutValidate())
        GTEST_SKIP() << "no validate command";
    const fs::path cube = splitCubeGltf("cube24", 6);
    RunResult r =
        runSvogi({"validate", cube.string(), "--mode", "solid", "--res", "16", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("welded 24 -> 8 positions"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("verdict: PASS"), std::string::npos) << r.out;
    const fs::path report = tempDir() / "cube24.json";
    r = runSvogi(
        {"validate", cube.string(), "--res", "16", "--report", report.string(), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.find("not available"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("leak test ("), std::string::npos) << r.out;
    std::ifstream f(report);
    const nlohmann::json j = nlohmann::json::parse(f);
    ASSERT_TRUE(j["leak_test"]["available"].get<bool>());
    EXPECT_EQ(j["leak_test"]["six_connected"]["leaks"], false);
    ASSERT_EQ(j["welded_meshes"].size(), 1u);
    EXPECT_EQ(j["welded_meshes"][0]["vertices"], 24);
    EXPECT_EQ(j["welded_meshes"][0]["positions"], 8);

    const fs::path open = splitCubeGltf("cube24_open", 5);
    r = runSvogi({"validate", open.string(), "--mode", "solid", "--res", "16", "--quiet"});
    expectOneLineError(r, {"open mesh: no solid reference (it has border edges)"});
}
