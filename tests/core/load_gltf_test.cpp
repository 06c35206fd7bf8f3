// loadGltf: a small scene written by the test (as .gltf with a data: URI buffer, with an
// external .bin, and as .glb) checked value by value, bad files checked for a clear Error,
// and Crytek Sponza when the shared scenes are present.

#include "core/error.hpp"
#include "core/io/load_gltf_json_check.hpp"
#include "core/io/scene_loader.hpp"
#include "gltf_test_builder.hpp"
#include "loader_test_support.hpp"
#include "tests/test_meshes.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace svogi {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::expectError;
using test::TempDir;

using namespace test;  // GltfBuilder, kPng, base64, component type numbers

// The test scene: a textured quad under a translated, scaled root node, a triangle without
// normals, indices or material under a child node, a line primitive (skipped), a point and a
// spot light, a perspective and an orthographic (skipped) camera.
GltfBuilder testScene(bool imageInBuffer) {
    GltfBuilder b;
    const int quadPos = b.addVec3({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
    const int quadNrm = b.addVec3({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
    const int quadUv = b.add(std::vector<float>{0, 0, 1, 0, 1, 1, 0, 1}, kFloat, 2, "VEC2");
    const int quadIdx = b.add(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, kUShort, 1, "SCALAR");
    const int triPos = b.addVec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
    b.doc["meshes"] = json::array({
        {{"name", "quad"},
         {"primitives",
          {{{"attributes", {{"POSITION", quadPos}, {"NORMAL", quadNrm}, {"TEXCOORD_0", quadUv}}},
            {"indices", quadIdx},
            {"material", 0}}}}},
        {{"name", "tri"},
         {"primitives",
          {{{"attributes", {{"POSITION", triPos}}}},
           {{"attributes", {{"POSITION", triPos}}}, {"mode", 1}}}}},
    });
    b.doc["nodes"] = json::array({
        {{"name", "root"},
         {"mesh", 0},
         {"translation", {1, 2, 3}},
         {"scale", {2, 2, 2}},
         {"children", {1}}},
        {{"name", "child"}, {"mesh", 1}, {"translation", {0, 0, -1}}},
        {{"name", "lampNode"},
         {"translation", {0, 5, 0}},
         {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
        {{"name", "spotNode"},
         {"translation", {1, 4, 0}},
         {"rotation", {-0.70710678, 0, 0, 0.70710678}},
         {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}},
        {{"name", "camNode"}, {"camera", 0}, {"translation", {0, 1, 5}}},
        {{"name", "orthoNode"}, {"camera", 1}},
    });
    b.doc["scenes"] = json::array({{{"nodes", {0, 2, 3, 4, 5}}}});
    b.doc["scene"] = 0;
    b.doc["extensionsUsed"] = {"KHR_lights_punctual", "KHR_materials_emissive_strength"};
    b.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({
        {{"name", "lamp"},
         {"type", "point"},
         {"color", {1, 0.5, 0.25}},
         {"intensity", 100},
         {"range", 20},
         {"extras", {{"radius", 0.25}}}},
        {{"type", "spot"},
         {"intensity", 50},
         {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}},
    });
    b.doc["cameras"] = json::array({
        {{"name", "main"},
         {"type", "perspective"},
         {"perspective", {{"yfov", 0.9}, {"aspectRatio", 1.5}, {"znear", 0.1}, {"zfar", 100}}}},
        {{"type", "orthographic"},
         {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}},
    });
    b.doc["materials"] = json::array({{
        {"name", "textured"},
        {"pbrMetallicRoughness",
         {{"baseColorFactor", {0.5, 0.25, 1, 1}},
          {"baseColorTexture", {{"index", 0}}},
          {"metallicFactor", 0.7},
          {"roughnessFactor", 0.3}}},
        {"emissiveFactor", {1, 0.5, 0}},
        {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 8}}}}},
        {"alphaMode", "MASK"},
        {"alphaCutoff", 0.3},
        {"doubleSided", true},
    }});
    b.doc["textures"] = json::array({{{"source", 0}}});
    if (imageInBuffer)
        b.doc["images"] =
            json::array({{{"bufferView", b.addView(kPngBytes)}, {"mimeType", "image/png"}}});
    else
        b.doc["images"] = json::array({{{"uri", "tex.png"}}});
    return b;
}

void expectVec3(const glm::vec3& actual, const glm::vec3& expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-5f);
    EXPECT_NEAR(actual.y, expected.y, 1e-5f);
    EXPECT_NEAR(actual.z, expected.z, 1e-5f);
}

void expectTestScene(const Scene& s) {
    ASSERT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.triangleCount(), 3u);
    EXPECT_EQ(s.vertexCount(), 7u);
    ASSERT_EQ(s.materials.size(), 2u);  // "textured" and the added default

    const Mesh& quad = s.meshes[0];
    EXPECT_EQ(quad.name, "quad");
    EXPECT_EQ(quad.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    // world = translate(1, 2, 3) * scale(2)
    expectVec3(quad.positions[0], {1, 2, 3});
    expectVec3(quad.positions[2], {3, 4, 3});
    expectVec3(quad.positions[3], {1, 4, 3});
    ASSERT_EQ(quad.normals.size(), 4u);
    expectVec3(quad.normals[1], {0, 0, 1});  // renormalised after the scale
    ASSERT_EQ(quad.uvs.size(), 4u);
    EXPECT_EQ(quad.uvs[2], glm::vec2(1, 1));
    EXPECT_EQ(quad.material, 0u);

    const Mesh& tri = s.meshes[1];
    EXPECT_EQ(tri.indices, (std::vector<uint32_t>{0, 1, 2}));  // none in the file: 0..n-1
    // world = translate(1, 2, 3) * scale(2) * translate(0, 0, -1)
    expectVec3(tri.positions[0], {1, 2, 1});
    expectVec3(tri.positions[1], {3, 2, 1});
    expectVec3(tri.positions[2], {1, 4, 1});
    ASSERT_EQ(tri.normals.size(), 3u);  // computed
    expectVec3(tri.normals[0], {0, 0, 1});
    EXPECT_TRUE(tri.uvs.empty());
    EXPECT_EQ(tri.material, 1u);
    EXPECT_EQ(s.materials[1].name, "default");
    // glTF's default material: every property at its default (glTF 2.0, 3.9.6).
    EXPECT_EQ(s.materials[1].baseColorFactor, glm::vec4(1.0f));
    EXPECT_EQ(s.materials[1].metallic, 1.0f);
    EXPECT_EQ(s.materials[1].roughness, 1.0f);
    EXPECT_EQ(s.materials[1].emission(), glm::vec3(0.0f));

    const Material& m = s.materials[0];
    EXPECT_EQ(m.name, "textured");
    EXPECT_EQ(m.baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    EXPECT_FLOAT_EQ(m.metallic, 0.7f);
    EXPECT_FLOAT_EQ(m.roughness, 0.3f);
    EXPECT_EQ(m.emissiveFactor, glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_FLOAT_EQ(m.emissiveStrength, 8.0f);
    EXPECT_EQ(m.emission(), glm::vec3(8.0f, 4.0f, 0.0f));
    EXPECT_EQ(m.alphaMode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(m.alphaCutoff, 0.3f);
    EXPECT_TRUE(m.doubleSided);
    ASSERT_EQ(m.baseColorTexture.texture, 0);
    ASSERT_EQ(s.textures.size(), 1u);
    const Texture& t = s.textures[0];
    EXPECT_EQ(t.width, 2);
    EXPECT_EQ(t.height, 2);
    EXPECT_EQ(t.rgba8, (std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255,
                                             255, 255, 128}));

    ASSERT_EQ(s.lights.size(), 2u);
    const Light& lamp = s.lights[0];
    EXPECT_EQ(lamp.name, "lamp");
    EXPECT_EQ(lamp.type, LightType::Point);
    EXPECT_EQ(lamp.color, glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(lamp.intensity, 100.0f);
    EXPECT_FLOAT_EQ(lamp.range, 20.0f);
    EXPECT_FLOAT_EQ(lamp.radius, 0.25f);
    expectVec3(lamp.position, {0, 5, 0});
    const Light& spot = s.lights[1];
    EXPECT_EQ(spot.name, "spotNode");
    EXPECT_EQ(spot.type, LightType::Spot);
    EXPECT_FLOAT_EQ(spot.intensity, 50.0f);
    EXPECT_FLOAT_EQ(spot.innerConeAngle, 0.2f);
    EXPECT_FLOAT_EQ(spot.outerConeAngle, 0.6f);
    EXPECT_FLOAT_EQ(spot.radius, 0.0f);
    expectVec3(spot.position, {1, 4, 0});
    expectVec3(spot.direction, {0, -1, 0});  // -z rotated -90 degrees about x

    ASSERT_EQ(s.cameras.size(), 1u);  // the orthographic one is skipped
    const Camera& c = s.cameras[0];
    EXPECT_EQ(c.name, "main");
    expectVec3(c.position, {0, 1, 5});
    expectVec3(c.target, {0, 1, 4});
    expectVec3(c.up, {0, 1, 0});
    EXPECT_FLOAT_EQ(c.yfov, 0.9f);
    EXPECT_FLOAT_EQ(c.aspectRatio, 1.5f);
    EXPECT_FLOAT_EQ(c.znear, 0.1f);
    EXPECT_FLOAT_EQ(c.zfar, 100.0f);
}

TEST(LoadGltf, DataUriSceneHasExactContents) {
    TempDir dir;
    dir.write("tex.png", kPngBytes);
    const fs::path path = testScene(false).writeDataUri(dir, "scene.gltf");
    const Scene s = loadGltf(path);
    EXPECT_EQ(s.name, "scene");
    EXPECT_EQ(s.source, path);
    expectTestScene(s);
    EXPECT_EQ(s.textures[0].source, dir.path() / "tex.png");
}

TEST(LoadGltf, ExternalBinSceneHasExactContents) {
    TempDir dir;
    dir.write("tex.png", kPngBytes);
    expectTestScene(loadGltf(testScene(false).writeExternal(dir, "scene.gltf", "scene.bin")));
}

TEST(LoadGltf, GlbSceneWithImageInBufferHasExactContents) {
    TempDir dir;
    const Scene s = loadGltf(dir.write("scene.glb", testScene(true).glb()));
    expectTestScene(s);
    EXPECT_TRUE(s.textures[0].source.empty());
}

TEST(LoadGltf, NormalsUseInverseTransposeOfNonUniformScale) {
    TempDir dir;
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
    const float h = std::sqrt(0.5f);
    b.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] =
        b.addVec3({h, h, 0, h, h, 0, h, h, 0});
    b.doc["nodes"][0]["scale"] = {2, 1, 1};
    const Scene s = loadGltf(b.writeDataUri(dir, "scaled.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    expectVec3(s.meshes[0].positions[1], {2, 0, 0});
    // (1, 1, 0) through diag(1/2, 1, 1), normalised.
    expectVec3(s.meshes[0].normals[0], {1.0f / std::sqrt(5.0f), 2.0f / std::sqrt(5.0f), 0});
}

TEST(LoadGltf, MirroringTransformFlipsWinding) {
    TempDir dir;
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
    b.doc["nodes"][0]["matrix"] = {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const Scene s = loadGltf(b.writeDataUri(dir, "mirror.gltf"));
    EXPECT_EQ(s.meshes[0].indices, (std::vector<uint32_t>{0, 2, 1}));
    expectVec3(s.meshes[0].positions[1], {-1, 0, 0});
    expectVec3(s.meshes[0].normals[0], {0, 0, 1});  // still facing +z after the flip
}

TEST(LoadGltf, SparseAccessorSubstitutesValues) {
    TempDir dir;
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
    const int indices = b.addView({"\x01\x00", 2});
    const std::vector<float> value{5, 6, 7};
    const int values = b.addView({reinterpret_cast<const char*>(value.data()), 12});
    b.doc["accessors"][0]["sparse"] = {
        {"count", 1},
        {"indices", {{"bufferView", indices}, {"componentType", kUShort}}},
        {"values", {{"bufferView", values}}}};
    const Scene s = loadGltf(b.writeDataUri(dir, "sparse.gltf"));
    expectVec3(s.meshes[0].positions[0], {0, 0, 0});
    expectVec3(s.meshes[0].positions[1], {5, 6, 7});
    expectVec3(s.meshes[0].positions[2], {0, 1, 0});
}

TEST(LoadGltf, NormalizedUnsignedShortTexcoords) {
    TempDir dir;
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
    const int uv = b.add(std::vector<uint16_t>{0, 0, 65535, 0, 0, 32768}, kUShort, 2, "VEC2");
    b.doc["accessors"][uv]["normalized"] = true;
    b.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv;
    const Scene s = loadGltf(b.writeDataUri(dir, "uv16.gltf"));
    ASSERT_EQ(s.meshes[0].uvs.size(), 3u);
    EXPECT_EQ(s.meshes[0].uvs[1], glm::vec2(1, 0));
    EXPECT_FLOAT_EQ(s.meshes[0].uvs[2].y, 32768.0f / 65535.0f);
}

TEST(LoadGltf, NodeCycleIsVisitedOnce) {
    TempDir dir;
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
    b.doc["nodes"] =
        json::array({{{"mesh", 0}, {"children", {1}}}, {{"mesh", 0}, {"children", {0}}}});
    const Scene s = loadGltf(b.writeDataUri(dir, "cycle.gltf"));
    EXPECT_EQ(s.meshes.size(), 2u);
}

TEST(LoadGltf, SvogiDynamicExtrasMarkTheMeshesOfANodeOrAMeshDynamic) {
    // Three nodes over one two-primitive mesh and one plain mesh: the node's extras mark its
    // instance, the mesh's extras every instance of it, and nothing else is marked.
    GltfBuilder b;
    const int pos = b.addVec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const json prim = {{"attributes", {{"POSITION", pos}}}};
    b.doc["meshes"] = json::array({{{"name", "pair"}, {"primitives", json::array({prim, prim})}},
                                   {{"name", "marked"},
                                    {"primitives", json::array({prim})},
                                    {"extras", {{"svogi_dynamic", true}}}},
                                   {{"name", "plain"}, {"primitives", json::array({prim})}}});
    b.doc["nodes"] = json::array({{{"mesh", 0}, {"extras", {{"svogi_dynamic", 1}}}},
                                  {{"mesh", 0}, {"extras", {{"svogi_dynamic", false}}}},
                                  {{"mesh", 1}},
                                  {{"mesh", 2}, {"extras", {{"radius", 2}}}}});
    b.doc["scenes"] = json::array({{{"nodes", {0, 1, 2, 3}}}});
    b.doc["scene"] = 0;
    const TempDir dir;
    const Scene s = loadGltf(b.writeDataUri(dir, "dynamic.gltf"));
    ASSERT_EQ(s.meshes.size(), 6u);
    std::vector<std::pair<std::string, bool>> marks;
    for (const Mesh& m : s.meshes)
        marks.emplace_back(m.name, m.dynamic);
    const std::vector<std::pair<std::string, bool>> expected = {
        {"pair#0", true},  {"pair#1", true}, {"pair#0", false},
        {"pair#1", false}, {"marked", true}, {"plain", false}};
    EXPECT_EQ(marks, expected);
}

TEST(LoadGltf, MissingFileThrows) {
    TempDir dir;
    const fs::path path = dir.path() / "absent.gltf";
    expectError([&] { loadGltf(path); }, {path.string(), "not found"});
}

TEST(LoadGltf, TruncatedGlbThrows) {
    TempDir dir;
    const std::string glb = testScene(true).glb();
    const fs::path path = dir.write("cut.glb", std::string_view(glb).substr(0, glb.size() / 2));
    expectError([&] { loadGltf(path); }, {path.string(), "truncated"});
}

TEST(LoadGltf, GlbShorterThanHeaderThrows) {
    TempDir dir;
    const fs::path path = dir.write("tiny.glb", std::string_view("glTF\x02\0\0\0", 8));
    expectError([&] { loadGltf(path); }, {path.string(), "truncated"});
}

TEST(LoadGltf, MissingBufferFileThrows) {
    TempDir dir;
    const fs::path path = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {})
                              .writeExternal(dir, "nobin.gltf", "nobin.bin", false);
    expectError([&] { loadGltf(path); }, {path.string(), "nobin.bin", "not found"});
}

TEST(LoadGltf, MissingImageFileThrows) {
    TempDir dir;
    const fs::path path = testScene(false).writeDataUri(dir, "noimage.gltf");
    expectError([&] { loadGltf(path); }, {path.string(), "tex.png", "could not be loaded"});
}

TEST(LoadGltf, NanPositionThrows) {
    TempDir dir;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const fs::path path =
        triangleScene({0, 0, 0, nan, 0, 0, 0, 1, 0}, {}).writeDataUri(dir, "nan.gltf");
    expectError([&] { loadGltf(path); }, {path.string(), "non-finite"});
}

TEST(LoadGltf, InfPositionThrows) {
    TempDir dir;
    const float inf = std::numeric_limits<float>::infinity();
    const fs::path path =
        triangleScene({0, 0, 0, 1, 0, 0, 0, -inf, 0}, {}).writeDataUri(dir, "inf.gltf");
    expectError([&] { loadGltf(path); }, {path.string(), "non-finite"});
}

TEST(LoadGltf, IndexBeyondVertexCountThrows) {
    TempDir dir;
    const fs::path path =
        triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 3}).writeDataUri(dir, "index.gltf");
    expectError([&] { loadGltf(path); }, {path.string(), "out of range"});
}

TEST(LoadGltf, AccessorBeyondBufferViewThrows) {
    TempDir dir;
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
    b.doc["accessors"][0]["count"] = 4;  // 48 bytes from a 36-byte view
    const fs::path path = b.writeDataUri(dir, "accessor.gltf");
    expectError([&] { loadGltf(path); }, {path.string(), "accessor 0", "out of bounds"});
}

TEST(LoadGltf, BufferViewBeyondBufferThrows) {
    TempDir dir;
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
    b.doc["bufferViews"][0]["byteOffset"] = 8;  // 8 + 36 bytes of a 36-byte buffer
    const fs::path path = b.writeDataUri(dir, "view.gltf");
    expectError([&] { loadGltf(path); }, {path.string(), "bufferView 0", "out of bounds"});
}

TEST(LoadGltf, StrideSmallerThanElementThrows) {
    TempDir dir;
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
    b.doc["bufferViews"][0]["byteStride"] = 4;
    const fs::path path = b.writeDataUri(dir, "stride.gltf");
    expectError([&] { loadGltf(path); }, {path.string(), "accessor 0", "byteStride"});
}

TEST(LoadGltf, InterleavedStrideIsRespected) {
    TempDir dir;
    GltfBuilder b;
    // position (3 floats) + padding (1 float) per vertex: stride 16.
    const std::vector<float> data{0, 0, 0, -7, 1, 0, 0, -7, 0, 1, 0, -7};
    const int view = b.addView({reinterpret_cast<const char*>(data.data()), data.size() * 4}, 16);
    const int pos = b.addAccessor(view, kFloat, 3, "VEC3");
    b.doc["meshes"] = json::array({{{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}}});
    b.doc["nodes"] = json::array({{{"mesh", 0}}});
    b.doc["scenes"] = json::array({{{"nodes", {0}}}});
    const Scene s = loadGltf(b.writeDataUri(dir, "stride.gltf"));
    expectVec3(s.meshes[0].positions[1], {1, 0, 0});
    expectVec3(s.meshes[0].positions[2], {0, 1, 0});
}

TEST(LoadGltf, OnlyLinePrimitivesThrows) {
    TempDir dir;
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
    b.doc["meshes"][0]["primitives"][0]["mode"] = 1;
    const fs::path path = b.writeDataUri(dir, "lines.gltf");
    expectError([&] { loadGltf(path); },
                {path.string(), "no triangles", "1 primitive is LINES, which svogi skips"});
}

TEST(LoadGltf, MalformedJsonThrows) {
    TempDir dir;
    const fs::path path = dir.write("broken.gltf", "{\"asset\": {\"version\": \"2.0\"");
    expectError([&] { loadGltf(path); }, {path.string()});
}

// "[json.exception.parse_error.101] ..." is nlohmann's text, not the user's: the message says
// where the JSON breaks in plain words.
TEST(LoadGltf, MalformedJsonSaysWhereInPlainWords) {
    TempDir dir;
    const fs::path path = dir.write("broken.gltf", "{\"asset\": {\"version\": 2.0x}}");
    try {
        loadGltf(path);
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_EQ(
            what.rfind(path.string() + ": not valid JSON at byte 26 (line 1, column 26): ", 0), 0u)
            << what;
        EXPECT_EQ(what.find("json.exception"), std::string::npos) << what;
        EXPECT_EQ(what.find("parse_error"), std::string::npos) << what;
    }
}

// A binary file given a .gltf name: nlohmann quotes the bytes it stopped at; the message
// must not carry them raw.
TEST(LoadGltf, BinaryBytesAreNotEchoedRaw) {
    TempDir dir;
    const fs::path path = dir.write("binary.gltf", std::string_view("\x01\x02\x1b[2J\xff\xfe", 8));
    try {
        loadGltf(path);
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("not valid JSON at byte"), std::string::npos) << what;
        for (const char c : what)
            EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f)
                << "raw byte " << int(static_cast<unsigned char>(c)) << " in: " << what;
    }
}

std::string nestedArrays(size_t depth) {
    return std::string(depth, '[') + std::string(depth, ']');
}

// tinygltf converts JSON values recursively: 100,000 nested arrays (a 200 KB file) ran the
// stack out (a segmentation fault). The depth is refused, with the depth and the limit, before
// tinygltf sees the file, in .gltf and in a GLB's JSON chunk; up to the limit it loads.
TEST(LoadGltf, DeepJsonNestingIsRefusedBeforeTinygltf) {
    TempDir dir;
    for (const bool binary : {false, true}) {
        GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
        b.doc["extras"] = "RAW";
        b.rawExtras = nestedArrays(100000);
        const fs::path path =
            binary ? dir.write("deep.glb", b.glb()) : b.writeDataUri(dir, "deep.gltf");
        expectError([&] { loadGltf(path); }, {path.string(), "nests arrays and objects 100001 deep",
                                              "at most " + std::to_string(kMaxGltfJsonNesting)});
    }
}

TEST(LoadGltf, JsonNestingUpToTheLimitLoads) {
    TempDir dir;
    for (const size_t extra : {0, 1}) {
        GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
        b.doc["extras"] = "RAW";
        // The document is one level, its extras the rest.
        b.rawExtras = nestedArrays(kMaxGltfJsonNesting - 1 + extra);
        const fs::path path = b.writeDataUri(dir, "limit.gltf");
        if (extra == 0)
            EXPECT_EQ(loadGltf(path).triangleCount(), 1u);
        else
            expectError([&] { loadGltf(path); },
                        {path.string(), std::to_string(kMaxGltfJsonNesting + 1) + " deep"});
    }
}

const fs::path kSponza = fs::path(SVOGI_SOURCE_DIR) / ".." / "shared" / "scenes" / "sponza";

TEST(LoadGltf, SponzaHasItsPublishedCounts) {
    SVOGI_SKIP_IF_MISSING_DATA(kSponza / "sponza.gltf");
    const Scene s = loadGltf(kSponza / "sponza.gltf");
    EXPECT_EQ(s.meshes.size(), 25u);  // one mesh with 25 primitives
    EXPECT_EQ(s.triangleCount(), 262267u);
    EXPECT_EQ(s.vertexCount(), 192870u);
    EXPECT_EQ(s.materials.size(), 25u);
    EXPECT_TRUE(s.textures.empty());
    const Bounds3f b = s.bounds();
    EXPECT_NEAR(b.min.x, -19.2095f, 1e-3f);
    EXPECT_NEAR(b.max.y, 14.2943f, 1e-3f);
    for (const Mesh& m : s.meshes) {
        EXPECT_EQ(m.normals.size(), m.positions.size());
        EXPECT_EQ(m.uvs.size(), m.positions.size());
    }
}

TEST(LoadGltf, TexturedSponzaHasItsTextures) {
    SVOGI_SKIP_IF_MISSING_DATA(kSponza / "sponza_textured.gltf");
    const Scene s = loadGltf(kSponza / "sponza_textured.gltf");
    EXPECT_EQ(s.triangleCount(), 262267u);
    EXPECT_EQ(s.materials.size(), 25u);
    EXPECT_EQ(s.textures.size(), 24u);
    int masked = 0;
    for (const Material& m : s.materials)
        masked += m.alphaMode == AlphaMode::Mask ? 1 : 0;
    EXPECT_EQ(masked, 3);  // leaf, chain, Material__57
    for (const Texture& t : s.textures)
        EXPECT_EQ(t.rgba8.size(), static_cast<size_t>(t.width) * static_cast<size_t>(t.height) * 4);
}

}  // namespace
}  // namespace svogi
