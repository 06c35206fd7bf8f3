// loadPly: the same quad-and-triangle in ASCII, little- and big-endian binary (with extra
// properties and elements that must be skipped by their types), and bad files.

#include "core/error.hpp"
#include "core/io/scene_loader.hpp"
#include "loader_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <string>

namespace svogi {
namespace {

namespace fs = std::filesystem;

using test::expectError;
using test::TempDir;

// Binary values in a chosen byte order.
struct Bytes {
    bool bigEndian = false;
    std::string data;
    template <typename T>
    Bytes& put(T v) {
        char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        if (bigEndian != (std::endian::native == std::endian::big))
            std::reverse(b, b + sizeof(T));
        data.append(b, sizeof(T));
        return *this;
    }
};

// Five vertices; a quad 0 1 2 3 and a triangle 1 4 2.
const float kPositions[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}};
const float kUvs[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5f, 0.25f}};

void expectQuadAndTriangle(const Scene& s, bool withUvs) {
    ASSERT_EQ(s.meshes.size(), 1u);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "default");
    const Mesh& m = s.meshes[0];
    EXPECT_EQ(s.triangleCount(), 3u);
    EXPECT_EQ(s.vertexCount(), 5u);
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 1, 4, 2}));
    EXPECT_EQ(m.positions[2], glm::vec3(1, 1, 0));
    EXPECT_EQ(m.positions[4], glm::vec3(2, 0, 0));
    ASSERT_EQ(m.normals.size(), 5u);
    EXPECT_EQ(m.normals[4], glm::vec3(0, 0, 1));
    if (withUvs) {
        ASSERT_EQ(m.uvs.size(), 5u);
        EXPECT_EQ(m.uvs[4], glm::vec2(0.5f, 0.75f));  // v flipped to glTF's convention
        EXPECT_EQ(m.uvs[0], glm::vec2(0, 1));
    } else {
        EXPECT_TRUE(m.uvs.empty());
    }
}

TEST(LoadPly, AsciiQuadAndTriangleHaveExactContents) {
    TempDir dir;
    const fs::path path = dir.write("ascii.ply", R"(ply
format ascii 1.0
comment written by the test
element vertex 5
property float x
property float y
property float z
property float nx
property float ny
property float nz
property float s
property float t
property uchar red
property uchar green
property uchar blue
element edge 1
property int vertex1
property int vertex2
element face 2
property list uchar int vertex_indices
end_header
0 0 0 0 0 1 0 0 255 0 0
1 0 0 0 0 1 1 0 255 0 0
1 1 0 0 0 1 1 1 255 0 0
0 1 0 0 0 1 0 1 255 0 0
2 0 0 0 0 1 0.5 0.25 255 0 0
0 1
4 0 1 2 3
3 1 4 2
)");
    const Scene s = loadPly(path);
    EXPECT_EQ(s.name, "ascii");
    EXPECT_EQ(s.source, path);
    expectQuadAndTriangle(s, true);
}

// A binary file with u v, a double-precision x, an extra vertex property, an unknown element
// with a list before the faces, and an extra face property after the indices.
std::string binaryPly(bool bigEndian) {
    std::string header = fmt::format(
        "ply\nformat {} 1.0\nelement vertex 5\nproperty double x\nproperty float y\n"
        "property float z\nproperty short quality\nproperty float nx\nproperty float ny\n"
        "property float nz\nproperty float u\nproperty float v\n"
        "element material 2\nproperty list uchar ushort names\nproperty int flags\n"
        "element face 2\nproperty list uchar uint vertex_indices\nproperty uchar flags\n"
        "end_header\n",
        bigEndian ? "binary_big_endian" : "binary_little_endian");
    Bytes b{bigEndian, {}};
    for (int i = 0; i < 5; ++i) {
        b.put(double{kPositions[i][0]}).put(kPositions[i][1]).put(kPositions[i][2]);
        b.put(int16_t{-3}).put(0.0f).put(0.0f).put(1.0f).put(kUvs[i][0]).put(kUvs[i][1]);
    }
    b.put(uint8_t{3}).put(uint16_t{1}).put(uint16_t{2}).put(uint16_t{3}).put(int32_t{7});
    b.put(uint8_t{0}).put(int32_t{8});
    b.put(uint8_t{4}).put(0u).put(1u).put(2u).put(3u).put(uint8_t{9});
    b.put(uint8_t{3}).put(1u).put(4u).put(2u).put(uint8_t{9});
    return header + b.data;
}

