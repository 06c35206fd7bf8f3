// loadOff: a cube of quads, the header variants (counts on the header line, NOFF normals,
// STOFF texture coordinates), and bad files.

#include "core/error.hpp"
#include "core/io/scene_loader.hpp"
#include "loader_test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace svogi {
namespace {

namespace fs = std::filesystem;

using test::expectError;
using test::TempDir;

// The unit cube as CGAL writes it: comments, a blank line, counts with the edge count, and
// a colour after some faces.
constexpr std::string_view kCube = R"(OFF
# unit cube
8 6 12

0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4 0.5 0.5 0.5
4 2 3 7 6
4 1 2 6 5  # right
4 0 4 7 3
)";

TEST(LoadOff, CubeOfQuadsHasExactContents) {
    TempDir dir;
    const fs::path path = dir.write("cube.off", kCube);
    const Scene s = loadOff(path);
    EXPECT_EQ(s.name, "cube");
    EXPECT_EQ(s.source, path);
    ASSERT_EQ(s.meshes.size(), 1u);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "default");
    EXPECT_EQ(s.triangleCount(), 12u);
    EXPECT_EQ(s.vertexCount(), 8u);
    const Mesh& m = s.meshes[0];
    EXPECT_EQ(m.positions[6], glm::vec3(1, 1, 1));
    EXPECT_EQ(std::vector<uint32_t>(m.indices.begin(), m.indices.begin() + 6),
              (std::vector<uint32_t>{0, 3, 2, 0, 2, 1}));
    EXPECT_EQ(std::vector<uint32_t>(m.indices.begin() + 24, m.indices.begin() + 30),
              (std::vector<uint32_t>{1, 2, 6, 1, 6, 5}));
    EXPECT_EQ(m.normals.size(), 8u);  // computed
    EXPECT_TRUE(m.uvs.empty());
    const Bounds3f b = s.bounds();
    EXPECT_EQ(b.min, glm::vec3(0));
    EXPECT_EQ(b.max, glm::vec3(1));
}

TEST(LoadOff, CountsOnTheHeaderLineAndNormals) {
    TempDir dir;
    const Scene s = loadOff(dir.write("tri.off",
                                      "NOFF 3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n"
                                      "0 1 0 0 1 0\n3 0 1 2\n"));
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2}));
    ASSERT_EQ(s.meshes[0].normals.size(), 3u);
    EXPECT_EQ(s.meshes[0].normals[2], glm::vec3(0, 1, 0));  // from the file, not computed
}

TEST(LoadOff, ColoursAndTextureCoordinates) {
    TempDir dir;
    const Scene s = loadOff(dir.write("st.off",
                                      "STCOFF\n3 1 0\n0 0 0 1 0 0 1 0 0\n"
                                      "1 0 0 0 1 0 1 1 0\n0 1 0 0 0 1 1 0.5 0.25\n"
                                      "3 0 1 2\n"));
    ASSERT_EQ(s.meshes[0].uvs.size(), 3u);
    EXPECT_EQ(s.meshes[0].uvs[2], glm::vec2(0.5f, 0.75f));  // v flipped to glTF's convention
    EXPECT_EQ(s.meshes[0].positions[2], glm::vec3(0, 1, 0));
}

TEST(LoadOff, MissingFileThrows) {
    TempDir dir;
    const fs::path path = dir.path() / "absent.off";
    expectError([&] { loadOff(path); }, {path.string(), "not found"});
}

TEST(LoadOff, NotOffThrows) {
    TempDir dir;
    const fs::path path = dir.write("ply.off", "ply\nformat ascii 1.0\n");
    expectError([&] { loadOff(path); }, {path.string() + ":1", "not an OFF file"});
}

// A binary file (here a PNG's signature) named .off: its first "token" is bytes, which the
// message shows escaped, never raw on the user's terminal.
TEST(LoadOff, BinaryHeaderIsQuotedEscaped) {
    TempDir dir;
    const fs::path path =
        dir.write("image.off", std::string_view("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
    expectError([&] { loadOff(path); },
                {path.string() + ":1", "not an OFF file", "the header is '\\x89PNG'"});
    const fs::path controls = dir.write("controls.off", "\x1b[2J\x07OFF?\n");
    expectError([&] { loadOff(controls); }, {"the header is '\\x1b[2J\\x07OFF?'"});
}

TEST(LoadOff, VertexWithTwoValuesThrows) {
    TempDir dir;
    const fs::path path = dir.write("short.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n");
    expectError([&] { loadOff(path); }, {path.string() + ":4", "vertex 1 has 2 values"});
}

TEST(LoadOff, FewerVerticesThanClaimedThrows) {
    TempDir dir;
    // The face line is read as the fourth vertex, and then the faces are missing.
    const fs::path path = dir.write("few.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    expectError([&] { loadOff(path); }, {path.string(), "unexpected end of file", "0 of 1 faces"});
}

TEST(LoadOff, TruncatedFacesThrow) {
    TempDir dir;
    const fs::path path = dir.write("cut.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    expectError([&] { loadOff(path); }, {path.string(), "unexpected end of file", "1 of 2 faces"});
}

TEST(LoadOff, HugeCountsAreRejectedBeforeAllocating) {
    TempDir dir;
    const fs::path path = dir.write("huge.off", "OFF\n1000000000000 1 0\n0 0 0\n");
    expectError([&] { loadOff(path); }, {path.string() + ":2", "1000000000000", "truncated"});
}

TEST(LoadOff, OutOfRangeIndexThrowsWithLine) {
    TempDir dir;
    const fs::path path = dir.write("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
    expectError([&] { loadOff(path); }, {path.string() + ":6", "out of range"});
}

TEST(LoadOff, FaceListingFewerIndicesThanItClaimsThrows) {
    TempDir dir;
    const fs::path path = dir.write("face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n");
    expectError([&] { loadOff(path); }, {path.string() + ":6", "claims 4 vertices"});
}

TEST(LoadOff, MalformedNumberThrowsWithLine) {
    TempDir dir;
    const fs::path path = dir.write("num.off", "OFF\n3 1 0\n0 0 0\n1 0 O\n0 1 0\n3 0 1 2\n");
    expectError([&] { loadOff(path); }, {path.string() + ":4", "malformed number 'O'"});
}

TEST(LoadOff, NanPositionThrowsWithLine) {
    TempDir dir;
    const fs::path path = dir.write("nan.off", "OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n");
    expectError([&] { loadOff(path); }, {path.string() + ":4", "non-finite"});
}

TEST(LoadOff, NoFacesThrows) {
    TempDir dir;
    const fs::path path = dir.write("points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
    expectError([&] { loadOff(path); }, {path.string(), "no triangles"});
}

}  // namespace
}  // namespace svogi
