#include "core/scene/scene.hpp"
#include "core/error.hpp"
#include "core/scene/scene_report.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

using svogi::Mesh;
using svogi::Scene;

namespace {

Scene triangleScene() {
    Scene s;
    s.name = "triangle";
    s.materials.push_back({.name = "white"});
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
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

}  // namespace

TEST(Scene, CountsAndBounds) {
    Scene s = triangleScene();
    s.meshes.push_back(s.meshes[0]);
    s.meshes[1].positions[2] = {0, 0, -3};
    EXPECT_EQ(s.triangleCount(), 2u);
    EXPECT_EQ(s.vertexCount(), 6u);
    EXPECT_EQ(s.bounds().min, glm::vec3(0, 0, -3));
    EXPECT_EQ(s.bounds().max, glm::vec3(1, 2, 0));
    EXPECT_EQ(validationError(s), "");
}

TEST(Scene, ValidateRejectsNonFinitePositions) {
    Scene s = triangleScene();
    s.meshes[0].positions[1].y = std::numeric_limits<float>::quiet_NaN();
    EXPECT_NE(validationError(s).find("non-finite"), std::string::npos);
    s.meshes[0].positions[1].y = std::numeric_limits<float>::infinity();
    EXPECT_NE(validationError(s).find("vertex 1"), std::string::npos);
}

TEST(Scene, ValidateRejectsGeometryTooLargeForFloat) {
    Scene s = triangleScene();
    s.source = "/some/huge.obj";
    s.meshes[0].positions[1].x = 1e30f;
    const std::string error = validationError(s);
    EXPECT_NE(error.find("/some/huge.obj"), std::string::npos) << error;
    EXPECT_NE(error.find("1e+30 m from the origin"), std::string::npos) << error;
    // A non-finite position is still named as such, not as a size.
    s.meshes[0].positions[2].y = std::numeric_limits<float>::infinity();
    EXPECT_NE(validationError(s).find("non-finite"), std::string::npos);
}

TEST(Scene, ValidateRejectsBadIndicesAndReferences) {
    Scene s = triangleScene();
    s.meshes[0].indices[2] = 3;
    EXPECT_NE(validationError(s).find("out of range"), std::string::npos);
    s = triangleScene();
    s.meshes[0].material = 1;
    EXPECT_NE(validationError(s).find("material 1"), std::string::npos);
    s = triangleScene();
    s.meshes[0].indices.clear();
    EXPECT_NE(validationError(s).find("no triangles"), std::string::npos);
    s = triangleScene();
    s.source = "/some/file.obj";
    s.materials[0].baseColorTexture.texture = 0;
    EXPECT_NE(validationError(s).find("/some/file.obj"), std::string::npos);
}

TEST(Scene, DegenerateTrianglesAreValid) {
    // Zero-area triangles are legal input; the voxelizer must cope (and its tests say how).
    Scene s = triangleScene();
    s.meshes[0].positions[2] = s.meshes[0].positions[1];
    EXPECT_EQ(validationError(s), "");
}

TEST(Scene, VertexNormalsAreAreaWeighted) {
    Mesh m;
    // Two triangles sharing vertex 0: one in z = 0 (area 2), one in x = 0 (area 0.5).
    m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1}, {0, 1, 0}};
    m.indices = {0, 1, 2, 0, 3, 4};
    svogi::computeVertexNormals(m);
    const glm::vec3 expected = glm::normalize(glm::vec3(-1.0f, 0.0f, 4.0f));
    EXPECT_NEAR(m.normals[0].x, expected.x, 1e-6f);
    EXPECT_NEAR(m.normals[0].z, expected.z, 1e-6f);
    EXPECT_NEAR(m.normals[1].z, 1.0f, 1e-6f);
    EXPECT_NEAR(m.normals[3].x, -1.0f, 1e-6f);
}

TEST(SceneReport, CountsLightsAndCameras) {
    Scene s = triangleScene();
    s.lights.push_back({.name = "sun", .type = svogi::LightType::Directional, .intensity = 3.0f});
    s.cameras.push_back({.name = "cam"});
    const nlohmann::json d = svogi::describeScene(s);
    EXPECT_EQ(d["triangles"], 1);
    EXPECT_EQ(d["vertices"], 3);
    EXPECT_EQ(d["lights"][0]["type"], "directional");
    EXPECT_EQ(d["lights"][0]["intensity"], 3.0);
    EXPECT_FALSE(d["lights"][0].contains("position"));
    EXPECT_EQ(d["cameras"][0]["name"], "cam");
    const std::string text = svogi::formatSceneDescription(d);
    EXPECT_NE(text.find("triangles  1"), std::string::npos);
    EXPECT_EQ(d["degenerate_triangles"], 0);
    EXPECT_EQ(d["duplicate_triangles"], 0);
    EXPECT_NE(text.find("degenerate 0"), std::string::npos) << text;
    EXPECT_NE(text.find("sun"), std::string::npos);
}

