// Vertex attributes beyond POSITION, NORMAL and TEXCOORD_0: COLOR_0 (float and normalised
// integers, glTF 2.0, 3.11: c / 255 and c / 65535), TEXCOORD_1, TANGENT under node transforms,
// and KHR_mesh_quantization's integer attributes, each against values computed by hand.

#include "core/io/scene_loader.hpp"
#include "gltf_test_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace svogi {
namespace {

using namespace test;

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

void expectVec4(const glm::vec4& actual, const glm::vec4& expected, float tolerance = 1e-6f) {
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(actual[c], expected[c], tolerance) << "component " << c;
}

json& attributes(GltfBuilder& b) {
    return b.doc["meshes"][0]["primitives"][0]["attributes"];
}

Scene load(GltfBuilder& b, const std::string& name) {
    const TempDir dir;
    return loadGltf(b.writeDataUri(dir, name));
}

TEST(GltfAttributes, Color0Vec3FloatHasAlphaOne) {
    GltfBuilder b = triangleScene(kTriangle, {});
    attributes(b)["COLOR_0"] = b.addVec3({1, 0, 0, 0, 0.5f, 0, 0.25f, 0.25f, 1});
    const Scene s = load(b, "color3.gltf");
    ASSERT_EQ(s.meshes[0].colors.size(), 3u);
    expectVec4(s.meshes[0].colors[0], {1, 0, 0, 1});
    expectVec4(s.meshes[0].colors[1], {0, 0.5f, 0, 1});
    expectVec4(s.meshes[0].colors[2], {0.25f, 0.25f, 1, 1});
}

TEST(GltfAttributes, Color0Vec4FloatKeepsAlpha) {
    GltfBuilder b = triangleScene(kTriangle, {});
    attributes(b)["COLOR_0"] = b.add(
        std::vector<float>{1, 1, 1, 0.5f, 0, 0, 0, 0, 0.1f, 0.2f, 0.3f, 0.4f}, kFloat, 4, "VEC4");
    const Scene s = load(b, "color4.gltf");
    expectVec4(s.meshes[0].colors[0], {1, 1, 1, 0.5f});
    expectVec4(s.meshes[0].colors[2], {0.1f, 0.2f, 0.3f, 0.4f});
}

TEST(GltfAttributes, Color0NormalizedUnsignedByte) {
    GltfBuilder b = triangleScene(kTriangle, {});
    const int c =
        b.add(std::vector<uint8_t>{255, 0, 51, 255, 0, 255, 0, 102, 1, 2, 3, 4}, kUByte, 4, "VEC4");
    b.doc["accessors"][c]["normalized"] = true;
    attributes(b)["COLOR_0"] = c;
    const Scene s = load(b, "color8.gltf");
    expectVec4(s.meshes[0].colors[0], {1, 0, 0.2f, 1});
    expectVec4(s.meshes[0].colors[1], {0, 1, 0, 0.4f});
    expectVec4(s.meshes[0].colors[2], {1 / 255.0f, 2 / 255.0f, 3 / 255.0f, 4 / 255.0f});
}

TEST(GltfAttributes, Color0NormalizedUnsignedShortVec3) {
    GltfBuilder b = triangleScene(kTriangle, {});
    const int c = b.add(std::vector<uint16_t>{65535, 0, 32768, 0, 65535, 0, 13107, 26214, 39321},
                        kUShort, 3, "VEC3");
    b.doc["accessors"][c]["normalized"] = true;
    attributes(b)["COLOR_0"] = c;
    const Scene s = load(b, "color16.gltf");
    expectVec4(s.meshes[0].colors[0], {1, 0, 32768 / 65535.0f, 1});
    expectVec4(s.meshes[0].colors[2], {0.2f, 0.4f, 0.6f, 1});
}

TEST(GltfAttributes, Color0OfUnnormalizedIntegersIsRefused) {
    GltfBuilder b = triangleScene(kTriangle, {});
    attributes(b)["COLOR_0"] =
        b.add(std::vector<uint8_t>{255, 0, 0, 0, 255, 0, 0, 0, 255}, kUByte, 3, "VEC3");
    const TempDir dir;
    const fs::path path = b.writeDataUri(dir, "color-int.gltf");
    expectError([&] { loadGltf(path); },
                {path.string(), "COLOR_0", "5121 (unsigned byte)", "not allowed"});
}

TEST(GltfAttributes, Color0OfVec2IsRefused) {
    GltfBuilder b = triangleScene(kTriangle, {});
    attributes(b)["COLOR_0"] = b.add(std::vector<float>{1, 1, 1, 1, 1, 1}, kFloat, 2, "VEC2");
    const TempDir dir;
    const fs::path path = b.writeDataUri(dir, "color2.gltf");
    expectError([&] { loadGltf(path); }, {path.string(), "COLOR_0", "VEC3 or VEC4"});
}

TEST(GltfAttributes, Texcoord1IsTheSecondUvSet) {
    GltfBuilder b = triangleScene(kTriangle, {});
    attributes(b)["TEXCOORD_0"] = b.add(std::vector<float>{0, 0, 1, 0, 0, 1}, kFloat, 2, "VEC2");
    attributes(b)["TEXCOORD_1"] =
        b.add(std::vector<float>{0.5f, 0.5f, 0.75f, 0.5f, 0.5f, 0.25f}, kFloat, 2, "VEC2");
    const Scene s = load(b, "uv1.gltf");
    ASSERT_EQ(s.meshes[0].uvs1.size(), 3u);
    EXPECT_EQ(s.meshes[0].uvs[1], glm::vec2(1, 0));
    EXPECT_EQ(s.meshes[0].uvs1[1], glm::vec2(0.75f, 0.5f));
    EXPECT_EQ(s.meshes[0].uvs1[2], glm::vec2(0.5f, 0.25f));
}

GltfBuilder tangentTriangle() {
    GltfBuilder b = triangleScene(kTriangle, {});
    attributes(b)["NORMAL"] = b.addVec3({0, 0, 1, 0, 0, 1, 0, 0, 1});
    attributes(b)["TANGENT"] =
        b.add(std::vector<float>{1, 0, 0, 1, 1, 0, 0, -1, 2, 0, 0, 1}, kFloat, 4, "VEC4");
    return b;
}

TEST(GltfAttributes, TangentTurnsWithTheNodeAndKeepsItsSign) {
    GltfBuilder b = tangentTriangle();
    // 90 degrees about +z and a non-uniform scale: x -> 2y.
    b.doc["nodes"][0]["rotation"] = {0, 0, std::sqrt(0.5), std::sqrt(0.5)};
    b.doc["nodes"][0]["scale"] = {2, 1, 1};
    const Scene s = load(b, "tangent.gltf");
    ASSERT_EQ(s.meshes[0].tangents.size(), 3u);
    expectVec4(s.meshes[0].tangents[0], {0, 1, 0, 1});
    expectVec4(s.meshes[0].tangents[1], {0, 1, 0, -1});
    expectVec4(s.meshes[0].tangents[2], {0, 1, 0, 1});  // renormalised
}

TEST(GltfAttributes, MirroringTransformFlipsTheTangentSign) {
    // x -> -x: t = (1, 0, 0) becomes (-1, 0, 0); n stays +z; the bitangent w cross(n, t) must
    // stay the image's +y: cross(z, -x) = -y, so w flips.
    GltfBuilder b = tangentTriangle();
    b.doc["nodes"][0]["scale"] = {-1, 1, 1};
    const Scene s = load(b, "tangent-mirror.gltf");
    expectVec4(s.meshes[0].tangents[0], {-1, 0, 0, -1});
    expectVec4(s.meshes[0].tangents[1], {-1, 0, 0, 1});
}

TEST(GltfAttributes, TangentWithoutNormalIsIgnored) {
    // glTF 2.0, 3.7.2.1: without normals, provided tangents must be ignored.
    GltfBuilder b = tangentTriangle();
    attributes(b).erase("NORMAL");
    const Scene s = load(b, "tangent-no-normal.gltf");
    EXPECT_TRUE(s.meshes[0].tangents.empty());
}

TEST(GltfAttributes, QuantizedPositionsNormalsAndTexcoordsAreDequantized) {
    // KHR_mesh_quantization: POSITION as shorts scaled by the node (1/100), NORMAL as
    // normalised bytes (127 = 1), TEXCOORD_0 as normalised signed shorts (32767 = 1),
    // TEXCOORD_1 as plain unsigned bytes.
    GltfBuilder b;
    b.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    b.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    const int pos =
        b.add(std::vector<int16_t>{0, 0, 0, 0, 100, 0, 0, 0, 0, 100, 0, 0}, kShort, 4, "VEC3");
    b.doc["accessors"][pos]["count"] = 3;  // padded to 4-byte elements: stride 8
    b.doc["bufferViews"][b.doc["accessors"][pos]["bufferView"].get<int>()]["byteStride"] = 8;
    const int nrm =
        b.add(std::vector<int8_t>{0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0}, kByte, 4, "VEC3");
    b.doc["accessors"][nrm]["count"] = 3;
    b.doc["accessors"][nrm]["normalized"] = true;
    b.doc["bufferViews"][b.doc["accessors"][nrm]["bufferView"].get<int>()]["byteStride"] = 4;
    const int uv0 = b.add(std::vector<int16_t>{0, 0, 32767, 0, 0, -32767}, kShort, 2, "VEC2");
    b.doc["accessors"][uv0]["normalized"] = true;
    const int uv1 = b.add(std::vector<uint8_t>{0, 0, 4, 0, 0, 8, 0, 0}, kUByte, 2, "VEC2");
    b.doc["accessors"][uv1]["count"] = 3;
    b.doc["meshes"] = json::array(
        {{{"primitives",
           {{{"attributes",
              {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv0}, {"TEXCOORD_1", uv1}}}}}}}});
    b.doc["nodes"] = json::array({{{"mesh", 0}, {"scale", {0.01, 0.01, 0.01}}}});
    b.doc["scenes"] = json::array({{{"nodes", {0}}}});
    const Scene s = load(b, "quantized.gltf");
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.positions.size(), 3u);
    EXPECT_NEAR(m.positions[1].x, 1.0f, 1e-6f);
    EXPECT_NEAR(m.positions[2].y, 1.0f, 1e-6f);
    EXPECT_NEAR(m.normals[0].z, 1.0f, 1e-6f);
    EXPECT_EQ(m.uvs[1], glm::vec2(1, 0));
    EXPECT_EQ(m.uvs[2], glm::vec2(0, -1));
    EXPECT_EQ(m.uvs1[1], glm::vec2(4, 0));
    EXPECT_EQ(m.uvs1[2], glm::vec2(0, 8));
}

TEST(GltfAttributes, QuantizedTypesWithoutTheExtensionAreRefusedNamingIt) {
    GltfBuilder b = triangleScene(kTriangle, {});
    b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] =
        b.add(std::vector<int16_t>{0, 0, 0, 1, 0, 0, 0, 1, 0}, kShort, 3, "VEC3");
    const TempDir dir;
    const fs::path path = b.writeDataUri(dir, "unquantized.gltf");
    expectError([&] { loadGltf(path); },
                {path.string(), "POSITION", "5122 (short)", "KHR_mesh_quantization"});
}

TEST(GltfAttributes, QuantizationDoesNotAllowUnnormalizedNormals) {
    GltfBuilder b = triangleScene(kTriangle, {});
    b.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    attributes(b)["NORMAL"] =
        b.add(std::vector<int16_t>{0, 0, 1, 0, 0, 1, 0, 0, 1}, kShort, 3, "VEC3");
    const TempDir dir;
    const fs::path path = b.writeDataUri(dir, "short-normal.gltf");
    expectError([&] { loadGltf(path); }, {path.string(), "NORMAL", "5122 (short)", "not allowed"});
}

}  // namespace
}  // namespace svogi
