// The command line's own rules (docs/usage.md, "Errors and exit codes"): every argument error is
// one line on stderr, `svogi: error: ...`, with exit code 2 for a command line that does not parse
// and 1 for a value svogi refuses; -v works after the subcommand as before it; --help exits 0;
// and a frame that comes out black says why on stderr.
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

constexpr int kUsage = 2;
constexpr int kRefused = 1;

struct BadCommandLine {
    std::vector<std::string> args;
    int exitCode;
    std::string problem;  // a part of the one line
};

fs::path sunlitQuad() {
    const fs::path p = tempDir() / "arguments_quad.obj";
    std::ofstream(p) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    return p;
}

// The options that keep a render that should have been refused short.
std::vector<std::string> tiny(std::vector<std::string> args) {
    for (const char* a : {"--res", "16", "--size", "8x8"})
        args.push_back(a);
    return args;
}

std::size_t lineCount(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

TEST(CliArguments, EveryArgumentErrorIsOneLineWithItsExitCode) {
    const fs::path missing = tempDir() / "no_such_scene.obj";
    const std::vector<BadCommandLine> table = {
        // The command line does not parse: usage, 2.
        {{"render", "cornell", "--res", "abc", "--size", "8x8"}, kUsage, "--res"},
        {tiny({"render", "cornell", "--no-such-flag"}), kUsage, "--no-such-flag"},
        {{}, kUsage, "a subcommand is required (info, scene, render"},
        {{"frobnicate"}, kUsage, "unknown subcommand 'frobnicate'"},
        {{"-v", "--json"}, kUsage, "unknown option '--json' before the subcommand"},
        {{"render"}, kUsage, "scene is required"},
        {tiny({"render", "cornell", "--fov", "30"}), kUsage, "--fov requires --eye"},
        {tiny({"render", "cornell", "--target", "1,1,1"}), kUsage, "--target requires --eye"},
        {tiny({"render", "cornell", "--aperture", "1e39"}), kUsage, "out of range"},
        {tiny({"render", "cornell", "--cone-offset", "inf"}), kUsage, "not a finite number"},
        {tiny({"render", "cornell", "--memory-budget", "nan"}), kUsage, "not a finite number"},
        {tiny({"render", "cornell", "--light-radius", "1e40"}), kUsage, "out of range"},
        {{"bench", "stability", "--max-res", "-3"}, kUsage, "--max-res"},
        {tiny({"render", "cornell", "--cones", "2x"}), kUsage, "--cones: '2x' is not an integer"},
        // Values svogi refuses: 1.
        {{"render", "cornell", "--res", "16", "--size", "12by12"}, kRefused, "--size '12by12'"},
        {tiny({"render", "cornell", "--light-radius", "-1"}), kRefused, "must be >= 0"},
        {tiny({"render", "cornell", "--filtering", "iso"}), kRefused,
         "--filtering iso: unknown filtering (expected anisotropic or isotropic)"},
        {tiny({"render", sunlitQuad().string(), "--light-radius", "0.1"}), kRefused,
         "no point or spot light"},
        {tiny({"render", "cornell", "--light", "0.3,0.3,0.3,1e39"}), kRefused,
         "1e39 is out of range"},
        {tiny({"render", "cornell", "--light", "0.3,0.3,x,1"}), kRefused, "'x' is not a number"},
        {tiny({"render", "cornell", "--eye", "nan,0,0", "--target", "0,0,0"}), kRefused,
         "not a finite number"},
        {{"scene", tempDir().string()}, kRefused, "is a directory, not a scene file"},
        {{"scene", missing.string()}, kRefused, "not found"},
        {tiny({"render", "cornell", "--shadow-res", "100000"}), kRefused, "--shadow-res 100000"},
        {tiny({"render", "cornell", "--shadow-res", "0"}), kRefused, "--shadow-res 0"},
        {tiny({"render", "cornell", "--shadow-res", "16384"}), kRefused, "--memory-budget"},
        {{"render", "cornell", "--res", "16", "--size", "16384x16384"},
         kRefused,
         "--size 16384x16384"},
        // The fragment list over the budget says what to change.
        {{"render", "cornell", "--res", "32", "--size", "8x8", "--shadow-res", "16",
          "--memory-budget", "0.05", "--voxelize", "conservative"},
         kRefused,
         "remove overlapping or repeated triangles, use a coarser grid (--res), thin coverage "
         "(--voxelize thin"},
    };
    for (const BadCommandLine& line : table) {
        std::string shown = "svogi";
        for (const std::string& a : line.args)
            shown += " " + a;
        SCOPED_TRACE(shown);
        const RunResult r = runSvogi(line.args);
        EXPECT_EQ(r.exitCode, line.exitCode) << r.err;
        EXPECT_EQ(lineCount(r.err), 1u) << r.err;
        EXPECT_EQ(r.err.rfind("svogi: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(line.problem), std::string::npos)
            << "expected '" << line.problem << "' in " << r.err;
        if (line.exitCode == kUsage) {
            EXPECT_TRUE(r.out.empty()) << r.out;
            EXPECT_NE(r.err.find("--help lists the options"), std::string::npos) << r.err;
        }
    }
}

TEST(CliArguments, VerboseWorksAfterTheSubcommandAsBefore) {
    const std::vector<std::string> render = tiny({"render", "cornell"});
    std::vector<std::string> before = {"-v"}, after = render, longAfter = render;
    before.insert(before.end(), render.begin(), render.end());
    after.push_back("-v");
    longAfter.push_back("--verbose");
    const RunResult plain = runSvogi(render), b = runSvogi(before), a = runSvogi(after),
                    l = runSvogi(longAfter);
    for (const RunResult* r : {&plain, &b, &a, &l})
        ASSERT_EQ(r->exitCode, 0) << r->err;
    // Log lines go to stderr (docs/usage.md, "Output streams"); stdout holds only the results.
    const auto count = [](const std::string& text, const std::string& what) {
        std::size_t n = 0;
        for (std::size_t at = text.find(what); at != std::string::npos;
             at = text.find(what, at + 1))
            ++n;
        return n;
    };
    EXPECT_EQ(count(plain.err, "[debug]"), 0u) << plain.err;
    EXPECT_GT(count(b.err, "[debug]"), 0u);
    EXPECT_GT(count(a.err, "[debug]"), 0u);
    EXPECT_GT(count(l.err, "[debug]"), 0u);
    // The first frame's stage progress is debug level: with -v only (it was an info line on
    // stdout per stage of every render).
    EXPECT_EQ(count(plain.err, "cornell: voxelize"), 0u) << plain.err;
    EXPECT_EQ(count(b.err, "[svogi] [debug] cornell: voxelize"), 1u) << b.err;
    for (const RunResult* r : {&plain, &b, &a, &l})
        EXPECT_EQ(count(r->out, "] [svogi] ["), 0u) << r->out;

    // Every subcommand takes it there: a run that fails on its own settings says so (exit 1),
    // not that -v is unknown (exit 2), and prints where the error was raised.
    const std::vector<std::vector<std::string>> others = {
        {"scene", "cornell", "--insert", "x.obj", "--no-blocks", "-v"},
        {"info", "-v", "--json"},
        {"bench", "list-cells", "--res", "3", "-v"},
        {"view", "cornell", "--frames", "-1", "-v"},
    };
    for (const std::vector<std::string>& args : others) {
        SCOPED_TRACE(args.front());
        const RunResult r = runSvogi(args);
        EXPECT_NE(r.exitCode, kUsage) << r.err;
        EXPECT_EQ(r.err.find("not expected"), std::string::npos) << r.err;
    }
    const RunResult scene = runSvogi({"scene", "cornell", "-v"});
    EXPECT_EQ(scene.exitCode, 0) << scene.err;
    EXPECT_EQ(scene.out, runSvogi({"-v", "scene", "cornell"}).out);
}

TEST(CliArguments, HelpExitsZeroOnStdout) {
    for (const std::vector<std::string>& args :
         std::vector<std::vector<std::string>>{{"--help"}, {"render", "--help"}, {"scene", "-h"}}) {
        const RunResult r = runSvogi(args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        EXPECT_TRUE(r.err.empty()) << r.err;
        EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
    }
    EXPECT_NE(runSvogi({"render", "--help"}).out.find("--light-radius"), std::string::npos);
}

TEST(CliBlackFrame, ACameraLookingAwayFromTheBoxIsWarnedAbout) {
    const fs::path report = tempDir() / "black_frame.json";
    // The Cornell camera's position, turned round to look along -z, away from the box.
    const RunResult away =
        runSvogi({"render", "cornell", "--res", "16", "--size", "16x16", "--eye",
                  "0.278,0.273,-0.8", "--target", "0.278,0.273,-1.8", "--report", report.string()});
    ASSERT_EQ(away.exitCode, 0) << away.err;
    EXPECT_EQ(lineCount(away.err), 1u) << away.err;
    EXPECT_EQ(away.err.rfind("svogi: warning: the frame is black: no surface in view", 0), 0u)
        << away.err;
    std::ifstream f(report);
    const nlohmann::json j = nlohmann::json::parse(f);
    EXPECT_TRUE(j["black_frame"]["black"].get<bool>());
    EXPECT_EQ(j["black_frame"]["surface_coverage"].get<double>(), 0.0);

    // The scene's own camera sees the lit box: no warning, and the report says not black.
    const RunResult normal = runSvogi(
        {"render", "cornell", "--res", "16", "--size", "16x16", "--report", report.string()});
    ASSERT_EQ(normal.exitCode, 0) << normal.err;
    EXPECT_EQ(normal.err.find("black"), std::string::npos) << normal.err;
    std::ifstream g(report);
    const nlohmann::json k = nlohmann::json::parse(g);
    EXPECT_FALSE(k["black_frame"]["black"].get<bool>());
    EXPECT_GT(k["black_frame"]["peak"].get<double>(), 0.01);
}

TEST(CliBlackFrame, SurfacesInViewButUnlitAreToldApart) {
    // A quad lit only by a light of zero intensity: the camera sees it, nothing lights it.
    const RunResult r = runSvogi({"render", sunlitQuad().string(), "--res", "16", "--size", "16x16",
                                  "--no-default-light", "--light", "0.5,0.5,2,0"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("svogi: warning: the frame is black: surfaces fill"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("but none is lit"), std::string::npos) << r.err;
}
