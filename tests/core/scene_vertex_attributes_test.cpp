// Scene::validate on the vertex attributes besides positions (issue 25's scene model): counts
// must match the positions, values must be finite (an infinite texture coordinate crashed the
// CPU attribute reference: tests/fuzz/regressions/cli/obj_infinite_uv_textured_validate), and
// texture references must exist and read texCoord 0 or 1.
#include "core/error.hpp"
#include "core/scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

using svogi::Mesh;
using svogi::Scene;

namespace {

Scene texturedTriangle() {
    Scene s;
    s.name = "triangle";
    s.materials.push_back({.name = "white"});
    Mesh m;
    m.name = "tri";
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
    m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    m.uvs = {{0, 0}, {1, 0}, {0, 1}};
    m.uvs1 = {{0, 0}, {1, 0}, {0, 1}};
    m.colors = {glm::vec4(1.0f), glm::vec4(1.0f), glm::vec4(1.0f)};
    m.tangents = {{1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}};
    m.indices = {0, 1, 2};
    s.meshes.push_back(m);
    return s;
}

std::string validationError(const Scene& s) {
    try {
        s.validate();
    } catch (const svogi::Error& e) {
        return e.what();
    }
    return "";
}

constexpr float kInf = std::numeric_limits<float>::infinity();

}  // namespace

TEST(SceneVertexAttributes, AFullyAttributedTriangleIsValid) {
    EXPECT_EQ(validationError(texturedTriangle()), "");
}

TEST(SceneVertexAttributes, NonFiniteValuesAreRefusedNamingTheAttributeAndVertex) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    struct Case {
        const char* expected;
        void (*spoil)(Mesh&, float);
        float value;
    };
    const Case cases[] = {
        {"vertex 1 has a non-finite texture coordinate (inf)",
         [](Mesh& m, float v) { m.uvs[1].x = v; }, kInf},
        {"vertex 2 has a non-finite second-set texture coordinate (-inf)",
         [](Mesh& m, float v) { m.uvs1[2].y = v; }, -kInf},
        {"vertex 0 has a non-finite normal (nan)", [](Mesh& m, float v) { m.normals[0].z = v; },
         nan},
        {"vertex 1 has a non-finite vertex colour (inf)",
         [](Mesh& m, float v) { m.colors[1].a = v; }, kInf},
        {"vertex 2 has a non-finite tangent (nan)", [](Mesh& m, float v) { m.tangents[2].w = v; },
         nan},
    };
    for (const Case& c : cases) {
        Scene s = texturedTriangle();
        c.spoil(s.meshes[0], c.value);
        const std::string error = validationError(s);
        EXPECT_NE(error.find("mesh 0 'tri'"), std::string::npos) << error;
        EXPECT_NE(error.find(c.expected), std::string::npos) << error;
    }
}

TEST(SceneVertexAttributes, CountsMustMatchThePositions) {
    Scene s = texturedTriangle();
    s.meshes[0].colors.pop_back();
    EXPECT_NE(validationError(s).find("2 vertex colours for 3 vertices"), std::string::npos);
    s = texturedTriangle();
    s.meshes[0].tangents.push_back(glm::vec4(1.0f));
    EXPECT_NE(validationError(s).find("4 tangents for 3 vertices"), std::string::npos);
    s = texturedTriangle();
    s.meshes[0].uvs1.clear();  // an absent attribute is fine
    EXPECT_EQ(validationError(s), "");
}

TEST(SceneVertexAttributes, TextureReferencesMustExistAndReadSetZeroOrOne) {
    Scene s = texturedTriangle();
    s.materials[0].emissiveTexture.texture = 0;  // no texture 0
    EXPECT_NE(validationError(s).find("emissive texture 0 does not exist"), std::string::npos);
    s = texturedTriangle();
    svogi::Texture white;
    white.width = white.height = 1;
    white.rgba8 = {255, 255, 255, 255};
    s.textures.push_back(white);
    s.materials[0].normalTexture.texture = 0;
    s.materials[0].normalTexture.texCoord = 2;
    EXPECT_NE(validationError(s).find("normal texture reads texCoord 2"), std::string::npos);
    s.materials[0].normalTexture.texCoord = 1;
    EXPECT_EQ(validationError(s), "");
}

TEST(SceneVertexAttributes, TextureTransformTurnsAsGltfViewersDo) {
    svogi::TextureRef ref;
    EXPECT_FALSE(ref.hasTransform());
    EXPECT_EQ(ref.transformUv({0.25f, 0.75f}), glm::vec2(0.25f, 0.75f));
    // The rotation glTF viewers apply (u' = c u + s v, v' = -s u + c v; see scene.cpp): a
    // quarter turn maps (1, 0) to (0, -1) and (0, 1) to (1, 0), counter-clockwise in an image
    // whose v axis points down.
    ref.rotation = static_cast<float>(M_PI / 2);
    const glm::vec2 x = ref.transformUv({1.0f, 0.0f}), y = ref.transformUv({0.0f, 1.0f});
    EXPECT_NEAR(x.x, 0.0f, 1e-6f);
    EXPECT_NEAR(x.y, -1.0f, 1e-6f);
    EXPECT_NEAR(y.x, 1.0f, 1e-6f);
    EXPECT_NEAR(y.y, 0.0f, 1e-6f);
    // Scale first, then rotation, then offset.
    ref.rotation = 0.0f;
    ref.scale = {2.0f, 3.0f};
    ref.offset = {0.5f, -0.25f};
    EXPECT_TRUE(ref.hasTransform());
    EXPECT_EQ(ref.transformUv({0.25f, 0.5f}), glm::vec2(1.0f, 1.25f));
}
