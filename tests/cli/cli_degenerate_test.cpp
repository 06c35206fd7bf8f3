// Geometry that cannot make an image, refused by every command that loads a scene with one
// line naming the file and the reason (exit 1): a mesh of only degenerate (zero-area)
// triangles, coordinates too large and a scene too small for float32 positions. And the counts
// of degenerate and duplicate triangles in `svogi scene` and the render report, with a warning.
#include "cli_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace svogi::clitest;

namespace {

// A command exists only when its libraries were found: its help then names its own option.
bool haveCommand(const std::string& command, const std::string& option) {
    const RunResult help = runSvogi({command, "--help"});
    return help.exitCode == 0 && help.out.find(option) != std::string::npos;
}

// Every command that loads a scene file, run on `scene`, small and quick (each must refuse it
// while loading).
std::vector<std::vector<std::string>> everyCommandOn(const fs::path& scene) {
    const std::string s = scene.string();
    std::vector<std::vector<std::string>> runs = {
        {"scene", s},
        {"scene", s, "--json"},
        {"render", s, "--volume", "dense", "--res", "16", "--size", "16x16", "--out",
         (tempDir() / "degenerate_dense.png").string()},
        {"render", s, "--volume", "octree", "--res", "16", "--size", "16x16", "--out",
         (tempDir() / "degenerate_octree.png").string()},
    };
    // The viewer and the bench load before they open a window or run a cell.
    runs.push_back({"view", s, "--res", "16", "--size", "64x64"});
    runs.push_back({"bench", "matrix", "--scenes", s, "--res", "16", "--out",
                    (tempDir() / "degenerate_bench").string()});
    if (haveCommand("validate", "--images"))
        runs.push_back({"validate", s, "--res", "16", "--quiet"});
    if (haveCommand("export", "--vdb"))
        runs.push_back(
            {"export", s, "--res", "16", "--vdb", (tempDir() / "degenerate.vdb").string()});
    return runs;
}

// Its only face repeats an index: a segment, no surface.
const char* kAllDegenerateObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 1 2\n";

}  // namespace

TEST(CliDegenerate, EveryCommandRefusesAMeshOfOnlyDegenerateTriangles) {
    const fs::path obj = writeFile("all_degenerate.obj", kAllDegenerateObj);
    for (const std::vector<std::string>& args : everyCommandOn(obj)) {
        SCOPED_TRACE(args[0] + " " + args.back());
        expectOneLineError(runSvogi(args),
                           {obj.string(), "all 1 triangles are degenerate", "zero area"});
    }
    // Collinear and coincident vertices (no repeated index) are degenerate too.
    const fs::path line = writeFile("collinear.obj",
                                    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 2 0 0\n"
                                    "f 1 2 3\nf 1 3 4\n");
    expectOneLineError(runSvogi({"scene", line.string()}),
                       {line.string(), "all 2 triangles are degenerate"});
}

TEST(CliDegenerate, SceneAndRenderReportCountDegenerateAndDuplicateTriangles) {
    // The mesh (f 1 2 3 and f 1 1 4) with the first face again, reversed.
    const fs::path obj = writeFile(
        "some_degenerate.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 1 4\nf 3 2 1\n");
    const RunResult r = runSvogi({"scene", obj.string(), "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json d = nlohmann::json::parse(r.out);
    EXPECT_EQ(d["triangles"], 3);
    EXPECT_EQ(d["degenerate_triangles"], 1);
    EXPECT_EQ(d["duplicate_triangles"], 1);
    EXPECT_NE(r.err.find("1 of 3 triangles are degenerate"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("1 of 3 triangles repeat another"), std::string::npos) << r.err;
    // Warnings go to stderr, one line each, so that stdout stays JSON.
    EXPECT_EQ(r.err.rfind("svogi: warning: " + obj.string() + ": 1 of 3", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;

    const RunResult text = runSvogi({"scene", obj.string()});
    EXPECT_NE(text.out.find("degenerate 1"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("duplicate  1"), std::string::npos) << text.out;

    const fs::path report = tempDir() / "some_degenerate.json";
    const RunResult render =
        runSvogi({"render", obj.string(), "--res", "16", "--size", "16x16", "--out",
                  (tempDir() / "some_degenerate.png").string(), "--report", report.string()});
    ASSERT_EQ(render.exitCode, 0) << render.err;
    const nlohmann::json j = nlohmann::json::parse(readFile(report));
    EXPECT_EQ(j["scene"]["degenerate_triangles"], 1);
    EXPECT_EQ(j["scene"]["duplicate_triangles"], 1);

    // A clean mesh: zeros and no warning.
    const fs::path quad =
        writeFile("clean_quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    const RunResult clean = runSvogi({"scene", quad.string(), "--json"});
    ASSERT_EQ(clean.exitCode, 0) << clean.err;
    EXPECT_EQ(nlohmann::json::parse(clean.out)["degenerate_triangles"], 0);
    EXPECT_EQ(clean.err.find("degenerate"), std::string::npos) << clean.err;
}

TEST(CliDegenerate, GeometryTooLargeForFloatIsRefusedNamingItsSize) {
    const fs::path huge = writeFile("huge.obj", "v 0 0 0\nv 1e30 0 0\nv 0 1e30 0\nf 1 2 3\n");
    for (const std::vector<std::string>& args : everyCommandOn(huge)) {
        SCOPED_TRACE(args[0] + " " + args.back());
        const RunResult r = runSvogi(args);
        expectOneLineError(r, {huge.string(), "1e+30 m from the origin", "1e+09 m"});
        EXPECT_EQ(r.err.find("looks at its own position"), std::string::npos) << r.err;
    }
    // With --eye the view is fine, the geometry is not: still refused before any GPU work.
    const RunResult eye =
        runSvogi({"render", huge.string(), "--eye", "0,0,3e30", "--target", "0,0,0", "--res", "16",
                  "--size", "16x16", "--out", (tempDir() / "huge.png").string()});
    expectOneLineError(eye, {huge.string(), "1e+30 m from the origin"});
}

TEST(CliDegenerate, GeometryTooSmallForFloatIsRefusedNamingItsSize) {
    const fs::path tiny = writeFile("tiny.obj", "v 0 0 0\nv 1e-12 0 0\nv 0 1e-12 0\nf 1 2 3\n");
    expectOneLineError(runSvogi({"scene", tiny.string()}),
                       {tiny.string(), "only 1e-12 m across", "1e-10 m"});
}
