// Scenes at the edges of what float positions hold (issue 14's stability cases): a room 1e-4 m
// across renders as the same room 1 m across, a room 1 km from the origin as the room at it,
// and a room 1,000 km away (where float32 positions are 6 cm apart) is refused with a message
// that names the file and how near the origin it must be. Both volumes.
#include "cli_test_support.hpp"
#include "core/compare/image_metrics.hpp"
#include "core/io/image.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

namespace fs = std::filesystem;
using namespace svogi::clitest;

namespace {

// A 2 m floor slab with a 0.4 x 0.5 x 0.4 m box on it, scaled by `scale` and moved by `offset`
// along every axis (written with 17 digits, so the file holds the positions exactly as doubles).
fs::path room(const std::string& name, double scale, double offset) {
    const fs::path path = tempDir() / (name + ".obj");
    std::ofstream out(path);
    const double boxes[2][2][3] = {{{-1.0, -0.05, -1.0}, {1.0, 0.0, 1.0}},
                                   {{-0.2, 0.0, -0.2}, {0.2, 0.5, 0.2}}};
    int base = 1;
    for (const auto& box : boxes) {
        for (int c = 0; c < 8; ++c) {
            char line[160];
            std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n",
                          box[(c >> 2) & 1][0] * scale + offset,
                          box[(c >> 1) & 1][1] * scale + offset, box[c & 1][2] * scale + offset);
            out << line;
        }
        const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                 {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
        for (const auto& f : faces)
            out << "f " << base + f[0] << ' ' << base + f[1] << ' ' << base + f[2] << ' '
                << base + f[3] << '\n';
        base += 8;
    }
    return path;
}

svogi::Image render(const fs::path& scene, const std::string& volume) {
    const fs::path out = tempDir() / (scene.stem().string() + "_" + volume + ".exr");
    const RunResult r = runSvogi({"render", scene.string(), "--res", "32", "--volume", volume,
                                  "--size", "48x48", "--out", out.string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return svogi::readImage(out);
}

double relativeRmse(const svogi::Image& test, const svogi::Image& reference) {
    return svogi::rmse(test, reference) / svogi::meanRgb(reference).x;
}

// Every length the frame uses is relative (voxels, shadow texels, the default camera's framing):
// an absolute 1 mm in the default camera and the shadow maps' margins made the tiny room's
// mean 0.0027 instead of 0.125 before. Measured: RMSE 5e-5 of the mean, both volumes.
TEST(CliStability, RoomATenthOfAMillimetreAcrossRendersAsTheRoomOneMetreAcross) {
    const fs::path metre = room("room_metre", 1.0, 0.0);
    const fs::path tiny = room("room_tiny", 1e-4, 0.0);
    for (const char* volume : {"octree", "dense"}) {
        const svogi::Image reference = render(metre, volume);
        ASSERT_GT(svogi::meanRgb(reference).x, 0.05) << volume;
        EXPECT_LT(relativeRmse(render(tiny, volume), reference), 1e-3) << volume;
    }
}

// 1 km away floats are 61 um apart, 1/47 of the shadow maps' texel: the same image but for the
// grazing faces' shadow-map tests. Measured: mean within 0.16%, RMSE 2.4% of the mean.
TEST(CliStability, RoomAKilometreFromTheOriginRendersAsTheRoomAtIt) {
    const fs::path atOrigin = room("room_origin", 1.0, 0.0);
    const fs::path far = room("room_km", 1.0, 1000.0);
    for (const char* volume : {"octree", "dense"}) {
        const svogi::Image reference = render(atOrigin, volume);
        const svogi::Image image = render(far, volume);
        EXPECT_NEAR(svogi::meanRgb(image).x / svogi::meanRgb(reference).x, 1.0, 0.01) << volume;
        EXPECT_LT(relativeRmse(image, reference), 0.05) << volume;
    }
}

TEST(CliStability, RoomTooFarFromTheOriginForFloatPositionsIsRefused) {
    const fs::path far = room("room_far", 1.0, 1e6);
    for (const char* volume : {"octree", "dense"}) {
        const RunResult r =
            runSvogi({"render", far.string(), "--res", "32", "--volume", volume, "--size", "16x16",
                      "--out", (tempDir() / "far.exr").string()});
        EXPECT_NE(r.exitCode, 0) << volume;
        EXPECT_NE(r.err.find(far.string()), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("float32 positions are 0.0625 m apart"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("move the scene to within"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(tempDir() / "far.exr"));
    }
}

TEST(CliStability, ResolutionBelowFourIsRefusedWithTheSmallestThatWorks) {
    for (const char* res : {"1", "2", "3"}) {
        const RunResult r = runSvogi({"render", "cornell", "--res", res, "--size", "16x16"});
        EXPECT_NE(r.exitCode, 0) << res;
        EXPECT_NE(r.err.find("power of two of at least 4"), std::string::npos) << r.err;
    }
    const RunResult r = runSvogi({"render", "cornell", "--res", "4", "--size", "16x16", "--out",
                                  (tempDir() / "res4.exr").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
}

// An emitter brighter than fp16's largest value (65504) cannot be voxelized: it was clamped to
// it without a word; now the frame is refused, naming the file and the material. Just below it
// renders, finite.
TEST(CliStability, EmissionAboveTheLargestHalfIsRefusedAndBelowItRenders) {
    const fs::path mtl = tempDir() / "glow.mtl";
    const fs::path obj = tempDir() / "glow.obj";
    std::ofstream(obj) << "mtllib glow.mtl\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\n"
                          "v -0.2 0.5 0\nv 0.2 0.5 0\nv 0 0.9 0\nusemtl floor\nf 1 2 3 4\n"
                          "usemtl lamp\nf 5 6 7\n";
    for (const auto& [ke, refused] : {std::pair{"100000", true}, std::pair{"60000", false}}) {
        std::ofstream(mtl) << "newmtl floor\nKd 0.8 0.8 0.8\nnewmtl lamp\nKd 0 0 0\nKe " << ke
                           << " " << ke << " " << ke << "\n";
        const fs::path out = tempDir() / "glow.exr";
        fs::remove(out);
        const RunResult r = runSvogi(
            {"render", obj.string(), "--res", "16", "--size", "16x16", "--out", out.string()});
        if (refused) {
            EXPECT_NE(r.exitCode, 0);
            EXPECT_NE(r.err.find(obj.string()), std::string::npos) << r.err;
            EXPECT_NE(r.err.find("material 'lamp' emits 100000"), std::string::npos) << r.err;
            EXPECT_NE(r.err.find("65504"), std::string::npos) << r.err;
            EXPECT_FALSE(fs::exists(out));
        } else {
            ASSERT_EQ(r.exitCode, 0) << r.err;
            const glm::dvec3 mean = svogi::meanRgb(svogi::readImage(out));
            EXPECT_TRUE(std::isfinite(mean.x) && mean.x > 0.0) << mean.x;
        }
    }
}

}  // namespace

namespace {

// svogi bench stability: every edge case through both volumes (tools/stability_suite.cpp),
// the grid rows up to 16^3 here. Each row renders finite (or black, or as the case it must
// equal) or is refused with the words it must say; the table holds one line per case.
TEST(CliStability, BenchStabilitySuitePassesEveryRow) {
    const fs::path dir = tempDir() / "stability";
    const RunResult r = runSvogi({"bench", "stability", "--max-res", "16", "--out", dir.string()});
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("0 failed"), std::string::npos) << r.out;
    const std::string table = readFile(dir / "stability.md");
    EXPECT_EQ(table.find("FAILED"), std::string::npos) << table;
    for (const char* row : {"| geometry | the room 1e6 m from the origin", "| grid | 16^3 |",
                            "| cones | aperture 180 degrees |", "| emission |",
                            "| lights and camera | a point light inside the closed box |"})
        EXPECT_NE(table.find(row), std::string::npos) << row;
}

}  // namespace
