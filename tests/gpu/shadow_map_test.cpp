// Shadow maps: every texel of a cube face, spot map and directional map holds the depth of the
// nearest surface along the texel centre's ray, as a CPU ray cast finds it, in the conventions
// of gpu/scene/shadow_map.hpp (cube faces addressed as GL's samplerCube does; linear depth).
#include "gpu/scene/shadow_map.hpp"
#include "core/error.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace svogi {
namespace {

/// A quad corner, corner + u, corner + u + v, corner + v as one mesh.
Mesh quad(const glm::vec3& corner, const glm::vec3& u, const glm::vec3& v, uint32_t material = 0) {
    Mesh m;
    m.name = "quad";
    m.positions = {corner, corner + u, corner + u + v, corner + v};
    m.normals.assign(4, glm::normalize(glm::cross(u, v)));
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.material = material;
    return m;
}

Mesh triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    Mesh m;
    m.name = "triangle";
    m.positions = {a, b, c};
    m.normals.assign(3, glm::normalize(glm::cross(b - a, c - a)));
    m.indices = {0, 1, 2};
    return m;
}

/// A closed room [-2, 2] x [0, 3] x [-2, 2] and two tilted triangles inside it, so that every
/// cube face sees something and no direction is symmetric.
Scene roomScene() {
    Scene s;
    s.name = "shadow test room";
    s.materials.push_back(Material{});
    const glm::vec3 lo(-2, 0, -2);
    const glm::vec3 hi(2, 3, 2);
    s.meshes.push_back(quad(lo, {4, 0, 0}, {0, 0, 4}));           // floor
    s.meshes.push_back(quad({-2, 3, -2}, {4, 0, 0}, {0, 0, 4}));  // ceiling
    s.meshes.push_back(quad(lo, {0, 3, 0}, {0, 0, 4}));           // -x wall
    s.meshes.push_back(quad({2, 0, -2}, {0, 3, 0}, {0, 0, 4}));   // +x wall
    s.meshes.push_back(quad(lo, {4, 0, 0}, {0, 3, 0}));           // -z wall
    s.meshes.push_back(quad({-2, 0, 2}, {4, 0, 0}, {0, 3, 0}));   // +z wall
    s.meshes.push_back(triangle({-1, 1.0f, -1}, {0.8f, 0.6f, -0.5f}, {0.2f, 1.2f, 1}));
    s.meshes.push_back(triangle({1.5f, 0.5f, -1}, {1.5f, 2.5f, 0}, {1.2f, 1, 1.5f}));
    (void)hi;
    return s;
}

/// Nearest hit along a ray: distance (in units of |direction|) and the mesh it hit.
struct Hit {
    double t = std::numeric_limits<double>::infinity();
    int mesh = -1;
};

Hit castRay(const Scene& scene, const glm::dvec3& origin, const glm::dvec3& direction) {
    Hit hit;
    for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
        const Mesh& m = scene.meshes[mi];
        for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
            // Moeller-Trumbore, double precision, both sides.
            const glm::dvec3 a(m.positions[m.indices[i]]);
            const glm::dvec3 e1 = glm::dvec3(m.positions[m.indices[i + 1]]) - a;
            const glm::dvec3 e2 = glm::dvec3(m.positions[m.indices[i + 2]]) - a;
            const glm::dvec3 p = glm::cross(direction, e2);
            const double det = glm::dot(e1, p);
            if (std::fabs(det) < 1e-14)
                continue;
            const glm::dvec3 s = origin - a;
            const double u = glm::dot(s, p) / det;
            const glm::dvec3 q = glm::cross(s, e1);
            const double v = glm::dot(direction, q) / det;
            const double t = glm::dot(e2, q) / det;
            if (u < 0 || v < 0 || u + v > 1 || t <= 0 || t >= hit.t)
                continue;
            hit = {t, static_cast<int>(mi)};
        }
    }
    return hit;
}