TEST(LoadPly, BinaryLittleEndianHasExactContents) {
    TempDir dir;
    expectQuadAndTriangle(loadPly(dir.write("le.ply", binaryPly(false))), true);
}

TEST(LoadPly, BinaryBigEndianHasExactContents) {
    TempDir dir;
    expectQuadAndTriangle(loadPly(dir.write("be.ply", binaryPly(true))), true);
}

TEST(LoadPly, VertexIndexListOfShortsWithoutNormalsComputesThem) {
    TempDir dir;
    std::string text =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
        "property float y\nproperty float z\nelement face 1\n"
        "property list int short vertex_index\nend_header\n";
    Bytes b;
    b.put(0.0f).put(0.0f).put(0.0f).put(1.0f).put(0.0f).put(0.0f).put(0.0f).put(1.0f).put(0.0f);
    b.put(int32_t{3}).put(int16_t{0}).put(int16_t{1}).put(int16_t{2});
    const Scene s = loadPly(dir.write("short.ply", text + b.data));
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2}));
    ASSERT_EQ(s.meshes[0].normals.size(), 3u);
    EXPECT_EQ(s.meshes[0].normals[1], glm::vec3(0, 0, 1));
}

TEST(LoadPly, MissingFileThrows) {
    TempDir dir;
    const fs::path path = dir.path() / "absent.ply";
    expectError([&] { loadPly(path); }, {path.string(), "not found"});
}

TEST(LoadPly, TruncatedBinaryThrows) {
    TempDir dir;
    const std::string full = binaryPly(false);
    const fs::path path = dir.write("cut.ply", std::string_view(full).substr(0, full.size() - 6));
    expectError([&] { loadPly(path); }, {path.string(), "truncated", "face"});
}

TEST(LoadPly, TruncatedAsciiThrows) {
    TempDir dir;
    const fs::path path = dir.write("cut.ply",
                                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                    "property float y\nproperty float z\nelement face 1\n"
                                    "property list uchar int vertex_indices\nend_header\n"
                                    "0 0 0\n1 0 0\n0 1 0\n3 0 1\n");
    expectError([&] { loadPly(path); }, {path.string(), "truncated"});
}

TEST(LoadPly, HugeVertexCountIsRejectedBeforeAllocating) {
    TempDir dir;
    const fs::path path = dir.write("huge.ply",
                                    "ply\nformat binary_little_endian 1.0\n"
                                    "element vertex 1000000000000\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n0000");
    expectError([&] { loadPly(path); }, {path.string(), "vertex", "1000000000000", "truncated"});
}

TEST(LoadPly, OutOfRangeIndexThrows) {
    TempDir dir;
    const fs::path path = dir.write("range.ply",
                                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                    "property float y\nproperty float z\nelement face 1\n"
                                    "property list uchar int vertex_indices\nend_header\n"
                                    "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
    expectError([&] { loadPly(path); }, {path.string() + ":13", "vertex index 3", "out of range"});
}

TEST(LoadPly, NanPositionThrows) {
    TempDir dir;
    const fs::path path = dir.write("nan.ply",
                                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                    "property float y\nproperty float z\nelement face 1\n"
                                    "property list uchar int vertex_indices\nend_header\n"
                                    "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
    expectError([&] { loadPly(path); }, {path.string() + ":11", "non-finite"});
}

TEST(LoadPly, MissingEndHeaderThrows) {
    TempDir dir;
    const fs::path path = dir.write("noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
    expectError([&] { loadPly(path); }, {path.string(), "end_header"});
}

TEST(LoadPly, NotPlyThrows) {
    TempDir dir;
    const fs::path path = dir.write("text.ply", "hello\n");
    expectError([&] { loadPly(path); }, {path.string() + ":1", "not a PLY file"});
}

TEST(LoadPly, UnknownPropertyTypeThrowsWithLine) {
    TempDir dir;
    const fs::path path = dir.write("type.ply",
                                    "ply\nformat ascii 1.0\nelement vertex 3\n"
                                    "property quad x\nend_header\n");
    expectError([&] { loadPly(path); }, {path.string() + ":4", "unknown property type 'quad'"});
}

TEST(LoadPly, VerticesWithoutFacesThrows) {
    TempDir dir;
    const fs::path path = dir.write("points.ply",
                                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n"
                                    "0 0 0\n1 0 0\n0 1 0\n");
    expectError([&] { loadPly(path); }, {path.string(), "no triangles"});
}

}  // namespace
}  // namespace svogi
