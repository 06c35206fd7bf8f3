#include "core/scene/cornell_box.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>

using svogi::Scene;

namespace {

const svogi::Mesh& meshNamed(const Scene& scene, const std::string& name) {
    for (const svogi::Mesh& m : scene.meshes)
        if (m.name == name)
            return m;
    throw std::runtime_error("no mesh " + name);
}

}  // namespace

TEST(CornellBox, ClassicGeometryAndCounts) {
    const Scene s = svogi::makeCornellBox();
    // 5 walls + light quad = 12 triangles; two blocks of 5 quads each = 20 triangles.
    EXPECT_EQ(s.triangleCount(), 32u);
    EXPECT_EQ(s.vertexCount(), 6u * 4u + 2u * 5u * 4u);
    EXPECT_EQ(s.materials.size(), 4u);
    const svogi::Bounds3f b = s.bounds();
    EXPECT_NEAR(b.min.x, 0.0f, 1e-6f);
    EXPECT_NEAR(b.max.x, 0.556f, 1e-6f);
    EXPECT_NEAR(b.max.y, 0.5488f, 1e-6f);
    EXPECT_NEAR(b.max.z, 0.5592f, 1e-6f);
    ASSERT_EQ(s.lights.size(), 1u);
    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_NEAR(s.cameras[0].position.z, -0.8f, 1e-6f);
    EXPECT_NEAR(s.cameras[0].yfov, 39.3077f * 3.14159265f / 180.0f, 1e-6f);
}

TEST(CornellBox, NormalsFaceTheInsideAndTheCamera) {
    const Scene s = svogi::makeCornellBox();
    EXPECT_GT(meshNamed(s, "floor").normals[0].y, 0.99f);
    EXPECT_LT(meshNamed(s, "ceiling").normals[0].y, -0.99f);
    EXPECT_LT(meshNamed(s, "light").normals[0].y, -0.99f);
    EXPECT_LT(meshNamed(s, "back_wall").normals[0].z, -0.99f);
    EXPECT_LT(meshNamed(s, "left_wall_red").normals[0].x, -0.99f);  // red wall at x = 0.55
    EXPECT_GT(meshNamed(s, "right_wall_green").normals[0].x, 0.99f);
    // Winding agrees with the stored normal (counter-clockwise seen from the front).
    for (const svogi::Mesh& m : s.meshes)
        for (size_t t = 0; t < m.indices.size(); t += 3) {
            const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                            c = m.positions[m.indices[t + 2]];
            EXPECT_GT(glm::dot(glm::cross(b - a, c - a), m.normals[m.indices[t]]), 0.0f) << m.name;
        }
    // Block tops face up.
    EXPECT_GT(meshNamed(s, "short_block").normals[0].y, 0.99f);
    EXPECT_GT(meshNamed(s, "tall_block").normals[0].y, 0.99f);
}

TEST(CornellBox, LightMatchesTheEmissiveQuad) {
    const Scene s = svogi::makeCornellBox();
    const svogi::Light& l = s.lights[0];
    const float area = 0.130f * 0.105f;
    EXPECT_NEAR(glm::pi<float>() * l.radius * l.radius, area, 1e-7f);
    EXPECT_NEAR(l.intensity * l.color.x, 18.387f * area, 1e-5f);
    EXPECT_NEAR(l.intensity * l.color.z, 6.75357f * area, 1e-5f);
    EXPECT_NEAR(l.position.x, 0.278f, 1e-6f);
    EXPECT_NEAR(l.position.y, 0.5478f, 1e-6f);  // 1 mm below the ceiling, 0.9 mm below the quad
    EXPECT_EQ(l.type, svogi::LightType::Spot);
    EXPECT_EQ(l.direction, glm::vec3(0.0f, -1.0f, 0.0f));
    EXPECT_FLOAT_EQ(l.outerConeAngle, 0.5f * glm::pi<float>());
    // A diffuse emitter's profile: I = I0 cos(angle), t = cos(angle) with inner 0, outer 90.
    EXPECT_EQ(l.innerConeAngle, 0.0f);
    EXPECT_EQ(l.spotExponent, 1.0f);
    const svogi::Material& light = s.materials[meshNamed(s, "light").material];
    EXPECT_TRUE(light.isEmissive());
    // Seen by the camera, but its voxels do not emit the light a second time.
    EXPECT_TRUE(light.isLightSurface);
    EXPECT_EQ(light.voxelEmission(), glm::vec3(0.0f));
    EXPECT_FLOAT_EQ(light.emission().y, 13.9873f);
    for (const svogi::Material& m : s.materials) {
        if (m.name != "light") {
            EXPECT_FALSE(m.isEmissive()) << m.name;
        }
    }
}

TEST(CornellBox, InsertedMeshStandsOnTheFloorAtTheGivenHeight) {
    const std::filesystem::path off = std::filesystem::temp_directory_path() /
                                      ("svogi_cornell_" + std::to_string(::getpid()) + ".off");
    {
        std::ofstream f(off);
        // A tetrahedron 2 units high, far from the origin.
        f << "OFF\n4 4 0\n10 5 10\n12 5 10\n10 5 12\n10 7 10\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    }
    svogi::CornellBoxOptions options;
    options.blocks = false;
    options.inserts.push_back({.path = off, .height = 0.2f});
    const Scene s = svogi::makeCornellBox(options);
    EXPECT_EQ(s.triangleCount(), 12u + 4u);
    const svogi::Mesh& tet = s.meshes.back();
    const svogi::Bounds3f b = tet.bounds();
    EXPECT_NEAR(b.min.y, 0.0f, 1e-6f);
    EXPECT_NEAR(b.max.y, 0.2f, 1e-6f);
    EXPECT_NEAR(b.center().x, 0.278f, 1e-6f);
    EXPECT_NEAR(b.center().z, 0.2796f, 1e-6f);
    // An OFF file has no materials: the mesh takes the box's white.
    EXPECT_EQ(s.materials.size(), 4u);
    EXPECT_EQ(s.materials[tet.material].name, "white");
    std::filesystem::remove(off);
}

TEST(CornellBox, MissingInsertNamesTheFile) {
    svogi::CornellBoxOptions options;
    options.inserts.push_back({.path = "/nonexistent/bunny.off"});
    try {
        svogi::makeCornellBox(options);
        FAIL() << "no error";
    } catch (const svogi::Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/bunny.off"), std::string::npos);
    }
}