/// The direction a samplerCube lookup reads at (s, t) in [-1, 1]^2 of a face: the inverse of
/// the OpenGL 4.5 spec's table 8.19 (face selection by major axis).
glm::dvec3 cubeDirection(int face, double sc, double tc) {
    switch (face) {
        case 0:
            return {1, -tc, -sc};  // +x: sc = -rz, tc = -ry
        case 1:
            return {-1, -tc, sc};  // -x: sc = +rz, tc = -ry
        case 2:
            return {sc, 1, tc};  // +y: sc = +rx, tc = +rz
        case 3:
            return {sc, -1, -tc};  // -y: sc = +rx, tc = -rz
        case 4:
            return {sc, -tc, 1};  // +z: sc = +rx, tc = -ry
        default:
            return {-sc, -tc, -1};  // -z: sc = -rx, tc = -ry
    }
}

/// Compares a map with the ray cast. `ray(x, y, dx, dy)` gives (origin, direction, depth scale):
/// the expected depth is t * scale at texel (x + 0.5 + dx, y + 0.5 + dy), 1 where nothing is hit.
/// Texels whose centre lies within 0.01 texel of a silhouette edge are skipped (rasterization
/// snaps vertices to sub-pixel precision, so who covers them is not exact).
template <typename RayFn>
void expectDepthsMatchRayCast(const Scene& scene, const std::vector<float>& depths, int r,
                              RayFn ray, const std::string& what, double tolerance = 2e-4) {
    int checked = 0;
    int failures = 0;
    double worst = 0.0;
    for (int y = 0; y < r; ++y)
        for (int x = 0; x < r; ++x) {
            const auto [origin, direction, scale] = ray(x, y, 0.0, 0.0);
            const Hit centre = castRay(scene, origin, direction);
            bool edge = false;
            for (const glm::dvec2 d : {glm::dvec2(0.01, 0), glm::dvec2(-0.01, 0),
                                       glm::dvec2(0, 0.01), glm::dvec2(0, -0.01)}) {
                const auto [o, dir, s] = ray(x, y, d.x, d.y);
                edge = edge || castRay(scene, o, dir).mesh != centre.mesh;
            }
            if (edge)
                continue;
            ++checked;
            const double expected = centre.mesh < 0 ? 1.0 : centre.t * scale;
            const double stored = depths[static_cast<std::size_t>(y * r + x)];
            const double error = std::fabs(stored - expected);
            worst = std::max(worst, error);
            if (error > tolerance && failures++ < 5)
                ADD_FAILURE() << what << " texel (" << x << ", " << y << "): stored " << stored
                              << ", ray cast " << expected;
        }
    EXPECT_EQ(failures, 0) << what << ": worst error " << worst;
    EXPECT_GT(checked, r * r * 9 / 10) << what << ": too many edge texels skipped";
}

using Ray = std::tuple<glm::dvec3, glm::dvec3, double>;

TEST(ShadowMap, CubeFacesHoldTheDistanceToTheNearestSurface) {
    Scene scene = roomScene();
    Light point;
    point.name = "bulb";
    point.type = LightType::Point;
    point.position = {0.5f, 1.7f, -0.3f};
    point.intensity = 5.0f;
    scene.lights.push_back(point);
    const GpuScene gpuScene(scene);
    const int r = 32;
    ShadowMapStage stage(ShadowMapOptions{.resolution = r});
    GpuTimer timer;
    stage.run(scene, gpuScene, &timer);
    ASSERT_EQ(stage.cubeMapCount(), 1);
    EXPECT_EQ(stage.planarMapCount(), 0);
    const GpuLight& g = stage.lights()[0];
    EXPECT_EQ(g.cubeShadow, 0);
    EXPECT_EQ(g.planarShadowLayer, -1);
    const double far = 1.0 / g.shadowTexel.z;
    // Far reaches the room's farthest corner from the light.
    EXPECT_GT(far, glm::length(glm::vec3(-2, 0, 2) - point.position));
    EXPECT_NEAR(g.shadowTexel.y, 2.0 / r, 1e-7);

    const std::vector<float> depths =
        stage.cubeMap(0).downloadValues<float>(GL_DEPTH_COMPONENT, GL_FLOAT);
    ASSERT_EQ(depths.size(), static_cast<std::size_t>(6 * r * r));
    for (int face = 0; face < 6; ++face) {
        const std::vector<float> faceDepths(depths.begin() + face * r * r,
                                            depths.begin() + (face + 1) * r * r);
        expectDepthsMatchRayCast(
            scene, faceDepths, r,
            [&](int x, int y, double dx, double dy) {
                const double sc = 2.0 * (x + 0.5 + dx) / r - 1.0;
                const double tc = 2.0 * (y + 0.5 + dy) / r - 1.0;
                const glm::dvec3 d = glm::normalize(cubeDirection(face, sc, tc));
                return Ray{glm::dvec3(point.position), d, 1.0 / far};
            },
            "cube face " + std::to_string(face));
    }
    timer.collect(true);
    EXPECT_EQ(timer.results().at(0).stage, "shadow_maps");
}

