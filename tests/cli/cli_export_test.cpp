// svogi export --vdb and --mitsuba: the Cornell box's dense volume as an OpenVDB file (the header's
// magic number and the printed grids and counts; this binary does not link OpenVDB, the validation
// tests read files back), and bad input: exit code 1 and one line naming the problem. The
// command exists only when svogi was built with CGAL and OpenVDB; otherwise these tests skip.
#include "cli_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace svogi::clitest;

namespace {

// Without the command, `svogi export --help` still exits 0 (CLI11 prints the program's help
// for the stray --help), so the probe looks for the command's own option in the help text.
bool haveExport() {
    static const bool have = [] {
        const RunResult r = runSvogi({"export", "--help"});
        return r.exitCode == 0 && r.out.find("--vdb") != std::string::npos;
    }();
    return have;
}

#define SKIP_WITHOUT_EXPORT()                                                     \
    do {                                                                          \
        if (!haveExport())                                                        \
            GTEST_SKIP() << "svogi was built without OpenVDB: no export command"; \
    } while (false)

// The printed active-voxel count of a grid ("  name   count  ..."), or -1.
long long printedCount(const std::string& out, const std::string& grid) {
    const std::regex line("\\n  " + grid + " +([0-9]+) ");
    std::smatch m;
    return std::regex_search(out, m, line) ? std::stoll(m[1]) : -1;
}

}  // namespace

