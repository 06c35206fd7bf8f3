// The svogi program end to end: exit codes, the one-line error for each kind of bad input,
// and the statistics it reports for known scenes.
#include "cli_test_support.hpp"
#include "tests/test_meshes.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace svogi::clitest;

namespace {

// Bad input: exit code 1 (not a signal, not a crash), and exactly one line on stderr that
// names the file and contains the problem.
void expectOneLineError(const RunResult& r, const fs::path& file, const std::string& problem) {
    EXPECT_EQ(r.exitCode, 1) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(problem), std::string::npos)
        << "expected '" << problem << "' in " << r.err;
}

const char* kQuadObj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";

}  // namespace

TEST(Cli, CornellSceneReportsItsLightAndCamera) {
    const RunResult r = runSvogi({"scene", "cornell", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json d = nlohmann::json::parse(r.out);
    EXPECT_EQ(d["triangles"], 32);
    EXPECT_EQ(d["materials"].size(), 4u);
    ASSERT_EQ(d["lights"].size(), 1u);
    EXPECT_EQ(d["lights"][0]["type"], "spot");
    EXPECT_GT(d["lights"][0]["radius"].get<double>(), 0.06);
    ASSERT_EQ(d["cameras"].size(), 1u);
    EXPECT_NEAR(d["cameras"][0]["yfov_deg"].get<double>(), 39.3077, 1e-3);
    const RunResult text = runSvogi({"scene", "cornell"});
    EXPECT_EQ(text.exitCode, 0);
    EXPECT_NE(text.out.find("ceiling_light"), std::string::npos);
    EXPECT_NE(text.out.find("cornell_camera"), std::string::npos);
}

TEST(Cli, SponzaHasTheDocumentedCounts) {
    const fs::path sponza = fs::path(SVOGI_SOURCE_DIR) / "../shared/scenes/sponza/sponza.gltf";
    SVOGI_SKIP_IF_MISSING_DATA(sponza);
    const RunResult r = runSvogi({"scene", sponza.string(), "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json d = nlohmann::json::parse(r.out);
    EXPECT_EQ(d["triangles"], 262267);
    EXPECT_EQ(d["materials"].size(), 25u);
}

TEST(Cli, ValidObjLoads) {
    const fs::path obj = writeFile("quad.obj", kQuadObj);
    const RunResult r = runSvogi({"scene", obj.string(), "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["triangles"], 2);
}

TEST(CliBadInput, MissingFile) {
    const fs::path missing = tempDir() / "no_such_scene.gltf";
    expectOneLineError(runSvogi({"scene", missing.string()}), missing, "not found");
}

TEST(CliBadInput, UnknownExtension) {
    const fs::path file = writeFile("scene.xyz", "hello");
    expectOneLineError(runSvogi({"scene", file.string()}), file, "extension");
}

TEST(CliBadInput, TruncatedGlb) {
    // A GLB header that promises 1000 bytes, then stops.
    std::string glb("glTF", 4);
    const uint32_t version = 2, length = 1000, chunkLength = 200, chunkType = 0x4E4F534A;
    for (uint32_t v : {version, length, chunkLength, chunkType})
        glb.append(reinterpret_cast<const char*>(&v), 4);
    glb += "{\"asset\":{\"version\":\"2.0\"}";
    const fs::path file = writeFile("truncated.glb", glb);
    const RunResult r = runSvogi({"scene", file.string()});
    EXPECT_EQ(r.exitCode, 1);
    expectOneLineError(r, file, "");
}

TEST(CliBadInput, GltfWithMissingBufferFile) {
    const std::string gltf = R"({"asset":{"version":"2.0"},
        "buffers":[{"uri":"missing_buffer.bin","byteLength":36}],
        "bufferViews":[{"buffer":0,"byteLength":36}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",
                      "min":[0,0,0],"max":[1,1,0]}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
        "nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0})";
    const fs::path file = writeFile("missing_buffer.gltf", gltf);
    expectOneLineError(runSvogi({"scene", file.string()}), file, "missing_buffer.bin");
}

TEST(CliBadInput, NanAndInfPositions) {
    const fs::path nan = writeFile("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    expectOneLineError(runSvogi({"scene", nan.string()}), nan, "non-finite");
    const fs::path inf = writeFile("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n");
    expectOneLineError(runSvogi({"scene", inf.string()}), inf, "non-finite");
}

TEST(CliBadInput, OutOfRangeIndices) {
    const fs::path obj = writeFile("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
    expectOneLineError(runSvogi({"scene", obj.string()}), obj, "out of range");
    const fs::path off = writeFile("bad_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
    expectOneLineError(runSvogi({"scene", off.string()}), off, "out of range");
}

TEST(CliBadInput, ZeroTriangles) {
    const fs::path obj = writeFile("empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    expectOneLineError(runSvogi({"scene", obj.string()}), obj, "no triangles");
    const fs::path off = writeFile("empty.off", "OFF\n0 0 0\n");
    expectOneLineError(runSvogi({"scene", off.string()}), off, "no triangles");
}

TEST(CliBadInput, InsertIntoAFileSceneIsRejected) {
    const fs::path obj = writeFile("quad2.obj", kQuadObj);
    const RunResult r = runSvogi({"scene", obj.string(), "--insert", obj.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--insert"), std::string::npos);
}

TEST(Cli, InfoReportsAnOpenGl45CoreContext) {
    const RunResult r = runSvogi({"info", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json d = nlohmann::json::parse(r.out);
    const std::string version = d.at("version").get<std::string>();
    EXPECT_TRUE(version.rfind("4.5", 0) == 0 || version.rfind("4.6", 0) == 0) << version;
    EXPECT_FALSE(d.at("renderer").get<std::string>().empty());
}

TEST(CliRender, WritesTheImageAndAReportWithTheStages) {
    const fs::path image = tempDir() / "cornell.exr", report = tempDir() / "cornell.json";
    const RunResult r = runSvogi({"render", "cornell", "--volume", "dense", "--res", "32", "--size",
                                  "48x40", "--out", image.string(), "--report", report.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("cone_trace"), std::string::npos);  // the stage table
    EXPECT_NE(r.out.find("skipped specular_cone"), std::string::npos) << r.out;
    ASSERT_TRUE(fs::exists(image));
    const nlohmann::json j = nlohmann::json::parse(readFile(report));
    EXPECT_EQ(j["options"]["resolution"], 32);
    EXPECT_EQ(j["options"]["width"], 48);
    EXPECT_EQ(j["options"]["cone_trace"]["diffuse_cones"], 6);
    bool voxelized = false;
    for (const auto& d : j["stage_plan"])
        if (d["stage"] == "voxelize")
            voxelized = d["ran"].get<bool>();
    EXPECT_TRUE(voxelized);
    EXPECT_GT(j["memory_bytes"]["dense_volume"].get<std::size_t>(), 32u * 32u * 32u * 4u);
}

TEST(CliRenderBadSettings, ResolutionNotAPowerOfTwo) {
    const RunResult r = runSvogi({"render", "cornell", "--res", "48", "--size", "8x8"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("power of two"), std::string::npos) << r.err;
}

TEST(CliRenderBadSettings, ResolutionBeyondTheDeviceOrMemory) {
    const RunResult r = runSvogi({"render", "cornell", "--res", "4096", "--size", "8x8"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("4096"), std::string::npos) << r.err;
    const RunResult budget =
        runSvogi({"render", "cornell", "--res", "64", "--size", "8x8", "--memory-budget", "1"});
    EXPECT_EQ(budget.exitCode, 1);
    EXPECT_NE(budget.err.find("budget"), std::string::npos) << budget.err;
}

TEST(CliRenderBadSettings, ZeroCones) {
    const RunResult r = runSvogi({"render", "cornell", "--cones", "0", "--size", "8x8"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("cones"), std::string::npos) << r.err;
}

TEST(CliRenderBadSettings, UnknownModeAndOutput) {
    const RunResult mode = runSvogi({"render", "cornell", "--mode", "shiny", "--size", "8x8"});
    EXPECT_EQ(mode.exitCode, 1);
    EXPECT_NE(mode.err.find("unknown mode"), std::string::npos) << mode.err;
    const RunResult out = runSvogi({"render", "cornell", "--out", "x.tiff", "--size", "8x8"});
    EXPECT_EQ(out.exitCode, 1);
    EXPECT_NE(out.err.find("x.tiff"), std::string::npos) << out.err;
}

TEST(CliRenderBadSettings, MissingSceneFile) {
    const fs::path missing = tempDir() / "nowhere.glb";
    expectOneLineError(runSvogi({"render", missing.string(), "--size", "8x8"}), missing,
                       "not found");
}

// The CLI tests run svogi with SVOGI_UNIFORM_CHECKS=1 (cli_test_support.cpp): a uniform that a
// shader reads and no stage sets fails the run, with the program and the uniform named. The
// shaders are a copy with one such uniform added to the cone trace.
TEST(CliRender, AUniformThatNoStageSetsFailsTheRunUnderTheUniformChecks) {
    const fs::path shaders = tempDir() / "shaders_with_an_unset_uniform";
    fs::remove_all(shaders);
    fs::copy(fs::path(SVOGI_SOURCE_DIR) / "shaders", shaders, fs::copy_options::recursive);
    const fs::path trace = shaders / "cone_trace.comp.glsl";
    std::string text = readFile(trace);
    const std::string entry = "void main() {";
    ASSERT_NE(text.find(entry), std::string::npos);
    text.replace(text.find(entry), entry.size(),
                 "uniform float uNeverSet;\nvoid main() {\n    if (uNeverSet > 1e30) return;");
    std::ofstream(trace) << text;
    setenv("SVOGI_SHADER_DIR", shaders.c_str(), 1);
    const RunResult r =
        runSvogiWithUniformProblems({"render", "cornell", "--res", "16", "--size", "32x32", "--out",
                                     (tempDir() / "unset_uniform.exr").string()});
    unsetenv("SVOGI_SHADER_DIR");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("uniform problem(s) in this run; the last: program 'cone_trace.octree' "
                         "runs with uniforms never set: uNeverSet"),
              std::string::npos)
        << r.err;
}

TEST(CliRender, AMeshWithoutCameraGetsTheDefaultCamera) {
    const fs::path off = writeFile("tetra.off",
                                   "OFF\n4 4 0\n0 0 0\n1 0 0\n0 0 1\n0 1 0\n3 0 2 1\n3 0 1 3\n"
                                   "3 0 3 2\n3 1 2 3\n");
    const fs::path image = tempDir() / "tetra.exr";
    const RunResult r = runSvogi(
        {"render", off.string(), "--res", "16", "--size", "32x32", "--out", image.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_TRUE(fs::exists(image));
}

// Results on stdout, diagnostics on stderr (docs/usage.md, "Output streams"): a loader's warning
// (here an orthographic camera, which is skipped) lands on stderr in spdlog's pattern naming svogi,
// and `scene --json` still prints JSON alone (the warning used to go to stdout before it).
TEST(CliStreams, SceneJsonStaysJsonWhenTheLoaderWarns) {
    // One triangle, its three positions in a data URI; a camera of a type svogi skips.
    const std::string gltf = R"({"asset":{"version":"2.0"},
        "buffers":[{"byteLength":36,
            "uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
        "bufferViews":[{"buffer":0,"byteLength":36}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",
                      "min":[0,0,0],"max":[1,1,0]}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
        "cameras":[{"name":"flat","type":"orthographic",
                    "orthographic":{"xmag":1,"ymag":1,"znear":0.1,"zfar":10}}],
        "nodes":[{"mesh":0},{"camera":0,"translation":[0,0,3]}],
        "scenes":[{"nodes":[0,1]}],"scene":0})";
    const fs::path file = writeFile("orthographic_camera.gltf", gltf);
    const RunResult r = runSvogi({"scene", file.string(), "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    nlohmann::json d;
    ASSERT_NO_THROW(d = nlohmann::json::parse(r.out)) << "stdout is not JSON: " << r.out;
    EXPECT_EQ(d["triangles"], 1);
    EXPECT_EQ(d["cameras"].size(), 0u);
    EXPECT_NE(r.err.find("] [svogi] [warning] "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("only perspective cameras"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
}
