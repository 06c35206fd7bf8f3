// generateTangents against frames worked out by hand: a planar quad whose uv layout is known
// (glTF's, v down the image) gives the exact tangent and sign, mirrored uvs give w = -1, a
// tilted normal gets the Gram-Schmidt tangent, a degenerate mapping any unit perpendicular.
// And loadGltf: a normal-mapped mesh without TANGENT gets these tangents, with one info line.

#include "core/scene/mesh_tangents.hpp"
#include "core/io/scene_loader.hpp"
#include "gltf_test_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace svogi {
namespace {

using namespace test;

// A w x h quad in the xy plane, normal +z, two counter-clockwise triangles.
Mesh quad(float w, float h, const glm::vec3& normal = {0, 0, 1}) {
    Mesh m;
    m.positions = {{0, 0, 0}, {w, 0, 0}, {w, h, 0}, {0, h, 0}};
    m.normals.assign(4, normal);
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

void expectTangents(const std::vector<glm::vec4>& tangents, const glm::vec4& expected) {
    ASSERT_EQ(tangents.size(), 4u);
    for (size_t v = 0; v < tangents.size(); ++v)
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(tangents[v][c], expected[c], 1e-6f) << "vertex " << v << " component " << c;
}

TEST(MeshTangents, UprightImageOnAQuadGivesPlusXAndPlusOne) {
    // The image upright on the quad: u = x / w, v = 1 - y / h (glTF's v runs down the image).
    // t = dP/du = +x; the image's up (-v) is +y = cross(+z, +x), so w = +1.
    const Mesh m = quad(2, 3);
    expectTangents(generateTangents(m, {{0, 1}, {1, 1}, {1, 0}, {0, 0}}), {1, 0, 0, 1});
}

TEST(MeshTangents, MirroredUvsGiveMinusOne) {
    // u = 1 - x / w: t = -x; up is still +y but cross(+z, -x) = -y, so w = -1.
    const Mesh m = quad(2, 3);
    expectTangents(generateTangents(m, {{1, 1}, {0, 1}, {0, 0}, {1, 0}}), {-1, 0, 0, -1});
}

TEST(MeshTangents, ImageTurnedAQuarterGivesPlusY) {
    // u = y, v = x: t = +y; up (-v) is -x = cross(+z, +y), so w = +1.
    const Mesh m = quad(1, 1);
    expectTangents(generateTangents(m, {{0, 0}, {0, 1}, {1, 1}, {1, 0}}), {0, 1, 0, 1});
}

TEST(MeshTangents, TangentIsOrthogonalisedAgainstATiltedNormal) {
    // n = (0.6, 0, 0.8): t = x - n (n . x) = (0.64, 0, -0.48), normalised (0.8, 0, -0.6).
    const Mesh m = quad(1, 1, {0.6f, 0, 0.8f});
    expectTangents(generateTangents(m, {{0, 1}, {1, 1}, {1, 0}, {0, 0}}), {0.8f, 0, -0.6f, 1});
}

TEST(MeshTangents, DegenerateUvsFallBackToAUnitPerpendicular) {
    const Mesh m = quad(1, 1, {0, 0.6f, 0.8f});
    const std::vector<glm::vec4> t = generateTangents(m, std::vector<glm::vec2>(4));
    for (const glm::vec4& v : t) {
        EXPECT_NEAR(glm::length(glm::vec3(v)), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(glm::vec3(v), m.normals[0]), 0.0f, 1e-6f);
        EXPECT_EQ(v.w, 1.0f);
    }
    for (const glm::vec3& n : {glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1)}) {
        const glm::vec3 p = anyPerpendicular(n);
        EXPECT_NEAR(glm::length(p), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(p, n), 0.0f, 1e-6f);
    }
}

TEST(MeshTangents, LoaderGeneratesTangentsForANormalMappedMeshWithoutThem) {
    // The upright quad again, through a glTF file with a normal texture and no TANGENT.
    GltfBuilder b = triangleScene({0, 0, 0, 2, 0, 0, 2, 3, 0, 0, 3, 0}, {0, 1, 2, 0, 2, 3});
    b.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] =
        b.add(std::vector<float>{0, 1, 1, 1, 1, 0, 0, 0}, kFloat, 2, "VEC2");
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.doc["materials"] = json::array({{{"normalTexture", {{"index", 0}}}}});
    b.doc["textures"] = json::array({{{"source", 0}}});
    b.doc["images"] =
        json::array({{{"bufferView", b.addView(kPngBytes)}, {"mimeType", "image/png"}}});
    const TempDir dir;
    CapturedLog log;
    const Scene s = loadGltf(b.writeDataUri(dir, "normalmap.gltf"));
    expectTangents(s.meshes[0].tangents, {1, 0, 0, 1});
    EXPECT_EQ(log.linesWith("generated tangents for 1 normal-mapped mesh"), 1u) << log.text();
}

TEST(MeshTangents, LoaderLeavesMeshesWithoutNormalTexturesWithoutTangents) {
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
    const TempDir dir;
    EXPECT_TRUE(loadGltf(b.writeDataUri(dir, "plain.gltf")).meshes[0].tangents.empty());
}

}  // namespace
}  // namespace svogi
