// svogi render --dynamic NAME --path ... --frames N, and svogi bench --dynamic, end to end: the
// frames after the first re-voxelize only the dynamic mesh and say so, the last image is the
// path's end, both updates agree, and bad names, paths and frame counts are one-line errors.
#include "cli_test_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace svogi::clitest {
namespace {

namespace fs = std::filesystem;

nlohmann::json readJson(const fs::path& path) {
    std::ifstream f(path);
    return nlohmann::json::parse(f);
}

void expectError(const RunResult& r, const std::string& words) {
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << "expected '" << words << "' in " << r.err;
}

TEST(CliDynamic, FramesAlongAPathReVoxelizeOnlyTheDynamicMesh) {
    for (const char* volume : {"octree", "dense"}) {
        SCOPED_TRACE(volume);
        const fs::path report = tempDir() / fmt::format("dynamic_{}.json", volume);
        const RunResult r =
            runSvogi({"render", "cornell", "--volume", volume, "--res", "16", "--size", "32x32",
                      "--cones", "3", "--dynamic", "short_block", "--path", "0,0,0;0.06,0,0.03",
                      "--frames", "3", "--report", report.string()});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_NE(r.out.find("frame 1/3"), std::string::npos) << r.out;
        const nlohmann::json j = readJson(report);
        ASSERT_EQ(j["frame_times"].size(), 3u);
        EXPECT_EQ(j["frame_times"][0]["voxelization"], "full voxelization");
        for (int f = 1; f < 3; ++f)
            EXPECT_NE(j["frame_times"][f]["voxelization"].get<std::string>().find(
                          "dynamic meshes only: 10 of 32 triangles"),
                      std::string::npos)
                << j["frame_times"][f];
        EXPECT_EQ(j["options"]["dynamic_update"], "partial");
        EXPECT_TRUE(j["options"].contains("grid_bounds"));  // the path's sweep
    }
}

TEST(CliDynamic, PartialAndFullUpdatesGiveTheSameImage) {
    std::vector<double> means;
    for (const char* update : {"partial", "full"}) {
        const fs::path report = tempDir() / fmt::format("dynamic_update_{}.json", update);
        const RunResult r =
            runSvogi({"render", "cornell", "--res", "16", "--size", "32x32", "--cones", "3",
                      "--dynamic", "short_block", "--path", "0,0,0;0.06,0,0.03", "--frames", "2",
                      "--dynamic-update", update, "--report", report.string()});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const nlohmann::json j = readJson(report);
        means.push_back(j["image"]["mean_rgb"][0].get<double>() +
                        j["image"]["mean_rgb"][1].get<double>());
        const bool partial = j["frame_times"][1]["voxelization"].get<std::string>().find(
                                 "dynamic meshes only") != std::string::npos;
        EXPECT_EQ(partial, std::string(update) == "partial") << j["frame_times"][1];
    }
    EXPECT_NEAR(means[0], means[1], 1e-6 * means[1]);
}

TEST(CliDynamic, BadNamesPathsAndCountsAreClearErrors) {
    expectError(runSvogi({"render", "cornell", "--dynamic", "teapot"}), "--dynamic teapot");
    expectError(runSvogi({"render", "cornell", "--path", "0,0,0;1,0,0"}),
                "has none: mark them with --dynamic");
    expectError(runSvogi({"render", "cornell", "--dynamic", "short_block", "--path", "0,0"}),
                "--path '0,0'");
    expectError(runSvogi({"render", "cornell", "--dynamic", "short_block", "--path", "0,0,nan"}),
                "not a finite number");
    expectError(runSvogi({"render", "cornell", "--frames", "0"}), "--frames 0");
    expectError(runSvogi({"render", "cornell", "--dynamic-update", "some"}),
                "--dynamic-update some");
}

TEST(CliDynamic, BenchComparesBothUpdatesAndFindsTheSameImages) {
    const fs::path out = tempDir() / "dynamic_bench";
    const RunResult r = runSvogi({"bench", "--dynamic", "--scenes", "cornell", "--res", "16",
                                  "--repeats", "1", "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_TRUE(fs::exists(out / "dynamic.md"));
    const nlohmann::json j = readJson(out / "dynamic.json");
    ASSERT_EQ(j["rows"].size(), 4u);  // octree and dense, full and partial
    for (const nlohmann::json& row : j["rows"]) {
        EXPECT_LT(row["difference_from_full"].get<double>(), 1e-5) << row;
        EXPECT_GT(row["voxel_ms"].get<double>(), 0.0) << row;
        if (row["update"] == "partial") {
            EXPECT_GT(row["kept_mib"].get<double>(), 0.0) << row;
            EXPECT_NE(row["voxelization"].get<std::string>().find("dynamic meshes only"),
                      std::string::npos)
                << row;
        }
    }
}

}  // namespace
}  // namespace svogi::clitest
