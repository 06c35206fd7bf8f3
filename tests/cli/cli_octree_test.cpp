// svogi render --volume: the octree (default) and the dense volume from the command line, the
// octree's memory report, and the error for an unknown volume.
#include "cli_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using namespace svogi::clitest;

TEST(CliRenderOctree, ReportsTheOctreeStagesAndItsMemory) {
    const fs::path report = tempDir() / "cornell_octree.json";
    const RunResult r = runSvogi({"render", "cornell", "--volume", "octree", "--res", "32",
                                  "--size", "16x16", "--report", report.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(readFile(report));
    EXPECT_EQ(j["options"]["volume"], "octree");
    for (const char* stage : {"voxelize_fragments", "octree_build", "octree_leaves", "octree_cells",
                              "octree_inject", "octree_filter"}) {
        bool ran = false;
        for (const auto& d : j["stage_plan"])
            if (d["stage"] == stage)
                ran = d["ran"].get<bool>();
        EXPECT_TRUE(ran) << stage;
    }
    const nlohmann::json& v = j["volume"];
    EXPECT_EQ(v["kind"], "octree");
    EXPECT_EQ(v["levels"], 6);  // log2(32) + 1
    EXPECT_EQ(v["nodes_per_level"].size(), 6u);
    EXPECT_EQ(v["nodes_per_level"][0], 8);
    for (const char* key : {"fragment_list", "node_pool", "node_cells", "leaf_attributes",
                            "brick_pool", "filter_peak", "total"})
        EXPECT_GT(v["bytes"][key].get<std::size_t>(), 0u) << key;
    // The filter's values are scratch: freed after it ran, counted in its peak.
    EXPECT_EQ(v["bytes"]["node_values"].get<std::size_t>(), 0u);
    EXPECT_EQ(v["bytes"]["directional_values"].get<std::size_t>(), 0u);
    EXPECT_GT(v["bytes"]["filter_peak"].get<std::size_t>(),
              v["bytes"]["brick_pool"].get<std::size_t>() +
                  v["bytes"]["directional_brick_pool"].get<std::size_t>());
    EXPECT_EQ(v["options"]["brick_format"], "rgba16f");
    EXPECT_GT(v["occupied_leaves"].get<std::size_t>(), 0u);
    // One definition with svogi bench's (CliBench.*): the octree and its injected radiance over
    // the occupied leaves.
    const std::size_t structure = j["memory_bytes"]["octree_volume"].get<std::size_t>() +
                                  j["memory_bytes"]["octree_inject"].get<std::size_t>();
    EXPECT_GT(j["memory_bytes"]["octree_inject"].get<std::size_t>(), 0u);
    EXPECT_EQ(v["voxel_structure_bytes"].get<std::size_t>(), structure);
    EXPECT_NEAR(v["bytes_per_occupied_voxel"].get<double>(),
                static_cast<double>(structure) / v["occupied_leaves"].get<double>(), 1e-9);
    EXPECT_GT(v["dense_bytes_same_resolution"]["anisotropic"].get<std::size_t>(),
              v["dense_bytes_same_resolution"]["isotropic"].get<std::size_t>());
    EXPECT_GT(j["memory_bytes"]["octree_volume"].get<std::size_t>(), 0u);
    EXPECT_FALSE(j["memory_bytes"].contains("dense_volume"));
}

TEST(CliRenderOctree, DenseVolumeStillRenders) {
    const fs::path report = tempDir() / "cornell_dense.json";
    const RunResult r = runSvogi({"render", "cornell", "--volume", "dense", "--res", "32", "--size",
                                  "16x16", "--report", report.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(readFile(report));
    EXPECT_EQ(j["options"]["volume"], "dense");
    EXPECT_GT(j["memory_bytes"]["dense_volume"].get<std::size_t>(), 32u * 32u * 32u * 4u);
    EXPECT_FALSE(j["memory_bytes"].contains("octree_volume"));
}

TEST(CliRenderOctree, DefaultIsTheOctree) {
    const fs::path report = tempDir() / "cornell_default.json";
    const RunResult r = runSvogi(
        {"render", "cornell", "--res", "16", "--size", "8x8", "--report", report.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(readFile(report))["options"]["volume"], "octree");
}

TEST(CliRenderOctree, UnknownVolumeIsAOneLineError) {
    const RunResult r = runSvogi({"render", "cornell", "--volume", "foo", "--size", "8x8"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--volume foo"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
}

// --voxelize conservative reaches the octree: every voxel a triangle touches becomes a leaf, a
// superset of the thin mode's (the Cornell box's walls lie on voxel planes at some
// resolutions, and conservative mode marks both layers there).
TEST(CliRenderOctree, ConservativeVoxelizationGivesMoreLeaves) {
    const auto leaves = [](const std::string& mode) {
        const fs::path report = tempDir() / ("cornell_" + mode + ".json");
        const RunResult r = runSvogi({"render", "cornell", "--res", "32", "--size", "8x8",
                                      "--voxelize", mode, "--report", report.string()});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        const nlohmann::json j = nlohmann::json::parse(readFile(report));
        EXPECT_EQ(j["options"]["voxelize"], mode);
        return j["volume"]["occupied_leaves"].get<std::size_t>();
    };
    const std::size_t thin = leaves("thin"), conservative = leaves("conservative");
    EXPECT_GT(thin, 0u);
    EXPECT_GT(conservative, thin);
    const RunResult bad = runSvogi({"render", "cornell", "--voxelize", "fat"});
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("--voxelize"), std::string::npos) << bad.err;
}
