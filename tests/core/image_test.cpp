#include "core/io/image.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using svogi::Image;

namespace {

fs::path tempPath(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("svogi_image_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

Image randomHdrImage(int w, int h, unsigned seed) {
    Image img(w, h);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> hdr(-3.0f, 5.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.at(x, y) = glm::vec4(std::exp(hdr(rng)), std::exp(hdr(rng)), 1e-7f * hdr(rng),
                                     0.25f * static_cast<float>(x % 4));
    return img;
}

}  // namespace

TEST(Image, ExrRoundTripIsBitExact) {
    const Image img = randomHdrImage(37, 23, 1);
    const fs::path path = tempPath("round_trip.exr");
    svogi::writeImage(path, img);
    const Image back = svogi::readImage(path);
    ASSERT_EQ(back.width(), 37);
    ASSERT_EQ(back.height(), 23);
    EXPECT_EQ(std::memcmp(back.data(), img.data(), sizeof(float) * 4 * 37 * 23), 0);
    EXPECT_EQ(back.at(3, 0).w, 0.75f);
}

TEST(Image, PngRoundTripIsWithinOneSrgbStep) {
    Image img(64, 4);
    for (int x = 0; x < 64; ++x)
        for (int y = 0; y < 4; ++y) {
            const float v = static_cast<float>(x) / 63.0f;
            img.at(x, y) = glm::vec4(v, v * v, 1.0f - v, 1.0f);
        }
    const fs::path path = tempPath("round_trip.png");
    svogi::writeImage(path, img);
    const Image back = svogi::readImage(path);
    ASSERT_EQ(back.width(), 64);
    for (int x = 0; x < 64; ++x)
        for (int c = 0; c < 3; ++c) {
            // Compare in the encoded domain: at most one 8-bit sRGB step (rounding gives half).
            const float want = svogi::linearToSrgb(img.at(x, 2)[c]);
            const float got = svogi::linearToSrgb(back.at(x, 2)[c]);
            EXPECT_LE(std::abs(want - got), 0.5f / 255.0f + 1e-5f) << "x " << x << " c " << c;
        }
    // Out-of-range and non-finite values are clamped, not wrapped.
    Image extreme(2, 1);
    extreme.at(0, 0) = glm::vec4(100.0f, -1.0f, NAN, 1.0f);
    extreme.at(1, 0) = glm::vec4(INFINITY, 0.5f, 0.0f, 1.0f);
    svogi::writeImage(tempPath("extreme.png"), extreme);
    const Image e = svogi::readImage(tempPath("extreme.png"));
    EXPECT_FLOAT_EQ(e.at(0, 0).x, 1.0f);
    EXPECT_FLOAT_EQ(e.at(0, 0).y, 0.0f);
    EXPECT_FLOAT_EQ(e.at(0, 0).z, 0.0f);
    EXPECT_FLOAT_EQ(e.at(1, 0).x, 1.0f);
}

TEST(Image, SrgbTransferMatchesTheStandard) {
    EXPECT_FLOAT_EQ(svogi::linearToSrgb(0.0f), 0.0f);
    EXPECT_FLOAT_EQ(svogi::linearToSrgb(1.0f), 1.0f);
    EXPECT_NEAR(svogi::linearToSrgb(0.0031308f), 0.04045f, 1e-6f);  // the two branches meet
    EXPECT_NEAR(svogi::linearToSrgb(0.5f), 0.7353569f, 1e-6f);
    EXPECT_NEAR(svogi::srgbToLinear(0.5f), 0.2140411f, 1e-6f);
    for (int i = 0; i <= 100; ++i) {
        const float v = static_cast<float>(i) / 100.0f;
        EXPECT_NEAR(svogi::srgbToLinear(svogi::linearToSrgb(v)), v, 1e-6f);
    }
}

TEST(Image, FlipAndFiniteness) {
    Image img(2, 3);
    img.at(0, 0) = glm::vec4(1.0f);
    img.flipVertically();
    EXPECT_EQ(img.at(0, 2), glm::vec4(1.0f));
    EXPECT_EQ(img.at(0, 0), glm::vec4(0.0f));
    EXPECT_TRUE(img.isFinite());
    img.at(1, 1).y = NAN;
    EXPECT_FALSE(img.isFinite());
}

TEST(Image, BadFilesNameTheFile) {
    const fs::path missing = tempPath("does_not_exist.exr");
    try {
        svogi::readImage(missing);
        FAIL() << "no error";
    } catch (const svogi::Error& e) {
        EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
    }
    const fs::path garbage = tempPath("garbage.png");
    { std::ofstream(garbage) << "this is not a png"; }
    EXPECT_THROW(svogi::readImage(garbage), svogi::Error);
    EXPECT_THROW(svogi::writeImage(tempPath("x.bmpx"), Image(1, 1)), svogi::Error);
    EXPECT_THROW(Image(0, 4), svogi::Error);
}

// A PNG or EXR writer may not report a full disk by itself: the bytes are encoded in
// memory and written with every write checked (core/output_files.hpp).
TEST(Image, AWriteToAFullDeviceThrowsWithItsCauseAndLeavesNothing) {
    const fs::path dir = tempPath("full_device");
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const char* name : {"full.png", "full.exr"}) {
        fs::create_symlink("/dev/full", dir / name);
        try {
            svogi::writeImage(dir / name, Image(4, 4, glm::vec4(0.5f)));
            ADD_FAILURE() << name << ": no error";
        } catch (const svogi::Error& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos)
                << e.what();
        }
    }
    std::vector<std::string> left;
    for (const auto& entry : fs::directory_iterator(dir))
        left.push_back(entry.path().filename().string());
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (std::vector<std::string>{"full.exr", "full.png"})) << "a temporary is left";
}

TEST(Image, EncodedBytesAreTheFileWriteImageWrites) {
    const Image img = randomHdrImage(9, 5, 3);
    for (const char* name : {"encoded.png", "encoded.exr"}) {
        const fs::path path = tempPath(name);
        svogi::writeImage(path, img);
        std::ifstream f(path, std::ios::binary);
        const std::string file((std::istreambuf_iterator<char>(f)),
                               std::istreambuf_iterator<char>());
        EXPECT_EQ(file, svogi::encodeImage(path, img)) << name;
    }
}
