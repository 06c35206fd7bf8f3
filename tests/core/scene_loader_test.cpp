// loadScene: dispatch by file extension (any case), and the errors it raises itself.

#include "core/io/scene_loader.hpp"
#include "core/error.hpp"
#include "loader_test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace svogi {
namespace {

namespace fs = std::filesystem;

using test::expectError;
using test::TempDir;

constexpr std::string_view kObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
constexpr std::string_view kOff =
    "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"
    "3 0 1 2\n";
constexpr std::string_view kPly =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
// One triangle (0 0 0, 1 0 0, 0 1 0) in a data: URI buffer.
constexpr std::string_view kGltf = R"({"asset": {"version": "2.0"},
 "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,)"
                                   R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})";

TEST(LoadScene, DispatchesByExtensionInAnyCase) {
    TempDir dir;
    const Scene obj = loadScene(dir.write("a.OBJ", kObj));
    EXPECT_EQ(obj.triangleCount(), 1u);
    EXPECT_EQ(obj.name, "a");
    EXPECT_EQ(obj.source, dir.path() / "a.OBJ");
    EXPECT_EQ(loadScene(dir.write("b.Off", kOff)).triangleCount(), 3u);
    EXPECT_EQ(loadScene(dir.write("c.ply", kPly)).triangleCount(), 1u);
    const Scene gltf = loadScene(dir.write("d.GLTF", kGltf));
    ASSERT_EQ(gltf.meshes.size(), 1u);
    EXPECT_EQ(gltf.meshes[0].positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(gltf.name, "d");
}

// Every format ends in finishScene: a mesh of only zero-area triangles (collinear vertices in
// OFF and PLY, a repeated index in OBJ) is refused by each, naming the file; one too large for
// float32 too.
TEST(LoadScene, EveryFormatRefusesOnlyDegenerateOrTooLargeGeometry) {
    TempDir dir;
    const fs::path obj = dir.write("line.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n");
    expectError([&] { loadScene(obj); }, {obj.string(), "all 1 triangles are degenerate"});
    const fs::path off = dir.write("line.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n");
    expectError([&] { loadScene(off); }, {off.string(), "all 1 triangles are degenerate"});
    const fs::path ply = dir.write(
        "line.ply",
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n0 0 1\n0 0 3\n3 0 1 2\n");
    expectError([&] { loadScene(ply); }, {ply.string(), "all 1 triangles are degenerate"});
    const fs::path huge = dir.write("huge.obj", "v 0 0 0\nv 2e9 0 0\nv 0 1 0\nf 1 2 3\n");
    expectError([&] { loadScene(huge); }, {huge.string(), "2e+09 m from the origin"});
}

TEST(LoadScene, UnknownExtensionThrows) {
    TempDir dir;
    const fs::path path = dir.write("mesh.xyz", kObj);
    expectError([&] { loadScene(path); },
                {path.string(),
                 "unknown scene file extension '.xyz' (expected .gltf, .glb, "
                 ".obj, .ply, .off)"});
}

TEST(LoadScene, NoExtensionThrows) {
    TempDir dir;
    const fs::path path = dir.write("mesh", kObj);
    expectError([&] { loadScene(path); }, {path.string(), "unknown scene file extension ''"});
}

TEST(LoadScene, MissingFileThrowsBeforeDispatch) {
    TempDir dir;
    for (const char* name : {"absent.obj", "absent.glb", "absent.xyz"}) {
        const fs::path path = dir.path() / name;
        expectError([&] { loadScene(path); }, {path.string() + ": file not found"});
    }
}

TEST(LoadScene, DirectoryThrows) {
    TempDir dir;
    fs::create_directories(dir.path() / "folder.obj");
    expectError([&] { loadScene(dir.path() / "folder.obj"); },
                {(dir.path() / "folder.obj").string(), "directory"});
}

// A device never ends (/dev/zero) or blocks (a terminal): refused before it is read.
TEST(LoadScene, DeviceThrows) {
    if (!fs::exists("/dev/zero"))
        GTEST_SKIP() << "no /dev/zero";
    expectError([&] { loadOff("/dev/zero"); }, {"/dev/zero", "is a device, not a file"});
}

TEST(LoadScene, GlbExtensionWithoutMagicThrows) {
    TempDir dir;
    const fs::path path = dir.write("text.glb", kGltf);
    expectError([&] { loadScene(path); }, {path.string(), "magic"});
}

}  // namespace
}  // namespace svogi