/// Texel (x + 0.5 + dx, y + 0.5 + dy) of a planar map as the segment from its near to its far
/// plane in world space.
std::pair<glm::dvec3, glm::dvec3> unprojectTexel(const glm::mat4& viewProj, int r, int x, int y,
                                                 double dx, double dy) {
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(viewProj));
    const double nx = 2.0 * (x + 0.5 + dx) / r - 1.0;
    const double ny = 2.0 * (y + 0.5 + dy) / r - 1.0;
    const glm::dvec4 a = inverse * glm::dvec4(nx, ny, -1.0, 1.0);
    const glm::dvec4 b = inverse * glm::dvec4(nx, ny, 1.0, 1.0);
    return {glm::dvec3(a) / a.w, glm::dvec3(b) / b.w};
}

TEST(ShadowMap, SpotAndDirectionalMapsHoldLinearDepth) {
    Scene scene = roomScene();
    Light spot;
    spot.name = "spot";
    spot.type = LightType::Spot;
    spot.position = {0.5f, 2.5f, 0.2f};
    spot.direction = glm::normalize(glm::vec3(0.2f, -1.0f, 0.1f));
    spot.outerConeAngle = 0.6f;
    spot.innerConeAngle = 0.4f;
    spot.intensity = 3.0f;
    Light sun;
    sun.name = "sun";
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.45f));
    sun.intensity = 2.0f;
    Light off;
    off.name = "off";
    off.intensity = 0.0f;
    scene.lights = {spot, off, sun};
    const GpuScene gpuScene(scene);
    const int r = 32;
    ShadowMapStage stage(ShadowMapOptions{.resolution = r});
    stage.run(scene, gpuScene);
    ASSERT_EQ(stage.planarMapCount(), 2);
    EXPECT_EQ(stage.cubeMapCount(), 0);
    const auto& lights = stage.lights();
    ASSERT_EQ(lights.size(), 3u);
    EXPECT_EQ(lights[0].planarShadowLayer, 0);
    EXPECT_EQ(lights[2].planarShadowLayer, 1);
    // The light with zero intensity gets no map.
    EXPECT_EQ(lights[1].planarShadowLayer, -1);
    EXPECT_EQ(lights[1].cubeShadow, -1);
    EXPECT_EQ(stage.report().at("lights").at(1).at("map"), "none");
    EXPECT_EQ(stage.report().at("lights").at(2).at("map"), "planar");

    const std::vector<float> depths =
        stage.planarMaps().downloadValues<float>(GL_DEPTH_COMPONENT, GL_FLOAT);
    ASSERT_EQ(depths.size(), static_cast<std::size_t>(2 * r * r));
    const std::vector<float> spotDepths(depths.begin(), depths.begin() + r * r);
    const std::vector<float> sunDepths(depths.begin() + r * r, depths.end());

    // Spot: distance from the light / far.
    const double spotFar = 1.0 / lights[0].shadowTexel.z;
    EXPECT_NEAR(lights[0].shadowTexel.y, 2.0 * std::tan(0.6) / r, 1e-6);
    expectDepthsMatchRayCast(
        scene, spotDepths, r,
        [&](int x, int y, double dx, double dy) {
            const auto [a, b] = unprojectTexel(lights[0].shadowViewProj, r, x, y, dx, dy);
            return Ray{glm::dvec3(spot.position), glm::normalize(b - a), 1.0 / spotFar};
        },
        "spot map");
    // Directional: the orthographic depth, the fraction of the way from near to far plane.
    expectDepthsMatchRayCast(
        scene, sunDepths, r,
        [&](int x, int y, double dx, double dy) {
            const auto [a, b] = unprojectTexel(lights[2].shadowViewProj, r, x, y, dx, dy);
            return Ray{a, b - a, 1.0};
        },
        "directional map");
    // The orthographic box holds the whole room: its depth range covers the bounding sphere.
    EXPECT_GE(1.0 / lights[2].shadowTexel.z, glm::length(glm::vec3(4, 3, 4)));
}

