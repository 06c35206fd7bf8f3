// The rules every command keeps for its outputs (docs/usage.md, "Outputs"; core/output_files.hpp):
// an output that is an input or another output is refused before any work, a write that fails (a
// full disk: a link to /dev/full) exits 1 naming the file and the cause, with no file and no
// temporary left, nothing existing is destroyed by a failed run, and missing folders are made
// for every output alike.
#include "cli_test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace svogi::clitest;

namespace {

// A fresh, empty folder for one test.
fs::path freshDir(const std::string& name) {
    const fs::path dir = tempDir() / ("output_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void put(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

// Every name in the folder, recursively (temporaries start with a dot: they are listed too).
std::set<std::string> entries(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        names.insert(e.path().lexically_relative(dir).string());
    return names;
}

// One triangle: a scene every command loads in a moment.
const char* const kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

std::vector<std::string> smallRender(const std::string& scene) {
    return {"render", scene, "--res", "16", "--size", "16x16"};
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

// A refused or failed run: exit code 1, one line on stderr with each of the words, and no
// "wrote" on stdout.
void expectFailure(const RunResult& r, const std::vector<std::string>& words) {
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    for (const std::string& w : words)
        EXPECT_NE(r.err.find(w), std::string::npos) << "expected '" << w << "' in " << r.err;
    EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
}

// Refused before any work: the render's stage table was never printed.
void expectRefusedBeforeWork(const RunResult& r, const std::vector<std::string>& words) {
    expectFailure(r, words);
    EXPECT_EQ(r.out.find("image mean"), std::string::npos) << "the render ran: " << r.out;
    EXPECT_EQ(r.out.find("grid:"), std::string::npos) << "the export ran: " << r.out;
}

bool haveCommand(const std::string& command, const std::string& option) {
    const RunResult r = runSvogi({command, "--help"});
    return r.exitCode == 0 && r.out.find(option) != std::string::npos;
}

}  // namespace

TEST(CliOutput, AnOutputThatIsAnInputIsRefusedBeforeWorkAndTheInputIsKept) {
    const fs::path dir = freshDir("input");
    const fs::path scene = dir / "scene.obj";
    put(scene, kTriangle);
    fs::create_symlink("scene.obj", dir / "link.json");
    fs::create_symlink("scene.obj", dir / "link.png");
    for (const fs::path& alias : {scene, dir / "." / "scene.obj", dir / "link.json"}) {
        expectRefusedBeforeWork(
            runSvogi(with(smallRender(scene.string()), {"--report", alias.string()})),
            {"--report", alias.string(), "input"});
        EXPECT_EQ(readFile(scene), kTriangle) << alias;
    }
    expectRefusedBeforeWork(
        runSvogi(with(smallRender(scene.string()), {"--out", (dir / "link.png").string()})),
        {"--out", "input"});
    EXPECT_EQ(readFile(scene), kTriangle);
    if (haveCommand("validate", "--images")) {
        expectRefusedBeforeWork(runSvogi({"validate", scene.string(), "--res", "16", "--report",
                                          (dir / "link.json").string()}),
                                {"--report", "input"});
        EXPECT_EQ(readFile(scene), kTriangle);
    }
    if (haveCommand("export", "--vdb")) {  // a folder that holds the input is refused too
        expectRefusedBeforeWork(
            runSvogi({"export", scene.string(), "--res", "16", "--mitsuba", dir.string()}),
            {"--mitsuba", "input"});
        EXPECT_EQ(entries(dir), (std::set<std::string>{"scene.obj", "link.json", "link.png"}));
    }
}

TEST(CliOutput, ReportEqualToOutIsRefused) {
    const fs::path dir = freshDir("same");
    const fs::path image = dir / "a.png";
    for (const fs::path& report : {image, dir / "." / "a.png"})
        expectRefusedBeforeWork(
            runSvogi(with(smallRender("cornell"),
                          {"--out", image.string(), "--report", report.string()})),
            {"--report", "--out"});
    EXPECT_TRUE(entries(dir).empty());
}

TEST(CliOutput, AWriteToAFullDeviceExitsOneAndLeavesNoFileAndNoTemporary) {
    const fs::path dir = freshDir("full");
    for (const char* name : {"full.png", "full.exr", "full.json"})
        fs::create_symlink("/dev/full", dir / name);
    const std::set<std::string> links{"full.png", "full.exr", "full.json"};
    for (const char* image : {"full.png", "full.exr"}) {
        expectFailure(runSvogi(with(smallRender("cornell"), {"--out", (dir / image).string()})),
                      {image, "No space left on device"});
        EXPECT_EQ(entries(dir), links);
    }
    // The image is fine, the report is not: neither is left claiming success.
    expectFailure(
        runSvogi(with(smallRender("cornell"), {"--out", (dir / "ok.png").string(), "--report",
                                               (dir / "full.json").string()})),
        {"full.json", "No space left on device"});
    EXPECT_EQ(entries(dir), links);
}

TEST(CliOutput, AnExistingOutputIsLeftIntactWhenTheRunFails) {
    const fs::path dir = freshDir("intact");
    const fs::path image = dir / "keep.png";
    put(image, "the image of an earlier run");
    put(dir / "afile", "");
    fs::create_symlink("/dev/full", dir / "full.json");
    // Refused before the work (a file where the report's folder should be) ...
    expectRefusedBeforeWork(
        runSvogi(with(smallRender("cornell"),
                      {"--out", image.string(), "--report", (dir / "afile" / "r.json").string()})),
        {"afile", "not a folder"});
    EXPECT_EQ(readFile(image), "the image of an earlier run");
    // ... or failed after it (the report's disk is full).
    expectFailure(runSvogi(with(smallRender("cornell"), {"--out", image.string(), "--report",
                                                         (dir / "full.json").string()})),
                  {"No space left on device"});
    EXPECT_EQ(readFile(image), "the image of an earlier run");
    EXPECT_EQ(entries(dir), (std::set<std::string>{"keep.png", "afile", "full.json"}));
}

TEST(CliOutput, OneFolderRuleForEveryOutput) {
    const fs::path dir = freshDir("folders");
    put(dir / "afile", "");
    const fs::path scene = dir / "scene.obj";
    put(scene, kTriangle);
    const bool exportCommand = haveCommand("export", "--vdb");
    const bool validateCommand = haveCommand("validate", "--images");
    const fs::path blocked = dir / "afile";
    // A file where a folder is needed: refused before the work, for every output alike.
    std::vector<std::pair<std::string, std::vector<std::string>>> runs = {
        {"--out", with(smallRender("cornell"), {"--out", (blocked / "x.png").string()})},
        {"--report", with(smallRender("cornell"), {"--report", (blocked / "r.json").string()})}};
    if (exportCommand) {
        runs.push_back(
            {"--vdb", {"export", "cornell", "--res", "16", "--vdb", (blocked / "x.vdb").string()}});
        runs.push_back(
            {"--mitsuba",
             {"export", "cornell", "--res", "16", "--mitsuba", (blocked / "m").string()}});
    }
    if (validateCommand)
        runs.push_back(
            {"--images",
             {"validate", scene.string(), "--res", "16", "--images", (blocked / "i").string()}});
    for (const auto& [option, args] : runs)
        expectRefusedBeforeWork(runSvogi(args), {option, blocked.string(), "not a folder"});
    EXPECT_EQ(entries(dir), (std::set<std::string>{"afile", "scene.obj"}));

    // Missing folders are made, for every output alike.
    const RunResult render = runSvogi(
        with(smallRender("cornell"), {"--out", (dir / "o1" / "a" / "x.png").string(), "--report",
                                      (dir / "o2" / "b" / "r.json").string()}));
    ASSERT_EQ(render.exitCode, 0) << render.err;
    EXPECT_TRUE(fs::is_regular_file(dir / "o1" / "a" / "x.png"));
    EXPECT_TRUE(fs::is_regular_file(dir / "o2" / "b" / "r.json"));
    if (exportCommand) {
        const RunResult e = runSvogi({"export", "cornell", "--res", "16", "--vdb",
                                      (dir / "o3" / "c" / "x.vdb").string(), "--mitsuba",
                                      (dir / "o4" / "d").string(), "--size", "16x16"});
        ASSERT_EQ(e.exitCode, 0) << e.err;
        EXPECT_TRUE(fs::is_regular_file(dir / "o3" / "c" / "x.vdb"));
        EXPECT_TRUE(fs::is_regular_file(dir / "o4" / "d" / "scene.xml"));
    }
    if (validateCommand) {
        const RunResult v = runSvogi({"validate", scene.string(), "--res", "16", "--quiet",
                                      "--images", (dir / "o5" / "e").string()});
        ASSERT_EQ(v.exitCode, 0) << v.err;
        EXPECT_TRUE(fs::is_regular_file(dir / "o5" / "e" / "overview.png"));
    }
    for (const std::string& name : entries(dir))
        EXPECT_EQ(name.find(".svogi-"), std::string::npos) << "a temporary is left: " << name;
}

TEST(CliOutput, AFailedExportOrValidateLeavesNoneOfItsOutputs) {
    const fs::path dir = freshDir("all_or_nothing");
    fs::create_symlink("/dev/full", dir / "full.vdb");
    fs::create_symlink("/dev/full", dir / "full.json");
    const std::set<std::string> links{"full.vdb", "full.json"};
    if (haveCommand("export", "--vdb")) {
        expectFailure(runSvogi({"export", "cornell", "--res", "16", "--size", "16x16", "--vdb",
                                (dir / "full.vdb").string(), "--mitsuba", (dir / "m").string()}),
                      {"full.vdb", "No space left on device"});
        EXPECT_EQ(entries(dir), links) << "the Mitsuba folder of a failed run is left";
    }
    if (haveCommand("validate", "--images")) {
        const fs::path scene = tempDir() / "output_triangle.obj";
        put(scene, kTriangle);
        const RunResult r =
            runSvogi({"validate", scene.string(), "--res", "16", "--quiet", "--images",
                      (dir / "images").string(), "--report", (dir / "full.json").string()});
        EXPECT_EQ(r.exitCode, 1) << r.err;
        EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
        EXPECT_EQ(entries(dir), links) << "the images folder of a failed run is left";
    }
}