TEST(CliExport, CornellWritesAnOpenVdbFile) {
    SKIP_WITHOUT_EXPORT();
    const fs::path vdb = tempDir() / "cornell.vdb";
    fs::remove(vdb);
    const RunResult r = runSvogi({"export", "cornell", "--res", "32", "--vdb", vdb.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_TRUE(fs::exists(vdb));
    const std::string bytes = readFile(vdb);
    ASSERT_GT(bytes.size(), 64u);
    // An OpenVDB file starts with the 64-bit magic number 0x56444220 ("VDB "), little-endian.
    std::uint64_t magic = 0;
    std::memcpy(&magic, bytes.data(), sizeof(magic));
    EXPECT_EQ(magic, 0x56444220u);

    EXPECT_NE(r.out.find("wrote " + vdb.string()), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("grid: 32^3"), std::string::npos) << r.out;
    const long long density = printedCount(r.out, "density");
    EXPECT_GT(density, 0) << r.out;
    EXPECT_LT(density, 32 * 32 * 32);
    for (const char* grid : {"albedo", "normal", "radiance"})
        EXPECT_EQ(printedCount(r.out, grid), density) << grid << "\n" << r.out;
    // The ceiling quad is the light's own surface: its light is the injected direct light, so
    // no voxel emits and there is no emission grid.
    EXPECT_EQ(printedCount(r.out, "emission"), -1) << r.out;
    EXPECT_NE(r.out.find("radiance: direct light injected from the scene's 1 light"),
              std::string::npos)
        << r.out;
}

TEST(CliExport, ConservativeVoxelizationHasMoreVoxels) {
    SKIP_WITHOUT_EXPORT();
    const fs::path thin = tempDir() / "cornell_thin.vdb";
    const fs::path conservative = tempDir() / "cornell_conservative.vdb";
    const RunResult a = runSvogi({"export", "cornell", "--res", "16", "--vdb", thin.string()});
    const RunResult b = runSvogi({"export", "cornell", "--res", "16", "--voxelize", "conservative",
                                  "--vdb", conservative.string()});
    ASSERT_EQ(a.exitCode, 0) << a.err;
    ASSERT_EQ(b.exitCode, 0) << b.err;
    EXPECT_NE(b.out.find("voxelize conservative"), std::string::npos) << b.out;
    EXPECT_GT(printedCount(b.out, "density"), printedCount(a.out, "density"));
}

TEST(CliExportBadInput, MissingVdb) {
    SKIP_WITHOUT_EXPORT();
    expectOneLineError(runSvogi({"export", "cornell", "--res", "16"}), {"--vdb", "--mitsuba"});
}

// svogi export --mitsuba (core/io/mitsuba_export.hpp): the Cornell box's quad is the reference's
// emitter and the spot light that models it in svogi is left out, with a note saying so.
TEST(CliExportMitsuba, CornellWritesTheQuadAsTheEmitter) {
    SKIP_WITHOUT_EXPORT();
    const fs::path dir = tempDir() / "cornell_mitsuba";
    fs::remove_all(dir);
    const RunResult r =
        runSvogi({"export", "cornell", "--mitsuba", dir.string(), "--size", "64x64"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream xmlFile(dir / "scene.xml");
    const std::string xml((std::istreambuf_iterator<char>(xmlFile)), {});
    std::size_t areas = 0;
    for (std::size_t at = xml.find("type=\"area\""); at != std::string::npos;
         at = xml.find("type=\"area\"", at + 1))
        ++areas;
    EXPECT_EQ(areas, 1u) << "one emitter: the ceiling quad";
    EXPECT_EQ(xml.find("type=\"svogi_spot\""), std::string::npos)
        << "the quad's stand-in is left out";
    EXPECT_NE(xml.find("<integer name=\"width\" value=\"64\"/>"), std::string::npos);
    for (int i = 0; i < 8; ++i)
        EXPECT_TRUE(fs::exists(dir / "meshes" / ("00" + std::to_string(i) + ".ply"))) << i;
    EXPECT_TRUE(fs::exists(dir / "svogi_export.json"));
    EXPECT_NE(r.out.find("ceiling_light"), std::string::npos) << r.out;
}

TEST(CliExportMitsubaBadInput, CameraAspectRatioDiffersFromTheFilm) {
    SKIP_WITHOUT_EXPORT();
    // The Cornell camera has aspect ratio 1: svogi would stretch a 64x32 image.
    expectOneLineError(
        runSvogi({"export", "cornell", "--mitsuba", (tempDir() / "m").string(), "--size", "64x32"}),
        {"cornell_camera", "aspect ratio", "--size"});
}

TEST(CliExportBadInput, NotAVdbFile) {
    SKIP_WITHOUT_EXPORT();
    const fs::path txt = tempDir() / "grid.txt";
    expectOneLineError(runSvogi({"export", "cornell", "--vdb", txt.string()}),
                       {txt.string(), "expected a .vdb file"});
    EXPECT_FALSE(fs::exists(txt));
}

TEST(CliExportBadInput, MissingScene) {
    SKIP_WITHOUT_EXPORT();
    const fs::path missing = tempDir() / "no_such_scene.gltf";
    const fs::path vdb = tempDir() / "never.vdb";
    expectOneLineError(runSvogi({"export", missing.string(), "--vdb", vdb.string()}),
                       {missing.string(), "not found"});
    EXPECT_FALSE(fs::exists(vdb));
}

TEST(CliExportBadInput, ResolutionNotAPowerOfTwo) {
    SKIP_WITHOUT_EXPORT();
    const fs::path vdb = tempDir() / "res48.vdb";
    expectOneLineError(runSvogi({"export", "cornell", "--res", "48", "--vdb", vdb.string()}),
                       {"--res 48", "power of two"});
}

TEST(CliExportBadInput, UnwritableFolder) {
    SKIP_WITHOUT_EXPORT();
    // Missing folders are made (docs/usage.md, "Outputs"); a file where one is needed is refused.
    const fs::path blocker = tempDir() / "export_not_a_folder";
    std::ofstream(blocker) << "a file";
    const fs::path vdb = blocker / "grid.vdb";
    expectOneLineError(runSvogi({"export", "cornell", "--res", "16", "--vdb", vdb.string()}),
                       {vdb.string(), "not a folder"});
}

TEST(CliExport, SceneWithoutLightsSaysTheRadianceIsZero) {
    SKIP_WITHOUT_EXPORT();
    const fs::path obj = tempDir() / "export_quad.obj";
    std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    const fs::path vdb = tempDir() / "quad.vdb";
    RunResult r = runSvogi(
        {"export", obj.string(), "--res", "16", "--vdb", vdb.string(), "--no-default-light"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_GT(printedCount(r.out, "density"), 0) << r.out;
    EXPECT_EQ(printedCount(r.out, "emission"), -1) << r.out;
    EXPECT_NE(r.out.find("radiance: the scene has no lights, so it is zero"), std::string::npos)
        << r.out;
    // Without --no-default-light the default sun lights it, and the warning says so, on stderr
    // with the other diagnostics (docs/usage.md, "Output streams").
    r = runSvogi({"export", obj.string(), "--res", "16", "--vdb", vdb.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("lit by the default sun"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("lit by the default sun"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("radiance: direct light injected from the scene's 1 light"),
              std::string::npos)
        << r.out;
}