TEST(ShadowMap, WideSpotsGetACubeMap) {
    Scene scene = roomScene();
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0, 2, 0};
    spot.outerConeAngle = 1.3f;  // 2 * 74.5 deg: too wide for one perspective map
    scene.lights = {spot};
    const GpuScene gpuScene(scene);
    ShadowMapStage stage(ShadowMapOptions{.resolution = 8});
    stage.run(scene, gpuScene);
    EXPECT_EQ(stage.lights()[0].cubeShadow, 0);
    EXPECT_EQ(stage.cubeMapCount(), 1);
}

TEST(ShadowMap, AlphaMaskedSurfacesBelowTheCutoffCastNoShadow) {
    Material leaf;
    leaf.alphaMode = AlphaMode::Mask;
    leaf.baseColorFactor = {1, 1, 1, 0.2f};
    leaf.alphaCutoff = 0.5f;
    Light point;
    point.position = {-1.5f, 2.5f, 1.5f};
    const int r = 8;
    // Straight down (the -y face's centre texel, direction (0.125, -1, -0.125)): the floor at
    // 2.5 m below the light, or the leaf 0.5 m below it when the leaf counts.
    const double slant = std::sqrt(1.0 + 2.0 * 0.125 * 0.125);
    for (const float alpha : {0.2f, 0.8f}) {
        Scene scene = roomScene();
        leaf.baseColorFactor.a = alpha;
        scene.materials.push_back(leaf);
        scene.meshes.push_back(quad({-1.8f, 2, 1.2f}, {0.6f, 0, 0}, {0, 0, 0.6f}, 1));
        scene.lights = {point};
        const GpuScene gpuScene(scene);
        ShadowMapStage stage(ShadowMapOptions{.resolution = r});
        stage.run(scene, gpuScene);
        const auto depths = stage.cubeMap(0).downloadValues<float>(GL_DEPTH_COMPONENT, GL_FLOAT);
        const double far = 1.0 / stage.lights()[0].shadowTexel.z;
        const float centre = depths[static_cast<std::size_t>(3 * r * r + (r / 2) * r + r / 2)];
        EXPECT_NEAR(centre * far, (alpha < leaf.alphaCutoff ? 2.5 : 0.5) * slant, 1e-3)
            << "alpha " << alpha;
    }
}

// A scene without alpha-masked materials is drawn by the variant that reads no material: its
// maps equal, texel for texel, those the material-reading variant draws for the same surfaces
// (a masked leaf above its cutoff), and a material edited to masked switches the variant.
TEST(ShadowMap, TheVariantThatReadsNoMaterialDrawsTheSameMapsAndAnEditedMaskCuts) {
    Material leaf;
    leaf.baseColorFactor = {1, 1, 1, 0.8f};
    leaf.alphaCutoff = 0.5f;
    Light point;
    point.position = {-1.5f, 2.5f, 1.5f};
    const int r = 16;
    std::vector<float> maps[2];
    for (const AlphaMode mode : {AlphaMode::Mask, AlphaMode::Opaque}) {
        Scene scene = roomScene();
        leaf.alphaMode = mode;
        scene.materials.push_back(leaf);
        scene.meshes.push_back(quad({-1.8f, 2, 1.2f}, {0.6f, 0, 0}, {0, 0, 0.6f}, 1));
        scene.lights = {point};
        GpuScene gpuScene(scene);
        EXPECT_EQ(gpuScene.hasAlphaMaskedMaterial(), mode == AlphaMode::Mask);
        ShadowMapStage stage(ShadowMapOptions{.resolution = r});
        stage.run(scene, gpuScene);
        maps[mode == AlphaMode::Mask ? 0 : 1] =
            stage.cubeMap(0).downloadValues<float>(GL_DEPTH_COMPONENT, GL_FLOAT);
        if (mode != AlphaMode::Opaque)
            continue;
        // The leaf edited to masked below its cutoff: the -y face's centre sees the floor.
        scene.materials[1].alphaMode = AlphaMode::Mask;
        scene.materials[1].baseColorFactor.a = 0.2f;
        gpuScene.updateMaterials(scene);
        EXPECT_TRUE(gpuScene.hasAlphaMaskedMaterial());
        stage.run(scene, gpuScene);
        const auto cut = stage.cubeMap(0).downloadValues<float>(GL_DEPTH_COMPONENT, GL_FLOAT);
        const double far = 1.0 / stage.lights()[0].shadowTexel.z;
        const std::size_t centre = 3 * r * r + (r / 2) * r + r / 2;
        const double slant = std::sqrt(1.0 + 2.0 / (r * r));  // direction (1/r, -1, -1/r)
        EXPECT_NEAR(maps[1][centre] * far, 0.5 * slant, 1e-3);
        EXPECT_NEAR(cut[centre] * far, 2.5 * slant, 1e-3);
    }
    ASSERT_EQ(maps[0].size(), std::size_t{6 * r * r});
    ASSERT_EQ(maps[1].size(), maps[0].size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < maps[0].size(); ++i)
        differing += maps[0][i] != maps[1][i] ? 1 : 0;
    EXPECT_EQ(differing, 0u) << "of " << maps[0].size() << " texels";
}

