// Shadow-map visibility of the camera view on curved receivers (shaders/include/soft_shadow.glsl,
// docs/cone_model.md "Direct light") against the analytic visibility: no lit pixel is shadowed
// outside a band at the terminator, under a point light (acne) and under a sphere light (the
// receiver's own bumps counted as blockers, which left dark patches on the bunny's back).
#include "core/scene/scene.hpp"
#include "gl_test_environment.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "surface_pixels.hpp"
#include "test_geometry.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

using namespace svogi;
using test::SurfacePixel;
using test::surfacePixels;

namespace {

constexpr float kPi = glm::pi<float>();

Scene emptyScene(const char* name) {
    Scene s;
    s.name = name;
    s.materials.push_back({.name = "white", .baseColorFactor = {0.8f, 0.8f, 0.8f, 1.0f}});
    return s;
}

// A UV sphere of the given radius and centre, smooth (analytic) normals.
void addSphere(Scene& s, glm::vec3 centre, float radius, int slices, int stacks) {
    Mesh m;
    m.name = "sphere";
    for (int j = 0; j <= stacks; ++j) {
        const float theta = kPi * static_cast<float>(j) / static_cast<float>(stacks);
        for (int i = 0; i <= slices; ++i) {
            const float phi = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(slices);
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                              std::sin(theta) * std::sin(phi));
            m.positions.push_back(centre + radius * n);
            m.normals.push_back(n);
        }
    }
    const auto at = [&](int i, int j) { return static_cast<uint32_t>(j * (slices + 1) + i); };
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i)
            m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                               at(i + 1, j + 1), at(i, j + 1)});
    s.meshes.push_back(m);
}

// A floor y = a sin(k x) over [-0.5, 0.5]^2, smooth (analytic) normals.
void addWavyFloor(Scene& s, float amplitude, float wavelength, int columns) {
    Mesh m;
    m.name = "wavy_floor";
    const float k = 2.0f * kPi / wavelength;
    for (int i = 0; i <= columns; ++i) {
        const float x = -0.5f + static_cast<float>(i) / static_cast<float>(columns);
        const float y = amplitude * std::sin(k * x);
        const glm::vec3 n = glm::normalize(glm::vec3(-amplitude * k * std::cos(k * x), 1.0f, 0.0f));
        for (const float z : {-0.5f, 0.5f}) {
            m.positions.emplace_back(x, y, z);
            m.normals.push_back(n);
        }
    }
    for (uint32_t i = 0; i < static_cast<uint32_t>(columns); ++i) {
        const uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
        m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
    s.meshes.push_back(m);
}

RenderOptions options(DirectShadows shadows, int shadowResolution) {
    RenderOptions o;
    o.resolution = 32;  // the shadow maps decide; the voxels are not read in mode direct
    o.width = o.height = 96;
    o.shadow.resolution = shadowResolution;
    o.cone.mode = ConeTraceMode::Direct;
    o.cone.directShadows = shadows;
    return o;
}

// Per surface pixel: the shadow maps' visibility (direct light with them over without any
// shadow), where the unshadowed light is not ~0.
struct Visible {
    glm::vec3 position, normal;
    float visibility;
};

std::vector<Visible> visibility(const Scene& scene, int shadowResolution = 256) {
    RenderPipeline shadowed(scene, options(DirectShadows::ShadowMaps, shadowResolution));
    shadowed.renderFrame();
    RenderPipeline unshadowed(scene, options(DirectShadows::None, shadowResolution));
    unshadowed.renderFrame();
    const std::vector<SurfacePixel> a = surfacePixels(shadowed), b = surfacePixels(unshadowed);
    EXPECT_EQ(a.size(), b.size());
    std::vector<Visible> out;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
        if (b[i].radiance.x > 1e-6f)
            out.push_back({a[i].position, a[i].normal, a[i].radiance.x / b[i].radiance.x});
    return out;
}

}  // namespace

