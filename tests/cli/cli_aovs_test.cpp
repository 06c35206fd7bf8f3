// svogi render --aovs: one multi-channel EXR with the frame, each term and the G-buffer's
// attributes under the names compositing tools read (gpu/frame/frame_aovs.hpp), each term equal
// to the image `--mode TERM` renders alone.
#include "cli_test_support.hpp"
#include "core/io/image.hpp"
#include "core/io/image_channels.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace svogi::clitest;

namespace {

const std::vector<std::string> kScene = {"render", "cornell", "--volume", "dense",
                                         "--res",  "32",      "--size",   "48x40"};

std::vector<std::string> withArgs(std::vector<std::string> extra) {
    std::vector<std::string> args = kScene;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

// Channel c (0 = R) of an image file, as the channel vectors are laid out.
std::vector<float> channelOf(const svogi::Image& image, int c) {
    std::vector<float> out;
    for (const glm::vec4& p : image.pixels())
        out.push_back(p[c]);
    return out;
}

}  // namespace

TEST(CliRender, AovsHoldTheFrameEachTermAndTheGBufferUnderCompositingNames) {
    const fs::path dir = tempDir() / "aovs";
    fs::remove_all(dir);
    const fs::path layers = dir / "layers.exr", report = dir / "frame.json";
    const RunResult r = runSvogi(withArgs({"--out", (dir / "gi.exr").string(), "--aovs",
                                           layers.string(), "--report", report.string()}));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("wrote " + layers.string()), std::string::npos) << r.out;

    const svogi::ImageChannels aovs = svogi::readExrChannels(layers);
    ASSERT_EQ(aovs.width, 48);
    ASSERT_EQ(aovs.height, 40);
    for (const char* name : {"R", "G", "B", "A", "direct.R", "indirect.G", "specular.B", "ao.Y",
                             "albedo.R", "emission.G", "N.X", "N.Y", "N.Z", "Z"})
        EXPECT_NO_THROW((void)aovs.index(name)) << name;
    const nlohmann::json j = nlohmann::json::parse(readFile(report));
    EXPECT_EQ(j["aovs"]["channels"].size(), aovs.names.size());

    // The beauty layer is the frame, and each term is what --mode TERM renders, bit for bit.
    const svogi::Image gi = svogi::readImage(dir / "gi.exr");
    for (int c = 0; c < 4; ++c)
        EXPECT_EQ(aovs.channel(std::string(1, "RGBA"[c])), channelOf(gi, c)) << "RGBA"[c];
    for (const char* term : {"direct", "indirect", "specular", "ao"}) {
        const fs::path alone = dir / (std::string(term) + ".exr");
        const RunResult t = runSvogi(withArgs({"--mode", term, "--out", alone.string()}));
        ASSERT_EQ(t.exitCode, 0) << t.err;
        const svogi::Image image = svogi::readImage(alone);
        if (std::string(term) == "ao") {
            EXPECT_EQ(aovs.channel("ao.Y"), channelOf(image, 0));
            continue;
        }
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(aovs.channel(std::string(term) + "." + "RGB"[c]), channelOf(image, c))
                << term << "."
                << "RGB"[c];
    }

    // The G-buffer: unit normals and positive depths where a surface is seen (everywhere in
    // the box's view but the open front's edges), the ceiling light's emission somewhere, and
    // the red wall's albedo (0.57, 0.043, 0.044) on the left.
    const std::vector<float> z = aovs.channel("Z"), nx = aovs.channel("N.X"),
                             ny = aovs.channel("N.Y"), nz = aovs.channel("N.Z"),
                             emission = aovs.channel("emission.R"), red = aovs.channel("albedo.R"),
                             green = aovs.channel("albedo.G");
    int seen = 0, emitting = 0, reddish = 0;
    for (std::size_t p = 0; p < z.size(); ++p) {
        if (z[p] >= 1e9f)
            continue;
        ++seen;
        EXPECT_GT(z[p], 0.0f);
        EXPECT_NEAR(std::sqrt(nx[p] * nx[p] + ny[p] * ny[p] + nz[p] * nz[p]), 1.0f, 2e-3f);
        emitting += emission[p] > 0.0f;
        reddish += red[p] > 0.5f && green[p] < 0.1f;
    }
    EXPECT_GT(seen, 48 * 40 / 2);
    EXPECT_GT(emitting, 0);
    EXPECT_GT(reddish, 48 * 40 / 20);
}

TEST(CliRender, AovsMustBeAnExrFile) {
    const RunResult r = runSvogi(withArgs({"--aovs", (tempDir() / "layers.png").string()}));
    expectOneLineError(r, {"--aovs", "layers.png", ".exr"});
}
