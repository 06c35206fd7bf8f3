// svogi render --dynamic NAME --path ... --frames N, and svogi bench dynamic, end to end: the
// frames after the first re-voxelize only the dynamic mesh and say so, the last image is the
// path's end, both updates agree, and bad names, paths and frame counts are one-line errors;
// the bench's motion rows (issue 26's motion metric) hold finite figures that the frames it saves
// give again when recomputed here.
#include "cli_test_support.hpp"

#include "core/io/image.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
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
        // A sequence accumulates the gather over frames by default (docs/cone_model.md 7).
        EXPECT_GT(j["options"]["cone_trace"]["temporal_history"].get<double>(), 0.0);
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
    const RunResult r = runSvogi({"bench", "dynamic", "--no-motion", "--scenes", "cornell", "--res",
                                  "16", "--frames", "1", "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_TRUE(fs::exists(out / "dynamic.md"));
    const nlohmann::json j = readJson(out / "dynamic.json");
    ASSERT_EQ(j["rows"].size(), 4u);  // octree and dense, full and partial
    EXPECT_TRUE(j["motion"].empty());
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

// The motion figures recomputed from the saved frames and mask by the definition in
// docs/dynamic_objects.md, written out here without core/compare/motion_metrics: luminance, the
// image mean over every pixel and frame, the counted pixels (the sum of their steps above the
// threshold times the mean), their path over their end-to-end change, and their largest step.
struct Recomputed {
    double pathRatio = 0.0, maxStep = 0.0;
    std::size_t changing = 0;
};

Recomputed recomputeMotion(const fs::path& dir, const nlohmann::json& row) {
    std::vector<Image> frames;
    for (const nlohmann::json& name : row["frame_files"])
        frames.push_back(readImage(dir / name.get<std::string>()));
    const Image mask = readImage(dir / row["mask_file"].get<std::string>());
    const auto lum = [](const glm::vec4& c) {
        return 0.2126 * double(c.r) + 0.7152 * double(c.g) + 0.0722 * double(c.b);
    };
    double mean = 0.0;
    for (const Image& f : frames)
        for (const glm::vec4& c : f.pixels())
            mean += lum(c);
    mean /= double(frames.size() * frames[0].pixels().size());
    const double threshold = row["change_threshold"].get<double>() * mean;
    Recomputed out;
    double path = 0.0, endToEnd = 0.0;
    for (int y = 0; y < mask.height(); ++y)
        for (int x = 0; x < mask.width(); ++x) {
            if (mask.at(x, y).r < 0.5f)
                continue;
            double pixelPath = 0.0, pixelMax = 0.0;
            for (std::size_t k = 0; k + 1 < frames.size(); ++k) {
                const double step = std::abs(lum(frames[k + 1].at(x, y)) - lum(frames[k].at(x, y)));
                pixelPath += step;
                pixelMax = std::max(pixelMax, step);
            }
            if (!(pixelPath > threshold))
                continue;
            ++out.changing;
            path += pixelPath;
            endToEnd += std::abs(lum(frames.back().at(x, y)) - lum(frames.front().at(x, y)));
            out.maxStep = std::max(out.maxStep, pixelMax / mean);
        }
    out.pathRatio = path / endToEnd;
    return out;
}

TEST(CliDynamic, BenchMotionRowsAreFiniteAndAgreeWithTheirSavedFrames) {
    const fs::path out = tempDir() / "dynamic_motion";
    const RunResult r =
        runSvogi({"bench", "dynamic", "--motion-only", "--volumes", "octree", "--res", "16",
                  "--size", "32x32", "--save-images", "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("motion cornell"), std::string::npos) << r.out;
    const std::string table = readFile(out / "dynamic.md");
    EXPECT_NE(table.find("path ratio"), std::string::npos) << table;
    const nlohmann::json j = readJson(out / "dynamic.json");
    EXPECT_TRUE(j["rows"].empty());  // --motion-only
    // Without temporal history (the voxels' own popping), then with the default's.
    ASSERT_EQ(j["motion"].size(), 2u);
    EXPECT_EQ(j["motion"][0]["temporal_history"].get<double>(), 0.0);
    EXPECT_GT(j["motion"][1]["temporal_history"].get<double>(), 0.0);
    EXPECT_LT(j["motion"][1]["path_ratio"].get<double>(),
              j["motion"][0]["path_ratio"].get<double>());
    for (const nlohmann::json& row : j["motion"]) {
        SCOPED_TRACE(row["temporal_history"].get<double>());
        EXPECT_EQ(row["volume"], "octree");
        EXPECT_EQ(row["mode"], "indirect");
        EXPECT_EQ(row["steps"], 16);
        EXPECT_EQ(row["frames"], 17);
        EXPECT_NEAR(row["step_voxels"].get<double>(), 0.125, 1e-9);
        EXPECT_EQ(row["pixels"], 32u * 32u);
        for (const char* key : {"path_ratio", "p99_step", "max_step", "image_mean", "voxel_size",
                                "step_length", "path_sum", "end_to_end_sum"}) {
            ASSERT_TRUE(row[key].is_number()) << key << ": " << row;
            EXPECT_TRUE(std::isfinite(row[key].get<double>())) << key;
        }
        const double pathRatio = row["path_ratio"].get<double>();
        // The triangle inequality: a path is at least as long as its ends are apart.
        EXPECT_GE(pathRatio, 1.0 - 1e-9);
        EXPECT_GE(row["max_step"].get<double>(), row["p99_step"].get<double>());
        EXPECT_GT(row["p99_step"].get<double>(), 0.0);
        // The block's pixels are left out, and the block moves, so some static light changes.
        const std::size_t statics = row["static_pixels"].get<std::size_t>();
        EXPECT_LT(statics, 32u * 32u);
        EXPECT_GT(statics, 32u * 32u / 2);
        EXPECT_GT(row["changing_pixels"].get<std::size_t>(), 0u);
        EXPECT_LE(row["changing_pixels"].get<std::size_t>(), statics);

        const fs::path frames = out / "motion_frames";
        ASSERT_EQ(row["frame_files"].size(), 17u);
        const Recomputed again = recomputeMotion(frames, row);
        EXPECT_EQ(again.changing, row["changing_pixels"].get<std::size_t>());
        EXPECT_NEAR(again.pathRatio, pathRatio, 1e-9 * pathRatio);
        EXPECT_NEAR(again.maxStep, row["max_step"].get<double>(), 1e-9);
    }
}

}  // namespace
}  // namespace svogi::clitest
