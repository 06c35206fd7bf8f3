// Light injection: the radiance of every voxel against the Lambert law computed on the CPU from
// the glTF light formulas (point, spot, directional, range), shadows from blockers that are in
// the shadow maps, emission passing through, and a light that moves without re-voxelization.
//
// Tolerance: relative 2^-9 (~2e-3) + absolute 1e-5 per channel. The expected value is computed in
// double at the voxel centre (where the shader takes irradiance); the shader computes the same
// formula in fp32 (~1e-6) and stores fp16: round-to-nearest errs by up to 2^-11 relative, and
// Mesa 22's llvmpipe, which truncates, by up to 2^-10 (observed: 9.5e-4), so 2^-9 leaves a
// factor of two over the worst storage error while any real error in the formula (a missing
// cos, pi, a wrong distance) is far larger.
#include "gpu/dense/inject_light.hpp"
#include "core/error.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/scene/shadow_map.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace svogi {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kN = 32;
constexpr double kVoxel = 0.25;
constexpr float kPlaneY = 0.2f;  // inside voxel layer j = 16, [0, 0.25): centres 0.075 below it
constexpr int kPlaneLayer = 16;
constexpr std::uint8_t kAlbedoByte = 204;  // 0.8 exactly
constexpr double kRelTolerance = 1.0 / 512.0;
constexpr double kAbsTolerance = 1e-5;
constexpr std::size_t kBudget = std::size_t(1) << 30;

