// loadObj (with its MTL): small files written by the test, checked value by value, and bad
// files checked for an Error naming the file, the line and the problem.

#include "core/error.hpp"
#include "core/io/scene_loader.hpp"
#include "loader_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

namespace svogi {
namespace {

namespace fs = std::filesystem;

using test::expectError;
using test::TempDir;

// A quad (object "quad", material red) and a triangle (object "tri", material green) that
// share vertices 2 and 3 of the file; normals and texture coordinates on every corner.
constexpr std::string_view kQuadAndTriangle = R"(# two objects
mtllib scene.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 2 0 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
o quad
usemtl red
f 1/1/1 2/2/1 3/3/1 4/4/1
o tri
usemtl green
f 2/2/1 5/1/1 3/3/1
)";

constexpr std::string_view kMtl = R"(# materials
newmtl red
Kd 1 0 0
Ns 98
d 0.5

newmtl green
Kd 0 1 0
Ke 4 2 0
Pr 0.25
map_Kd -s 1 1 1 tex.ppm
)";

// 2x2 binary PPM (RGB, no alpha): red, green / blue, white.
constexpr std::string_view kPpm("P6\n2 2\n255\n\xff\0\0\0\xff\0\0\0\xff\xff\xff\xff", 23);

TEST(LoadObj, QuadAndTriangleHaveExactContents) {
    TempDir dir;
    dir.write("scene.mtl", kMtl);
    dir.write("tex.ppm", kPpm);
    const fs::path path = dir.write("scene.obj", kQuadAndTriangle);
    const Scene s = loadObj(path);
    EXPECT_EQ(s.name, "scene");
    EXPECT_EQ(s.source, path);
    ASSERT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.triangleCount(), 3u);
    EXPECT_EQ(s.vertexCount(), 7u);
    ASSERT_EQ(s.materials.size(), 2u);

    const Mesh& quad = s.meshes[0];
    EXPECT_EQ(quad.name, "quad");
    EXPECT_EQ(quad.material, 0u);
    EXPECT_EQ(quad.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));  // fan
    EXPECT_EQ(quad.positions[2], glm::vec3(1, 1, 0));
    EXPECT_EQ(quad.normals[3], glm::vec3(0, 0, 1));
    EXPECT_EQ(quad.uvs[0], glm::vec2(0, 1));  // v flipped: glTF's origin is the top left
    EXPECT_EQ(quad.uvs[2], glm::vec2(1, 0));

    const Mesh& tri = s.meshes[1];
    EXPECT_EQ(tri.name, "tri");
    EXPECT_EQ(tri.material, 1u);
    EXPECT_EQ(tri.indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(tri.positions[1], glm::vec3(2, 0, 0));
    EXPECT_EQ(tri.uvs[1], glm::vec2(0, 1));

    const Material& red = s.materials[0];
    EXPECT_EQ(red.name, "red");
    EXPECT_EQ(red.baseColorFactor, glm::vec4(1, 0, 0, 0.5f));
    EXPECT_EQ(red.alphaMode, AlphaMode::Blend);
    EXPECT_FLOAT_EQ(red.roughness, std::sqrt(2.0f / 100.0f));  // from Ns 98
    EXPECT_EQ(red.baseColorTexture.texture, -1);

    const Material& green = s.materials[1];
    EXPECT_EQ(green.name, "green");
    EXPECT_EQ(green.baseColorFactor, glm::vec4(0, 1, 0, 1));
    EXPECT_EQ(green.alphaMode, AlphaMode::Opaque);
    EXPECT_FLOAT_EQ(green.roughness, 0.25f);  // Pr wins
    EXPECT_EQ(green.emissiveFactor, glm::vec3(1, 0.5f, 0));
    EXPECT_FLOAT_EQ(green.emissiveStrength, 4.0f);
    EXPECT_EQ(green.emission(), glm::vec3(4, 2, 0));
    ASSERT_EQ(green.baseColorTexture.texture, 0);
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.textures[0].width, 2);
    EXPECT_EQ(s.textures[0].height, 2);
    EXPECT_EQ(s.textures[0].rgba8, (std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255,
                                                         255, 255, 255, 255, 255}));
}