// A sphere of radius 0.3 m on a floor under a point light: a pixel the analytic visibility
// lights (the sphere's own normal towards the light, the floor outside the sphere's shadow),
// more than two shadow-map texels from the terminator or the shadow's edge, is lit. Measured
// on llvmpipe: 0 of about 5,000 such pixels shadowed. Bound: 1% (issue 26's target).
TEST(CurvedReceiverShadow, ASphereUnderAPointLightHasNoAcne) {
    const glm::vec3 centre(0.0f, 0.3f, 0.0f), light(0.6f, 1.2f, 0.4f);
    const float radius = 0.3f;
    Scene s = emptyScene("sphere_point_light");
    addSphere(s, centre, radius, 64, 32);
    // The floor: two triangles.
    Mesh floor;
    floor.name = "floor";
    floor.positions = {
        {-1.0f, 0.0f, -1.0f}, {1.0f, 0.0f, -1.0f}, {1.0f, 0.0f, 1.0f}, {-1.0f, 0.0f, 1.0f}};
    floor.normals.assign(4, glm::vec3(0.0f, 1.0f, 0.0f));
    floor.indices = {0, 2, 1, 0, 3, 2};
    s.meshes.push_back(floor);
    s.lights.push_back(
        {.name = "point", .type = LightType::Point, .intensity = 1.0f, .position = light});
    s.cameras.push_back({.name = "view",
                         .position = {0.0f, 1.1f, 1.6f},
                         .target = {0.0f, 0.2f, 0.0f},
                         .yfov = glm::radians(50.0f)});
    // One cube-map texel seen from the light, at the farthest receiver (~1.5 m): ~9 mm.
    const float texel = 1.5f * (0.5f * kPi) / 256.0f;
    std::size_t lit = 0, shadowed = 0;
    for (const Visible& v : visibility(s)) {
        const glm::vec3 l = glm::normalize(light - v.position);
        const bool onSphere = glm::distance(v.position, centre) < radius + 0.01f;
        bool clearlyLit;
        if (onSphere) {
            const glm::vec3 n = glm::normalize(v.position - centre);
            // Two texels from the terminator along the surface: dot(n, l) > 2 texel / radius.
            clearlyLit = glm::dot(n, l) > 2.0f * texel / radius;
        } else {
            // The floor: the light's ray passes the sphere by more than two texels.
            const glm::vec3 d = light - v.position;
            const float t =
                glm::clamp(glm::dot(centre - v.position, d) / glm::dot(d, d), 0.0f, 1.0f);
            const float miss = glm::distance(v.position + t * d, centre) - radius;
            clearlyLit = miss > 2.0f * texel;
        }
        if (!clearlyLit)
            continue;
        ++lit;
        if (v.visibility < 0.5f)
            ++shadowed;
    }
    std::printf("point light: %zu of %zu clearly lit pixels shadowed\n", shadowed, lit);
    ASSERT_GT(lit, 3000u);
    RecordProperty("shadowed_lit_pixels", std::to_string(shadowed));
    EXPECT_LE(static_cast<double>(shadowed), 0.01 * static_cast<double>(lit));
}

// A wavy floor (y = a sin(2 pi x / 20 cm), a = 3.3 cm: slopes up to 46 degrees, troughs of
// 4.6 cm curvature radius) in the penumbra of a straight edge: a black slab over x < 0 at
// height 0.4 m, and a sphere light of radius 0.25 m at (0, 1, 0). A floor point (x, h) sees the
// light points with x_L > -0.6 x / (0.4 - h) (the ray through the edge), so its visibility is
// the fraction of the light's disc beyond a chord at u = -0.6 x / ((0.4 - h) R),
// (acos(u) - u sqrt(1 - u^2)) / pi, as on the flat floor of
// RenderPipeline.ShadowMapSoftShadowIsTheVisibleFractionOfTheLight. Within |x| < 0.3 every point
// sees the light 27 degrees or more above its tangent plane and above the crests, so nothing else
// hides it. The receiver's bumps must not count as blockers: when they did, they pulled the mean
// blocker distance towards the receiver and the penumbra became too hard (the bunny's back).
// Measured on llvmpipe (1024^2 map): mean error 0.074 and worst 0.28 before (the crests darkened
// the troughs across the filter's disc, which is as wide as the penumbra), 0.031 and 0.11 now.
// Bounds: 0.045 and 0.15 (the flat floor's are 0.02 and 0.13: what remains is the tangent plane,
// which the filter's taps lie on, leaving a surface this curved).
TEST(CurvedReceiverShadow, AWavyFloorInAPenumbraSeesTheVisibleFractionOfTheLight) {
    const float radius = 0.25f;
    Scene s = emptyScene("wavy_floor_penumbra");
    s.materials.push_back({.name = "black", .baseColorFactor = {0.0f, 0.0f, 0.0f, 1.0f}});
    const float amplitude = 0.2f / 6.0f, wavelength = 0.2f;
    addWavyFloor(s, amplitude, wavelength, 240);
    test::addBox(s, {-1.0f, 0.4f, -0.5f}, {0.0f, 0.45f, 0.5f}, 1);
    s.lights.push_back({.name = "sphere",
                        .type = LightType::Point,
                        .intensity = 1.0f,
                        .position = {0.0f, 1.0f, 0.0f},
                        .radius = radius});
    s.cameras.push_back({.name = "side",
                         .position = {1.2f, 1.3f, 0.0f},
                         .target = {0.0f, 0.0f, 0.0f},
                         .yfov = glm::radians(50.0f)});
    double sumError = 0.0;
    float worst = 0.0f;
    std::size_t counted = 0;
    for (const Visible& v : visibility(s, 1024)) {
        const glm::vec3 p = v.position;
        if (p.y > 0.1f || std::abs(p.x) > 0.3f || std::abs(p.z) > 0.2f)
            continue;
        const float u = std::clamp(-0.6f * p.x / ((0.4f - p.y) * radius), -1.0f, 1.0f);
        const float want = (std::acos(u) - u * std::sqrt(1.0f - u * u)) / kPi;
        const float error = std::abs(v.visibility - want);
        sumError += error;
        worst = std::max(worst, error);
        ++counted;
    }
    ASSERT_GT(counted, 300u);
    const double mean = sumError / static_cast<double>(counted);
    std::printf("wavy floor penumbra: mean error %.4f, worst %.3f over %zu pixels\n", mean, worst,
                counted);
    RecordProperty("mean_error", std::to_string(mean));
    RecordProperty("worst_error", std::to_string(worst));
    EXPECT_LT(mean, 0.045);
    EXPECT_LT(worst, 0.15f);
}