TEST(ShadowMap, RestoresTheRasterStateItChanges) {
    Scene scene = roomScene();
    Light point;
    point.position = {0, 1, 0};
    scene.lights = {point};
    const GpuScene gpuScene(scene);
    ShadowMapStage stage(ShadowMapOptions{.resolution = 8});
    glViewport(1, 2, 30, 40);
    glEnable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    stage.run(scene, gpuScene);
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(viewport[2], 30);
    EXPECT_EQ(viewport[3], 40);
    EXPECT_TRUE(glIsEnabled(GL_CULL_FACE));
    EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
    glDisable(GL_CULL_FACE);
    GLint framebuffer = -1;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    EXPECT_EQ(framebuffer, 0);
}

TEST(ShadowMap, RejectsMorePointLightsThanCubeMapSlots) {
    Scene scene = roomScene();
    for (int i = 0; i <= SVOGI_MAX_CUBE_SHADOW_MAPS; ++i) {
        Light point;
        point.position = {0.1f * static_cast<float>(i), 1, 0};
        scene.lights.push_back(point);
    }
    const GpuScene gpuScene(scene);
    ShadowMapStage stage(ShadowMapOptions{.resolution = 4});
    EXPECT_THROW(stage.run(scene, gpuScene), Error);
    EXPECT_THROW(ShadowMapStage(ShadowMapOptions{.resolution = 0}), Error);
}

TEST(ShadowMap, GpuLightsCarryTheSceneLights) {
    Light spot;
    spot.type = LightType::Spot;
    spot.color = {1.0f, 0.5f, 0.25f};
    spot.intensity = 4.0f;
    spot.position = {1, 2, 3};
    spot.direction = {0, 0, -2};  // normalised on the way
    spot.range = 7.0f;
    spot.radius = 0.1f;
    spot.innerConeAngle = 0.2f;
    spot.outerConeAngle = 0.5f;
    const std::vector<GpuLight> g = toGpuLights(std::span<const Light>(&spot, 1));
    ASSERT_EQ(g.size(), 1u);
    EXPECT_EQ(g[0].lightType, SVOGI_LIGHT_SPOT);
    EXPECT_EQ(glm::vec3(g[0].positionRadius), spot.position);
    EXPECT_FLOAT_EQ(g[0].positionRadius.w, 0.1f);
    EXPECT_EQ(g[0].directionRange, glm::vec4(0, 0, -1, 7));
    EXPECT_EQ(g[0].radiantIntensity, glm::vec4(4, 2, 1, 0));
    EXPECT_FLOAT_EQ(g[0].cone.x, std::cos(0.2f));
    EXPECT_FLOAT_EQ(g[0].cone.y, std::cos(0.5f));
    EXPECT_EQ(g[0].cubeShadow, -1);
    EXPECT_EQ(g[0].planarShadowLayer, -1);
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::vec3(0.0f);
    EXPECT_THROW(toGpuLights(std::span<const Light>(&sun, 1)), Error);
    EXPECT_EQ(ShadowMapOptions{}.toJson().at("resolution"), 1024);
}

}  // namespace
}  // namespace svogi