Mesh quad(const glm::vec3& corner, const glm::vec3& u, const glm::vec3& v) {
    Mesh m;
    m.name = "quad";
    m.positions = {corner, corner + u, corner + u + v, corner + v};
    m.normals.assign(4, glm::normalize(glm::cross(u, v)));
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

/// A square [-half, half]^2 in x and z at height y: in the scene, so that it is in the shadow
/// maps, and known to the CPU reference, which decides which voxels it shadows.
struct Blocker {
    float y = 1.1f;
    float half = 0.5f;
    glm::vec2 centre{0.0f};
};

/// What a voxel holds, as stored (albedo and opacity are RGBA8).
struct VoxelData {
    glm::ivec3 voxel;
    glm::dvec3 albedo;
    double opacity;
    glm::dvec3 normal;
    glm::dvec3 emission{0.0};
};

/// A test scene (a plane at y = kPlaneY over the whole grid, plus blockers) and the static voxel
/// attributes uploaded straight into a DenseVolume, standing in for the voxelizer.
struct Fixture {
    VoxelGridMap grid{glm::dvec3(-4.0), kVoxel, kN};
    Scene scene;
    std::vector<Blocker> blockers;
    std::vector<VoxelData> voxels;
    std::vector<std::uint8_t> albedoTexels = std::vector<std::uint8_t>(kN * kN * kN * 4, 0);
    std::vector<glm::vec4> normalTexels = std::vector<glm::vec4>(kN * kN * kN, glm::vec4(0.0f));
    std::vector<glm::vec4> emissionTexels = std::vector<glm::vec4>(kN * kN * kN, glm::vec4(0.0f));

    explicit Fixture(std::vector<Blocker> blockerList = {}) : blockers(std::move(blockerList)) {
        scene.name = "inject test";
        scene.materials.push_back(Material{});
        scene.meshes.push_back(quad({-4, kPlaneY, -4}, {0, 0, 8}, {8, 0, 0}));  // normal +y
        // The plane's voxels: albedo 0.8, normal +y; opaque, but a stripe half transparent so
        // that premultiplication shows.
        for (int k = 0; k < kN; ++k)
            for (int i = 0; i < kN; ++i)
                setVoxel({i, kPlaneLayer, k}, kAlbedoByte, k < 3 ? 128 : 255, {0, 1, 0});
        for (const Blocker& b : blockers) {
            scene.meshes.push_back(quad({b.centre.x - b.half, b.y, b.centre.y - b.half},
                                        {0, 0, 2 * b.half}, {2 * b.half, 0, 0}));
            // The blocker's top voxels (its surface lies in their lower part), lit from above.
            for (int k = 0; k < kN; ++k)
                for (int i = 0; i < kN; ++i) {
                    const glm::dvec3 c = grid.voxelCenter({i, 0, k});
                    if (std::fabs(c.x - b.centre.x) < b.half &&
                        std::fabs(c.z - b.centre.y) < b.half)
                        setVoxel(grid.voxelOf({c.x, b.y, c.z}), kAlbedoByte, 255, {0, 1, 0});
                }
        }
    }

    void setVoxel(glm::ivec3 v, std::uint8_t albedo, std::uint8_t opacity, glm::vec3 normal,
                  glm::vec3 emission = glm::vec3(0.0f)) {
        const std::size_t index = grid.linearIndex(v);
        for (int c = 0; c < 3; ++c)
            albedoTexels[index * 4 + static_cast<std::size_t>(c)] = albedo;
        albedoTexels[index * 4 + 3] = opacity;
        normalTexels[index] = glm::vec4(normal, 1.0f);
        emissionTexels[index] = glm::vec4(emission, 0.0f);
        voxels.erase(std::remove_if(voxels.begin(), voxels.end(),
                                    [&](const VoxelData& d) { return d.voxel == v; }),
                     voxels.end());
        voxels.push_back({v, glm::dvec3(albedo / 255.0), opacity / 255.0,
                          glm::normalize(glm::dvec3(normal)), glm::dvec3(emission)});
    }

    DenseVolume makeVolume(bool withEmission) const {
        DenseVolume volume = DenseVolume::allocate(grid, withEmission, kBudget);
        volume.albedo.uploadValues(std::span<const std::uint8_t>(albedoTexels), GL_RGBA,
                                   GL_UNSIGNED_BYTE);
        volume.normal.uploadValues(std::span<const glm::vec4>(normalTexels), GL_RGBA, GL_FLOAT);
        if (withEmission)
            volume.emission.uploadValues(std::span<const glm::vec4>(emissionTexels), GL_RGBA,
                                         GL_FLOAT);
        return volume;
    }
};

/// CPU reference of the irradiance (W/m^2) a light delivers at p on a surface facing it, from
/// the glTF KHR_lights_punctual formulas; toLight: unit vector to the light.
glm::dvec3 irradiance(const Light& light, const glm::dvec3& p, glm::dvec3& toLight) {
    const glm::dvec3 radiant = glm::dvec3(light.color) * double(light.intensity);
    if (light.type == LightType::Directional) {
        toLight = -glm::normalize(glm::dvec3(light.direction));
        return radiant;
    }
    const glm::dvec3 v = glm::dvec3(light.position) - p;
    const double d = glm::length(v);
    toLight = v / d;
    glm::dvec3 e = radiant / (d * d);
    if (light.range > 0.0f) {
        const double w = std::clamp(1.0 - std::pow(d / light.range, 4.0), 0.0, 1.0);
        e *= w * w;
    }
    if (light.type == LightType::Spot) {
        const double cd = glm::dot(glm::normalize(glm::dvec3(light.direction)), -toLight);
        const double ci = std::cos(double(light.innerConeAngle));
        const double co = std::cos(double(light.outerConeAngle));
        const double t = std::clamp((cd - co) / std::max(0.001, ci - co), 0.0, 1.0);
        e *= t * t;
    }
    return e;
}

enum class Visibility { Lit, Shadowed, Unsure };

/// Whether the way from x to the light crosses a blocker: clearly (by more than `margin` metres
/// inside its edge), clearly not (more than `margin` outside), or too close to its edge to say.
Visibility visibilityFrom(const Light& light, const glm::dvec3& x,
                          const std::vector<Blocker>& blockers, double margin) {
    Visibility result = Visibility::Lit;
    for (const Blocker& b : blockers) {
        glm::dvec3 toLight;
        irradiance(light, x, toLight);
        if (toLight.y <= 0.0 || x.y >= b.y)
            continue;
        const double s = (b.y - x.y) / toLight.y;  // distance along the ray to the blocker's plane
        if (light.type != LightType::Directional &&
            s >= glm::length(glm::dvec3(light.position) - x))
            continue;  // the light is below the blocker
        const glm::dvec3 c = x + s * toLight;
        const double inside =
            std::max(std::fabs(c.x - b.centre.x), std::fabs(c.z - b.centre.y)) - b.half;
        if (inside < -margin)
            return Visibility::Shadowed;
        if (inside < margin)
            result = Visibility::Unsure;
    }
    return result;
}

/// A voxel's visibility as the shader decides it: the shadow map is read at the lookup point
/// q = p + n * h (InjectLightOptions::normalOffsetVoxels = 1), not at the centre p, which at
/// grazing light moves the shadow by up to a voxel. Voxels where p and q disagree, or either is
/// within `margin` of the blocker's edge (PCF, biases), are left out.
Visibility visibility(const Light& light, const glm::dvec3& p, const glm::dvec3& n,
                      const std::vector<Blocker>& blockers, double margin = 0.08) {
    const Visibility atCentre = visibilityFrom(light, p, blockers, margin);
    const Visibility atLookup = visibilityFrom(light, p + n * kVoxel, blockers, margin);
    return atCentre == atLookup ? atCentre : Visibility::Unsure;
}

/// Expected premultiplied radiance of a voxel, or nullopt when a light's visibility is unsure.
std::optional<glm::dvec4> expectedRadiance(const VoxelGridMap& grid, const VoxelData& v,
                                           const std::vector<Light>& lights,
                                           const std::vector<Blocker>& blockers) {
    const glm::dvec3 p = grid.voxelCenter(v.voxel);
    glm::dvec3 e(0.0);
    for (const Light& light : lights) {
        glm::dvec3 toLight;
        const glm::dvec3 incident = irradiance(light, p, toLight);
        const double cosTheta = glm::dot(v.normal, toLight);
        if (cosTheta <= 0.0)
            continue;
        const Visibility vis = visibility(light, p, v.normal, blockers);
        if (vis == Visibility::Unsure)
            return std::nullopt;
        if (vis == Visibility::Lit)
            e += incident * cosTheta;
    }
    const glm::dvec3 radiance = v.emission + v.albedo / kPi * e;
    return glm::dvec4(radiance * v.opacity, v.opacity);
}

struct CheckCounts {
    int checked = 0;
    int lit = 0;   ///< Voxels with direct light > 0.
    int zero = 0;  ///< Occupied voxels with no light at all.
    int skipped = 0;
};

/// Compares every occupied voxel with the CPU reference, and every empty voxel with 0.
CheckCounts expectRadianceMatches(const Fixture& f, const DenseVolume& volume,
                                  const std::vector<Light>& lights, const std::string& what) {
    const std::vector<glm::vec4> radiance =
        volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);
    CheckCounts counts;
    std::vector<bool> occupied(radiance.size(), false);
    int failures = 0;
    for (const VoxelData& v : f.voxels) {
        const std::size_t index = f.grid.linearIndex(v.voxel);
        occupied[index] = true;
        const std::optional<glm::dvec4> expected = expectedRadiance(f.grid, v, lights, f.blockers);
        if (!expected) {
            ++counts.skipped;
            continue;
        }
        ++counts.checked;
        const bool anyLight = glm::length(glm::dvec3(*expected)) > 0.0;
        (anyLight ? counts.lit : counts.zero)++;
        for (int c = 0; c < 4; ++c) {
            const double want = (*expected)[c];
            const double got = radiance[index][c];
            if (std::fabs(got - want) > kRelTolerance * std::fabs(want) + kAbsTolerance &&
                failures++ < 8)
                ADD_FAILURE() << what << ": voxel (" << v.voxel.x << ", " << v.voxel.y << ", "
                              << v.voxel.z << ") channel " << c << ": " << got << ", expected "
                              << want;
        }
    }
    for (std::size_t i = 0; i < radiance.size(); ++i)
        if (!occupied[i] && radiance[i] != glm::vec4(0.0f) && failures++ < 8)
            ADD_FAILURE() << what << ": empty voxel " << i << " has radiance";
    EXPECT_EQ(failures, 0) << what;
    return counts;
}