TEST(LoadObj, IndexFormsNegativeIndicesAndPolygons) {
    TempDir dir;
    const fs::path path = dir.write("forms.obj", R"(v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v -1 0.5 0
vt 0.5 0.25
vn 0 0 1
g plain
f 1 2 3
g slashes
f 1//1 2//1 3//1
f 1/1 3/1 4/1
g negative
f -5 -4 -3 -2 -1
)");
    const Scene s = loadObj(path);
    ASSERT_EQ(s.meshes.size(), 3u);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "default");
    EXPECT_EQ(s.materials[0].baseColorFactor, glm::vec4(1.0f));

    const Mesh& plain = s.meshes[0];
    EXPECT_EQ(plain.name, "plain");
    EXPECT_EQ(plain.positions.size(), 3u);
    ASSERT_EQ(plain.normals.size(), 3u);  // none in the file: computed
    EXPECT_EQ(plain.normals[0], glm::vec3(0, 0, 1));
    EXPECT_TRUE(plain.uvs.empty());

    // v//n and v/t corners are different vertices, even on the same position.
    const Mesh& slashes = s.meshes[1];
    EXPECT_EQ(slashes.triangleCount(), 2u);
    EXPECT_EQ(slashes.positions.size(), 6u);
    ASSERT_EQ(slashes.uvs.size(), 6u);
    EXPECT_EQ(slashes.uvs[3], glm::vec2(0.5f, 0.75f));
    EXPECT_EQ(slashes.uvs[0], glm::vec2(0.0f, 0.0f));  // a corner without vt

    // A pentagon through negative indices: 3 fan triangles.
    const Mesh& negative = s.meshes[2];
    EXPECT_EQ(negative.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
    EXPECT_EQ(negative.positions[4], glm::vec3(-1, 0.5f, 0));
    EXPECT_EQ(s.triangleCount(), 6u);
}

TEST(LoadObj, SameGroupAndMaterialShareAMesh) {
    TempDir dir;
    const fs::path path = dir.write("groups.obj", R"(v 0 0 0
v 1 0 0
v 0 1 0
g a
f 1 2 3
g b
f 1 2 3
g a
f 3 2 1
)");
    const Scene s = loadObj(path);
    ASSERT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.meshes[0].name, "a");
    EXPECT_EQ(s.meshes[0].triangleCount(), 2u);
    EXPECT_EQ(s.meshes[1].triangleCount(), 1u);
}

TEST(LoadObj, MissingMtlFileFallsBackToDefaultMaterials) {
    TempDir dir;
    const fs::path path = dir.write("nomtl.obj",
                                    "mtllib absent.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                    "usemtl stone\nf 1 2 3\n");
    const Scene s = loadObj(path);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "stone");
    EXPECT_EQ(s.materials[0].baseColorFactor, glm::vec4(1.0f));
    EXPECT_EQ(s.triangleCount(), 1u);
}

TEST(LoadObj, MissingFileThrows) {
    TempDir dir;
    const fs::path path = dir.path() / "absent.obj";
    expectError([&] { loadObj(path); }, {path.string(), "not found"});
}

TEST(LoadObj, NanPositionThrowsWithLine) {
    TempDir dir;
    const fs::path path = dir.write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    expectError([&] { loadObj(path); }, {path.string() + ":2", "non-finite"});
}

TEST(LoadObj, InfPositionThrowsWithLine) {
    TempDir dir;
    const fs::path path = dir.write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 -inf 0\nf 1 2 3\n");
    expectError([&] { loadObj(path); }, {path.string() + ":3", "non-finite"});
}

