// Light and view from the command line (`--sun`, `--light`, the default sun, `--eye`): a scene
// without any light source gets the default sun and a warning naming it, and the light it gets
// is the one asked for, checked against Lambert's law on a plane (phong view: unshadowed direct
// light); a camera placed with --eye/--target sees what it must.
#include "cli_test_support.hpp"
#include "core/io/image.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace svogi::clitest;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A 2 m square through the origin facing (0, 1, 1)/sqrt(2), towards the default camera (on +z,
// slightly above) and the sky; white (the OBJ default material); no lights, no emission.
fs::path tiltedPlane() {
    const fs::path p = tempDir() / "tilted_plane.obj";
    std::ofstream(p) << "v -1 -1 1\nv 1 -1 1\nv 1 1 -1\nv -1 1 -1\nf 1 2 3 4\n";
    return p;
}

// Radiances of the pixels that see the plane (the background is black).
std::vector<float> litPixels(const svogi::Image& image) {
    std::vector<float> values;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (image.at(x, y).r > 0.0f)
                values.push_back(image.at(x, y).r);
    return values;
}

RunResult render(const std::string& mode, const fs::path& out,
                 const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"render", tiltedPlane().string(),
                                     "--res",  "16",
                                     "--size", "64x64",
                                     "--mode", mode,
                                     "--out",  out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return runSvogi(args);
}

}  // namespace

TEST(CliLighting, SceneWithoutLightGetsTheDefaultSunAndAWarning) {
    const fs::path out = tempDir() / "default_sun.exr";
    const RunResult r = render("phong", out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string printed = r.out + r.err;
    EXPECT_NE(printed.find("tilted_plane.obj: the scene has no lights and no emissive material: "
                           "lit by the default sun (--sun 60,70,3)"),
              std::string::npos)
        << printed;
    // Lambert: L = albedo / pi * E * cos(theta), the sun at azimuth 60, elevation 70 degrees.
    const double az = 60.0 * kPi / 180.0, el = 70.0 * kPi / 180.0;
    const double cosTheta =
        (std::sin(el) + std::cos(az) * std::cos(el)) / std::sqrt(2.0);  // n = (0, 1, 1)/sqrt 2
    const double expected = 3.0 * cosTheta / kPi;
    const std::vector<float> lit = litPixels(svogi::readImage(out));
    ASSERT_GT(lit.size(), 500u);
    for (float v : lit)
        ASSERT_NEAR(v, expected, 1e-3 * expected);

    // The full solution is lit too (direct light through the shadow cones, plus indirect).
    const fs::path gi = tempDir() / "default_sun_gi.exr";
    ASSERT_EQ(render("gi", gi).exitCode, 0);
    const std::vector<float> giLit = litPixels(svogi::readImage(gi));
    ASSERT_GT(giLit.size(), 500u);
    std::vector<float> sorted = giLit;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_GT(sorted[sorted.size() / 2], 0.5 * expected);
}

TEST(CliLighting, NoDefaultLightLeavesItBlackAndSaysSo) {
    const fs::path out = tempDir() / "unlit.exr";
    const RunResult r = render("gi", out, {"--no-default-light"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE((r.out + r.err)
                  .find("tilted_plane.obj: the scene has no lights and no emissive "
                        "material and --no-default-light is given"),
              std::string::npos)
        << r.out << r.err;
    EXPECT_TRUE(litPixels(svogi::readImage(out)).empty());
}

TEST(CliLighting, SunAndPointLightAreTheOnesAskedFor) {
    // A sun straight along the plane's normal: cos = 1, E = 2.
    const fs::path sun = tempDir() / "sun.exr";
    RunResult r = render("phong", sun, {"--sun", "0,45,2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ((r.out + r.err).find("default sun"), std::string::npos) << r.out;
    for (float v : litPixels(svogi::readImage(sun)))
        ASSERT_NEAR(v, 2.0 / kPi, 1e-3);

    // A point light of 2 W/sr at sqrt(2) m along the normal from the plane's centre: the
    // brightest point, its foot, gets I / d^2 = 1 W/m^2, so L = 1 / pi there and less elsewhere.
    const fs::path point = tempDir() / "point.exr";
    r = render("phong", point, {"--light", "0,1,1,2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<float> lit = litPixels(svogi::readImage(point));
    ASSERT_FALSE(lit.empty());
    const float brightest = *std::max_element(lit.begin(), lit.end());
    EXPECT_LE(brightest, 1.0 / kPi * (1.0 + 1e-3));
    EXPECT_GT(brightest, 0.97 / kPi);
}

TEST(CliLighting, BadLightArgumentsAreClearErrors) {
    const fs::path out = tempDir() / "bad.exr";
    RunResult r = render("phong", out, {"--sun", "45"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--sun '45': 1 numbers given (expected AZIMUTH,ELEVATION[,IRRADIANCE]"),
              std::string::npos)
        << r.err;
    r = render("phong", out, {"--sun", "north,45"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("'north' is not a number"), std::string::npos) << r.err;
    r = render("phong", out, {"--sun", "0,95"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("elevation 95 degrees is outside [-90, 90]"), std::string::npos) << r.err;
    r = render("phong", out, {"--light", "0,1,1,-2"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("intensity -2 is negative"), std::string::npos) << r.err;
    r = render("phong", out, {"--light", "0,1,nan,2"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("nan is not a finite number"), std::string::npos) << r.err;
}

TEST(CliView, EyeAndTargetPlaceTheCamera) {
    // 1 m in front of the plane's centre, along its normal, with a 60 degree field of view: the
    // view is 1.15 m across, inside the 2 m square, so every pixel sees the plane, at the cosine
    // of the default sun.
    const fs::path out = tempDir() / "eye.exr";
    const RunResult r = render(
        "phong", out,
        {"--eye", "0,0.7071068,0.7071068", "--target", "0,0,0", "--fov", "60", "--sun", "0,45,2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const svogi::Image image = svogi::readImage(out);
    EXPECT_EQ(litPixels(image).size(), static_cast<size_t>(image.width() * image.height()));
    for (float v : litPixels(image))
        ASSERT_NEAR(v, 2.0 / kPi, 1e-3);
}

TEST(CliView, BadViewArgumentsAreClearErrors) {
    const fs::path out = tempDir() / "bad_view.exr";
    RunResult r = render("phong", out, {"--eye", "0,1,1"});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("--target"), std::string::npos) << r.err;
    r = render("phong", out, {"--eye", "0,1,1", "--target", "0,1,1"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("are the same point"), std::string::npos) << r.err;
    r = render("phong", out, {"--eye", "0,1", "--target", "0,0,0"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--eye '0,1': 2 numbers given"), std::string::npos) << r.err;
    r = render("phong", out, {"--eye", "0,1,1", "--target", "0,0,0", "--fov", "180"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--fov 180"), std::string::npos) << r.err;
    r = render("phong", out, {"--eye", "0,1,1", "--target", "0,0,0", "--camera", "0"});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;
}