Light pointLight(glm::vec3 position, float intensity, glm::vec3 colour = glm::vec3(1.0f)) {
    Light l;
    l.name = "point";
    l.type = LightType::Point;
    l.position = position;
    l.intensity = intensity;
    l.color = colour;
    return l;
}

/// Shadow maps and injection, as the pipeline runs them.
struct Pipeline {
    ShadowMapStage shadows{ShadowMapOptions{.resolution = 256}};
    InjectLightStage inject;
    void run(const Scene& scene, const GpuScene& gpuScene, DenseVolume& volume,
             GpuTimer* timer = nullptr) {
        shadows.run(scene, gpuScene, timer);
        inject.run(volume, shadows, timer);
    }
};

TEST(InjectLight, DiffusePlaneUnderAPointLightMatchesLambert) {
    Fixture f;
    // Voxels whose normal faces away from the light get nothing (not in the scene: no shadow).
    for (int i = 0; i < kN; ++i)
        f.setVoxel({i, 8, 16}, kAlbedoByte, 255, {0, -1, 0});
    f.scene.lights = {pointLight({0.3f, 2.0f, -0.2f}, 10.0f, {1.0f, 0.5f, 0.25f})};
    const GpuScene gpuScene(f.scene);
    DenseVolume volume = f.makeVolume(false);
    Pipeline pipeline;
    pipeline.run(f.scene, gpuScene, volume);
    const CheckCounts counts = expectRadianceMatches(f, volume, f.scene.lights, "point light");
    EXPECT_EQ(counts.skipped, 0);
    EXPECT_EQ(counts.lit, kN * kN);  // the whole plane, none of it shadowed by itself
    EXPECT_EQ(counts.zero, kN);      // the row facing away

    // The lookup point really matters: without the normal offset and bias, the voxel centres,
    // 0.075 m below the surface they stand for, are shadowed by it.
    InjectLightStage noBias(InjectLightOptions{
        .normalOffsetVoxels = 0.0f, .constantBiasTexels = 0.0f, .slopeBiasTexels = 0.0f});
    noBias.run(volume, pipeline.shadows);
    const auto dark = volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);
    EXPECT_EQ(dark[f.grid.linearIndex({16, kPlaneLayer, 16})], glm::vec4(0, 0, 0, 1));
}

