// Morph targets at their default weights (glTF 2.0, 3.7.2.2): the pyramid apex (y 0.5
// plus 0.5 * 1 + 0.5 * 1 = 1.5), node weights over mesh weights, sparse displacements, normals
// and tangents morphed before the node transform; and the one line about skins and animations.

#include "core/io/gltf_morph_targets.hpp"
#include "core/io/scene_loader.hpp"
#include "gltf_test_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace svogi {
namespace {

using namespace test;

// A triangle with its apex (vertex 2) at y 0.5 and two targets that each lift the apex by 1.
GltfBuilder morphTriangle(const std::vector<double>& meshWeights) {
    GltfBuilder b = triangleScene({-1, 0, 0, 1, 0, 0, 0, 0.5f, 0}, {});
    const int lift = b.addVec3({0, 0, 0, 0, 0, 0, 0, 1, 0});
    b.doc["meshes"][0]["primitives"][0]["targets"] =
        json::array({{{"POSITION", lift}}, {{"POSITION", lift}}});
    if (!meshWeights.empty())
        b.doc["meshes"][0]["weights"] = meshWeights;
    return b;
}

float apexY(GltfBuilder& b, const std::string& name) {
    const TempDir dir;
    const Scene s = loadGltf(b.writeDataUri(dir, name));
    return s.meshes.at(0).positions.at(2).y;
}

TEST(GltfMorphTargets, MeshWeightsMoveTheApex) {
    GltfBuilder b = morphTriangle({0.5, 0.5});
    EXPECT_FLOAT_EQ(apexY(b, "morph.gltf"), 1.5f);
}

TEST(GltfMorphTargets, NoWeightsIsTheBaseShape) {
    GltfBuilder b = morphTriangle({});
    EXPECT_FLOAT_EQ(apexY(b, "base.gltf"), 0.5f);
}

TEST(GltfMorphTargets, NodeWeightsOverrideMeshWeights) {
    GltfBuilder b = morphTriangle({0.5, 0.5});
    b.doc["nodes"][0]["weights"] = {1.0, 0.25};
    EXPECT_FLOAT_EQ(apexY(b, "node-weights.gltf"), 0.5f + 1.0f + 0.25f);
}

TEST(GltfMorphTargets, DisplacementIsAppliedBeforeTheNodeTransform) {
    GltfBuilder b = morphTriangle({1.0, 0.0});
    b.doc["nodes"][0]["scale"] = {1, 2, 1};
    b.doc["nodes"][0]["translation"] = {0, 10, 0};
    EXPECT_FLOAT_EQ(apexY(b, "scaled.gltf"), 10.0f + 2.0f * 1.5f);
}

TEST(GltfMorphTargets, SparseDisplacementChangesOnlyItsVertices) {
    GltfBuilder b = morphTriangle({0.5});
    // Target 0: no bufferView (zeros) and one sparse value, vertex 0 by (0, 0, 4).
    const int indices = b.addView({"\x00\x00", 2});
    const std::vector<float> value{0, 0, 4};
    const int values = b.addView({reinterpret_cast<const char*>(value.data()), 12});
    b.doc["accessors"].push_back(
        {{"componentType", kFloat},
         {"count", 3},
         {"type", "VEC3"},
         {"sparse",
          {{"count", 1},
           {"indices", {{"bufferView", indices}, {"componentType", kUShort}}},
           {"values", {{"bufferView", values}}}}}});
    b.doc["meshes"][0]["primitives"][0]["targets"][0]["POSITION"] =
        static_cast<int>(b.doc["accessors"].size()) - 1;
    const TempDir dir;
    const Scene s = loadGltf(b.writeDataUri(dir, "sparse-morph.gltf"));
    EXPECT_FLOAT_EQ(s.meshes[0].positions[0].z, 2.0f);
    EXPECT_FLOAT_EQ(s.meshes[0].positions[2].y, 0.5f);  // target 1 has weight 0
}

TEST(GltfMorphTargets, NormalsAndTangentsAreMorphedThenNormalised) {
    GltfBuilder b = morphTriangle({1.0, 0.0});
    json& prim = b.doc["meshes"][0]["primitives"][0];
    prim["attributes"]["NORMAL"] = b.addVec3({0, 0, 1, 0, 0, 1, 0, 0, 1});
    prim["attributes"]["TANGENT"] =
        b.add(std::vector<float>{1, 0, 0, -1, 1, 0, 0, -1, 1, 0, 0, -1}, kFloat, 4, "VEC4");
    prim["targets"][0]["NORMAL"] = b.addVec3({1, 0, 0, 0, 0, 0, 0, 0, 0});
    prim["targets"][0]["TANGENT"] = b.addVec3({0, 0, 0, 0, 1, 0, 0, 0, 0});
    const TempDir dir;
    const Scene s = loadGltf(b.writeDataUri(dir, "morph-normals.gltf"));
    const Mesh& m = s.meshes[0];
    const float h = std::sqrt(0.5f);
    EXPECT_NEAR(m.normals[0].x, h, 1e-6f);
    EXPECT_NEAR(m.normals[0].z, h, 1e-6f);
    EXPECT_NEAR(m.normals[1].z, 1.0f, 1e-6f);
    EXPECT_NEAR(m.tangents[1].x, h, 1e-6f);
    EXPECT_NEAR(m.tangents[1].y, h, 1e-6f);
    EXPECT_EQ(m.tangents[1].w, -1.0f);  // the sign is not morphed
}

TEST(GltfMorphTargets, DisplacementCountMustMatchTheVertices) {
    GltfBuilder b = morphTriangle({1.0});
    b.doc["meshes"][0]["primitives"][0]["targets"][0]["POSITION"] = b.addVec3({0, 1, 0});
    const TempDir dir;
    const fs::path path = b.writeDataUri(dir, "short-target.gltf");
    expectError([&] { loadGltf(path); },
                {path.string(), "morph target 0 POSITION", "1 elements for 3 vertices"});
}

TEST(GltfMorphTargets, DefaultWeightsPadWithZeros) {
    tinygltf::Mesh mesh;
    mesh.primitives.resize(1);
    mesh.primitives[0].targets.resize(3);
    mesh.weights = {0.25};
    tinygltf::Node node;
    EXPECT_EQ(defaultMorphWeights(node, mesh), (std::vector<float>{0.25f, 0.0f, 0.0f}));
    node.weights = {1.0, 2.0};
    EXPECT_EQ(defaultMorphWeights(node, mesh), (std::vector<float>{1.0f, 2.0f, 0.0f}));
}

TEST(GltfMorphTargets, SkinsAndAnimationsGetOneLineAboutTheStaticPose) {
    GltfBuilder b = morphTriangle({0.5, 0.5});
    b.doc["nodes"].push_back({{"name", "joint"}});
    b.doc["skins"] = json::array({{{"joints", {1}}}});
    const int times = b.add(std::vector<float>{0, 1}, kFloat, 1, "SCALAR");
    const int weights = b.add(std::vector<float>{0, 0, 1, 1}, kFloat, 1, "SCALAR");
    b.doc["animations"] = json::array(
        {{{"samplers", {{{"input", times}, {"output", weights}}}},
          {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}}});
    const TempDir dir;
    const fs::path path = b.writeDataUri(dir, "animated.gltf");
    CapturedLog log;
    EXPECT_FLOAT_EQ(loadGltf(path).meshes[0].positions[2].y, 1.5f);
    EXPECT_EQ(log.linesWith("static pose"), 1u) << log.text();
    EXPECT_EQ(log.linesWith("skins (1"), 1u) << log.text();
    EXPECT_EQ(log.linesWith("animations (1)"), 1u) << log.text();
}

}  // namespace
}  // namespace svogi