TEST(LoadObj, OverflowingPositionThrows) {
    TempDir dir;
    const fs::path path = dir.write("huge.obj", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n");
    expectError([&] { loadObj(path); }, {path.string() + ":2", "non-finite"});
}

TEST(LoadObj, OutOfRangeIndexThrowsWithLine) {
    TempDir dir;
    const fs::path path = dir.write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
    expectError([&] { loadObj(path); }, {path.string() + ":4", "out of range"});
}

TEST(LoadObj, NegativeIndexBeforeFirstVertexThrows) {
    TempDir dir;
    const fs::path path = dir.write("neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
    expectError([&] { loadObj(path); }, {path.string() + ":4", "out of range"});
}

TEST(LoadObj, ZeroIndexThrows) {
    TempDir dir;
    const fs::path path = dir.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
    expectError([&] { loadObj(path); }, {path.string() + ":4", "invalid"});
}

TEST(LoadObj, OnlyVerticesThrows) {
    TempDir dir;
    const fs::path path = dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    expectError([&] { loadObj(path); }, {path.string(), "no triangles"});
}

TEST(LoadObj, MalformedNumberThrowsWithLine) {
    TempDir dir;
    const fs::path path = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1x 0\nf 1 2 3\n");
    expectError([&] { loadObj(path); }, {path.string() + ":3", "malformed number '1x'"});
}

TEST(LoadObj, MalformedFaceIndexThrowsWithLine) {
    TempDir dir;
    const fs::path path = dir.write("face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 three\n");
    expectError([&] { loadObj(path); }, {path.string() + ":4", "malformed"});
}

TEST(LoadObj, FaceWithTwoVerticesThrows) {
    TempDir dir;
    const fs::path path = dir.write("two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n");
    expectError([&] { loadObj(path); }, {path.string() + ":3", "at least 3"});
}

TEST(LoadObj, MissingTextureThrowsNamingIt) {
    TempDir dir;
    const fs::path mtl = dir.write("tex.mtl", "newmtl m\nmap_Kd missing.png\n");
    const fs::path path = dir.write("tex.obj",
                                    "mtllib tex.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                    "usemtl m\nf 1 2 3\n");
    expectError([&] { loadObj(path); }, {mtl.string() + ":2", "missing.png", "not found"});
}

TEST(LoadObj, MalformedMtlNumberThrowsWithLine) {
    TempDir dir;
    const fs::path mtl = dir.write("bad.mtl", "newmtl m\nKd 1 zero 0\n");
    const fs::path path = dir.write("badmtl.obj",
                                    "mtllib bad.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                    "f 1 2 3\n");
    expectError([&] { loadObj(path); }, {mtl.string() + ":2", "malformed number 'zero'"});
}

// Fuzz findings (tests/fuzz/regressions/obj, mtl): a library or texture name that resolves to a
// directory ("mtllib //") named only the directory in its error, and a name longer than the
// system allows threw std::filesystem's error instead of svogi::Error.
TEST(LoadObj, MaterialLibraryThatIsNotAFileThrowsWithTheObjLine) {
    TempDir dir;
    fs::create_directories(dir.path() / "folder.mtl");
    const std::string tooLong(5000, 'm');
    const std::pair<std::string, std::string> cases[] = {
        {"folder.mtl", "is a directory, not a file"},
        {"//", "is a directory, not a file"},
        {tooLong + ".mtl", "cannot be examined"}};
    for (const auto& [name, problem] : cases) {
        const fs::path path = dir.write("notfile.obj", "v 0 0 0\nmtllib " + name + "\n");
        expectError([&] { loadObj(path); }, {path.string() + ":2", "material library", problem});
    }
}

TEST(LoadObj, TextureThatIsNotAFileThrowsWithTheMtlLine) {
    TempDir dir;
    fs::create_directories(dir.path() / "folder.png");
    const std::string tooLong(5000, 't');
    const std::pair<std::string, std::string> cases[] = {
        {"folder.png", "is a directory, not a file"}, {tooLong + ".png", "cannot be examined"}};
    for (const auto& [name, problem] : cases) {
        const fs::path mtl = dir.write("maps.mtl", "newmtl m\nmap_Kd " + name + "\n");
        const fs::path path = dir.write("maps.obj", "mtllib maps.mtl\nv 0 0 0\n");
        expectError([&] { loadObj(path); }, {mtl.string() + ":2", "texture file", problem});
    }
}

}  // namespace
}  // namespace svogi