TEST(InjectLight, ABlockerBetweenLightAndPlaneCastsAShadow) {
    Fixture f({Blocker{.y = 1.1f, .half = 0.5f}});
    f.scene.lights = {pointLight({0.0f, 2.0f, 0.0f}, 10.0f)};
    const GpuScene gpuScene(f.scene);
    DenseVolume volume = f.makeVolume(false);
    Pipeline pipeline;
    pipeline.run(f.scene, gpuScene, volume);
    const CheckCounts counts = expectRadianceMatches(f, volume, f.scene.lights, "blocker");
    // The umbra on the plane is about [-1, 1]^2 (the blocker scaled by 1.8 from the light):
    // 7 x 7 voxels are clearly inside it, and the blocker's own 4 x 4 top voxels are lit.
    EXPECT_GE(counts.zero, 36);
    EXPECT_EQ(counts.lit + counts.zero + counts.skipped, kN * kN + 16);
    EXPECT_LT(counts.skipped, 100);
    const auto radiance = volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);
    EXPECT_EQ(radiance[f.grid.linearIndex({16, kPlaneLayer, 16})], glm::vec4(0, 0, 0, 1));
    EXPECT_GT(radiance[f.grid.linearIndex({16, 20, 16})].r, 0.1f);  // the blocker's top
}

TEST(InjectLight, DirectionalLightGivesUniformIrradianceAndOffsetShadow) {
    // The blocker's shadow falls 0.9 m * (0.3, 0.2) away from below it.
    Fixture f({Blocker{.y = 1.1f, .half = 0.75f}});
    Light sun;
    sun.name = "sun";
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
    sun.intensity = 3.0f;
    f.scene.lights = {sun};
    const GpuScene gpuScene(f.scene);
    DenseVolume volume = f.makeVolume(false);
    Pipeline pipeline;
    pipeline.run(f.scene, gpuScene, volume);
    const CheckCounts counts = expectRadianceMatches(f, volume, f.scene.lights, "directional");
    EXPECT_GE(counts.zero, 16);
    EXPECT_GT(counts.lit, kN * kN - 200);
    // Uniform: every lit opaque plane voxel has E * cos = 3 / |(0.3, -1, 0.2)|.
    const auto radiance = volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);
    const double expected = 0.8 / kPi * 3.0 / std::sqrt(0.09 + 1.0 + 0.04);
    EXPECT_NEAR(radiance[f.grid.linearIndex({2, kPlaneLayer, 30})].g, expected,
                expected * kRelTolerance);
    EXPECT_NEAR(radiance[f.grid.linearIndex({29, kPlaneLayer, 5})].g, expected,
                expected * kRelTolerance);
    // Below the blocker's centre + the offset: (0.27, 0.18) lies in voxel (17, 16).
    EXPECT_EQ(radiance[f.grid.linearIndex({17, kPlaneLayer, 16})], glm::vec4(0, 0, 0, 1));
}