TEST(Scene, DefaultCameraSeesTheWholeBounds) {
    svogi::Bounds3f b;
    b.expand(glm::vec3(-1.0f, 0.0f, -2.0f));
    b.expand(glm::vec3(3.0f, 1.0f, 2.0f));
    const svogi::Camera c = svogi::makeDefaultCamera(b);
    EXPECT_EQ(c.target, b.center());
    // Every corner lies within the vertical half-angle seen from the camera.
    const glm::vec3 forward = glm::normalize(c.target - c.position);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                               (i & 4) ? b.max.z : b.min.z);
        const float cosAngle = glm::dot(glm::normalize(corner - c.position), forward);
        EXPECT_GT(cosAngle, std::cos(0.5f * c.yfov) - 1e-5f);
    }
}

// A tall box and a wide one, through the default camera's view-projection (as
// gpu/scene/camera_matrices.cpp builds it, here from glm directly) for a square image and a
// wider one: every corner is in front of the camera and inside [-0.9, 0.9] in NDC x and y (the
// frame keeps a margin: a tall object touched it), and in the square image the box is not tiny
// (it spans more than half of the frame in height or width).
TEST(SceneDefaultCamera, FramesTallAndWideBoxesWithAMargin) {
    for (const glm::vec3 size : {glm::vec3(1.0f, 10.0f, 1.0f), glm::vec3(10.0f, 1.0f, 1.0f)}) {
        svogi::Bounds3f b;
        b.expand(glm::vec3(2.0f, -1.0f, 3.0f));  // off the origin: framing is about the centre
        b.expand(glm::vec3(2.0f, -1.0f, 3.0f) + size);
        const svogi::Camera c = svogi::makeDefaultCamera(b);
        for (const float aspect : {1.0f, 16.0f / 9.0f}) {
            const glm::mat4 viewProjection = glm::perspective(c.yfov, aspect, c.znear, 1000.0f) *
                                             glm::lookAt(c.position, c.target, c.up);
            glm::vec2 low(std::numeric_limits<float>::max()), high(-low);
            for (int i = 0; i < 8; ++i) {
                const glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                                       (i & 4) ? b.max.z : b.min.z);
                const glm::vec4 clip = viewProjection * glm::vec4(corner, 1.0f);
                ASSERT_GT(clip.w, c.znear);
                const glm::vec2 ndc = glm::vec2(clip) / clip.w;
                EXPECT_LE(std::abs(ndc.x), 0.9f) << "box " << size.x << "x" << size.y << ", aspect "
                                                 << aspect << ", corner " << i;
                EXPECT_LE(std::abs(ndc.y), 0.9f) << "box " << size.x << "x" << size.y << ", aspect "
                                                 << aspect << ", corner " << i;
                low = glm::min(low, ndc);
                high = glm::max(high, ndc);
            }
            // The frame spans 2 in NDC: more than half of it in the box's long direction, for
            // the square image the framing is fitted to (a wider one shows the wide box at
            // 0.47 of its width: the camera does not know the aspect ratio).
            if (aspect == 1.0f) {
                EXPECT_GT(std::max(high.x - low.x, high.y - low.y), 1.0f)
                    << "box " << size.x << "x" << size.y;
            }
        }
    }
}

// A scene 1e-4 m across is framed as the same scene 1 m across, scaled (there was an absolute
// floor of 1 mm on the framing radius).
TEST(SceneDefaultCamera, FramingIsScaleInvariant) {
    svogi::Bounds3f metre, tiny;
    metre.expand(glm::vec3(-1.0f, -0.05f, -1.0f));
    metre.expand(glm::vec3(1.0f, 0.5f, 1.0f));
    tiny.expand(glm::vec3(-1e-4f, -0.05e-4f, -1e-4f));
    tiny.expand(glm::vec3(1e-4f, 0.5e-4f, 1e-4f));
    const svogi::Camera a = svogi::makeDefaultCamera(metre);
    const svogi::Camera b = svogi::makeDefaultCamera(tiny);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(b.position[i], 1e-4f * a.position[i], 1e-9f);
        EXPECT_NEAR(b.target[i], 1e-4f * a.target[i], 1e-9f);
    }
    EXPECT_NEAR(b.znear, 1e-4f * a.znear, 1e-10f);
    EXPECT_EQ(b.yfov, a.yfov);
}