TEST(InjectLight, SpotLightIsZeroOutsideItsOuterCone) {
    Fixture f;
    Light spot;
    spot.name = "spot";
    spot.type = LightType::Spot;
    spot.position = {0.1f, 2.0f, -0.1f};
    spot.direction = glm::normalize(glm::vec3(0.1f, -1.0f, 0.05f));
    spot.innerConeAngle = 0.3f;
    spot.outerConeAngle = 0.5f;
    spot.intensity = 10.0f;
    f.scene.lights = {spot};
    const GpuScene gpuScene(f.scene);
    DenseVolume volume = f.makeVolume(false);
    Pipeline pipeline;
    pipeline.run(f.scene, gpuScene, volume);
    EXPECT_EQ(pipeline.shadows.lights()[0].planarShadowLayer, 0);
    const CheckCounts counts = expectRadianceMatches(f, volume, f.scene.lights, "spot");
    // The outer cone meets the plane in a disc of radius ~1.9 * tan(0.5) ~ 1.04 m: ~55 voxels
    // of 1024 lit, the rest dark.
    EXPECT_GT(counts.lit, 40);
    EXPECT_LT(counts.lit, 80);
    EXPECT_EQ(counts.lit + counts.zero, kN * kN);
    // Inside the inner cone the falloff is 1: plain Lambert.
    const auto radiance = volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);
    const glm::dvec3 p = f.grid.voxelCenter({16, kPlaneLayer, 15});
    const glm::dvec3 v = glm::dvec3(spot.position) - p;
    const double lambert = 0.8 / kPi * 10.0 * (v.y / glm::length(v)) / glm::dot(v, v);
    EXPECT_NEAR(radiance[f.grid.linearIndex({16, kPlaneLayer, 15})].r, lambert,
                lambert * kRelTolerance);
}

TEST(InjectLight, EmissionPassesThrough) {
    Fixture f;
    const glm::vec3 e(2.0f, 1.0f, 0.5f);
    // Emissive voxels facing down, under nothing: with the light above they add only emission.
    for (int i = 0; i < kN; ++i) {
        f.setVoxel({i, 4, 10}, kAlbedoByte, 255, {0, -1, 0}, e);
        f.setVoxel({i, 4, 11}, kAlbedoByte, 128, {0, -1, 0}, e);
    }
    // An emitter with no opacity is empty space: nothing is stored.
    f.emissionTexels[f.grid.linearIndex({3, 3, 3})] = glm::vec4(5.0f);
    const GpuScene gpuScene(f.scene);
    DenseVolume volume = f.makeVolume(true);
    InjectLightStage inject;
    // No lights at all: radiance = emission * opacity, the plane black.
    inject.run(volume, std::span<const GpuLight>(), nullptr);
    CheckCounts counts = expectRadianceMatches(f, volume, {}, "emission only");
    EXPECT_EQ(counts.lit, 2 * kN);
    EXPECT_EQ(counts.zero, kN * kN);
    const auto radiance = volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);
    EXPECT_EQ(radiance[f.grid.linearIndex({5, 4, 10})], glm::vec4(e, 1.0f));
    // With a light: emission plus the plane's Lambert, and the emitters' emission unchanged.
    f.scene.lights = {pointLight({0.0f, 2.0f, 0.0f}, 10.0f)};
    Pipeline pipeline;
    pipeline.run(f.scene, gpuScene, volume);
    counts = expectRadianceMatches(f, volume, f.scene.lights, "emission and light");
    EXPECT_EQ(counts.lit, kN * kN + 2 * kN);
}

TEST(InjectLight, MovingTheLightNeedsNoRevoxelization) {
    Fixture f({Blocker{.y = 1.1f, .half = 0.5f}});
    f.scene.lights = {pointLight({0.0f, 2.0f, 0.0f}, 10.0f)};
    const GpuScene gpuScene(f.scene);
    DenseVolume volume = f.makeVolume(false);
    const auto albedoBefore = volume.albedo.download(GL_RGBA, GL_UNSIGNED_BYTE);
    const auto normalBefore = volume.normal.download(GL_RGBA, GL_HALF_FLOAT);
    Pipeline pipeline;
    GpuTimer timer;
    pipeline.run(f.scene, gpuScene, volume, &timer);
    expectRadianceMatches(f, volume, f.scene.lights, "light at A");
    const auto before = volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);

    // Move the light (and brighten it): new shadow maps and a new injection, nothing else.
    f.scene.lights[0].position = {-1.5f, 1.6f, 1.0f};
    f.scene.lights[0].intensity = 6.0f;
    pipeline.run(f.scene, gpuScene, volume, &timer);
    const CheckCounts counts = expectRadianceMatches(f, volume, f.scene.lights, "light at B");
    EXPECT_GT(counts.zero, 20);  // the shadow moved with it
    const auto after = volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);
    EXPECT_NE(after[f.grid.linearIndex({16, kPlaneLayer, 16})],
              before[f.grid.linearIndex({16, kPlaneLayer, 16})]);
    EXPECT_EQ(volume.albedo.download(GL_RGBA, GL_UNSIGNED_BYTE), albedoBefore);
    EXPECT_EQ(volume.normal.download(GL_RGBA, GL_HALF_FLOAT), normalBefore);

    timer.collect(true);
    const auto results = timer.results();
    ASSERT_EQ(results.size(), 2u);
    EXPECT_EQ(results[0].stage, "shadow_maps");
    EXPECT_EQ(results[1].stage, "inject_light");
    EXPECT_EQ(results[1].cpuSamples, 2u);
}

TEST(InjectLight, SeveralLightsOfEveryKindAddUp) {
    // Two point lights (two cube maps: the sampler array is indexed per light) and a sun (a
    // planar map), each shadowed by the blocker in its own place.
    Fixture f({Blocker{.y = 1.1f, .half = 0.5f}});
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::vec3(-0.5f, -1.0f, 0.1f));
    sun.intensity = 1.5f;
    sun.color = {1.0f, 0.9f, 0.7f};
    f.scene.lights = {pointLight({0.0f, 2.0f, 0.0f}, 10.0f, {1.0f, 0.2f, 0.2f}), sun,
                      pointLight({2.0f, 1.6f, 2.5f}, 6.0f, {0.2f, 0.2f, 1.0f})};
    const GpuScene gpuScene(f.scene);
    DenseVolume volume = f.makeVolume(false);
    Pipeline pipeline;
    pipeline.run(f.scene, gpuScene, volume);
    EXPECT_EQ(pipeline.shadows.cubeMapCount(), 2);
    EXPECT_EQ(pipeline.shadows.lights()[2].cubeShadow, 1);
    const CheckCounts counts = expectRadianceMatches(f, volume, f.scene.lights, "three lights");
    EXPECT_GT(counts.checked, kN * kN - 300);
    // Under the blocker only the second point light's blue arrives... and the sun's shadow falls
    // elsewhere: the red of the first light is gone there.
    const auto radiance = volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);
    const glm::vec4 under = radiance[f.grid.linearIndex({16, kPlaneLayer, 16})];
    EXPECT_GT(under.b, under.r);
}

TEST(InjectLight, RangeWindowAndUnshadowedOption) {
    Fixture f({Blocker{.y = 1.1f, .half = 0.5f}});
    Light bulb = pointLight({0.0f, 2.0f, 0.0f}, 10.0f);
    bulb.range = 3.0f;  // the window reaches zero 3 m away: the plane's outer part is dark
    f.scene.lights = {bulb};
    DenseVolume volume = f.makeVolume(false);
    // shadows = false: no shadow maps needed, and the blocker casts nothing.
    InjectLightStage inject(InjectLightOptions{.shadows = false});
    const std::vector<GpuLight> lights = toGpuLights(f.scene);
    inject.run(volume, lights, nullptr);
    f.blockers.clear();  // for the CPU reference: nothing casts a shadow
    const CheckCounts counts = expectRadianceMatches(f, volume, f.scene.lights, "range");
    // Lit: the plane within sqrt(3^2 - 1.875^2) = 2.34 m of the light's foot (~276 voxels) and
    // the blocker's 16 top voxels; the rest is beyond the range.
    EXPECT_GT(counts.zero, 650);
    EXPECT_GT(counts.lit, 250);
    EXPECT_EQ(InjectLightOptions{}.toJson().at("normal_offset_voxels"), 1.0);
    EXPECT_EQ(InjectLightOptions{.shadows = false}.toJson().at("shadows"), false);
}

}  // namespace
}  // namespace svogi
