// The dense baseline end to end: analytic direct light, shadows and penumbrae, colour bleeding
// from emissive walls, the stage plan, and the Cornell box against its stored reference.
#include "gpu/frame/render_pipeline.hpp"
#include "core/compare/image_metrics.hpp"
#include "core/error.hpp"
#include "core/io/image.hpp"
#include "core/scene/cornell_box.hpp"
#include "gl_test_environment.hpp"
#include "surface_pixels.hpp"
#include "test_geometry.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace svogi;
using test::addBox;
using test::addQuad;

namespace {

constexpr float kPi = glm::pi<float>();

// A 2 m x 2 m floor at y = 0, albedo 0.5, under a point light 1 m above its centre, seen from
// above at an angle.
Scene floorScene(float lightRadius) {
    Scene s;
    s.name = "floor";
    s.materials.push_back({.name = "grey", .baseColorFactor = {0.5f, 0.5f, 0.5f, 1.0f}});
    addQuad(s, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}, {0, 1, 0}, 0);
    s.lights.push_back({.name = "bulb",
                        .type = LightType::Point,
                        .intensity = 1.0f,
                        .position = {0.0f, 1.0f, 0.0f},
                        .radius = lightRadius});
    s.cameras.push_back({.name = "above",
                         .position = {0.0f, 2.2f, 1.6f},
                         .target = {0.0f, 0.0f, 0.0f},
                         .yfov = glm::radians(60.0f)});
    return s;
}

// These are the dense baseline's tests (the octree's are in octree_render_test.cpp).
RenderOptions smallOptions(ConeTraceMode mode, int resolution = 64) {
    RenderOptions o;
    o.volume = VolumeKind::Dense;
    o.resolution = resolution;
    o.width = o.height = 96;
    o.shadow.resolution = 256;
    o.cone.mode = mode;
    return o;
}

using test::SurfacePixel;
using test::surfacePixels;

// Lambert: albedo / pi * I / d^2 * cos(theta) for the floor (normal +y) under a point light.
float lambert(const glm::vec3& p, const glm::vec3& light, float albedo, float intensity) {
    const glm::vec3 v = light - p;
    const float d2 = glm::dot(v, v);
    return albedo / kPi * intensity / d2 * std::max(0.0f, v.y / std::sqrt(d2));
}

}  // namespace

TEST(RenderPipeline, DiffusePlaneUnderAPointLightMatchesLambert) {
    RenderPipeline p(floorScene(0.0f), smallOptions(ConeTraceMode::Direct));
    p.renderFrame();
    const auto pixels = surfacePixels(p);
    ASSERT_GT(pixels.size(), 2000u);
    double worst = 0.0;
    for (const SurfacePixel& px : pixels) {
        // Away from the floor's edge, where the cone's first samples see beyond the geometry.
        if (std::abs(px.position.x) > 0.8f || std::abs(px.position.z) > 0.8f)
            continue;
        const float want = lambert(px.position, {0, 1, 0}, 0.5f, 1.0f);
        worst = std::max(worst, static_cast<double>(std::abs(px.radiance.x - want) / want));
        EXPECT_NEAR(px.radiance.x, want, 0.02f * want)
            << "at " << px.position.x << ", " << px.position.z;
    }
    RecordProperty("worst_relative_error", std::to_string(worst));
}

// A blocker halfway up between the light and the floor: through either shadow source, the
// floor under it (|x|, |z| < 0.2) gets below umbraBound of its unshadowed light, and the ring
// outside the penumbra (0.45 to 0.8) its unshadowed light within 3%.
void expectBlockerShadow(bool oneQuad, DirectShadows shadows, float umbraBound) {
    Scene s = floorScene(0.0f);
    s.materials.push_back({.name = "black", .baseColorFactor = {0.0f, 0.0f, 0.0f, 1.0f}});
    if (oneQuad)  // one finest voxel thick
        addQuad(s, {-0.15f, 0.5f, 0.15f}, {0.15f, 0.5f, 0.15f}, {0.15f, 0.5f, -0.15f},
                {-0.15f, 0.5f, -0.15f}, {0, 1, 0}, 1);
    else  // a solid 0.3 m x 0.1 m x 0.3 m box
        addBox(s, {-0.15f, 0.45f, -0.15f}, {0.15f, 0.55f, 0.15f}, 1);
    RenderOptions o = smallOptions(ConeTraceMode::Direct);
    o.cone.directShadows = shadows;
    RenderPipeline p(s, o);
    p.renderFrame();
    int shadowed = 0, lit = 0;
    float worstUmbra = 0.0f;
    for (const SurfacePixel& px : surfacePixels(p)) {
        if (px.position.y > 0.01f)
            continue;  // the floor only
        const float want = lambert(px.position, {0, 1, 0}, 0.5f, 1.0f);
        const float r = std::max(std::abs(px.position.x), std::abs(px.position.z));
        if (r < 0.2f) {
            worstUmbra = std::max(worstUmbra, px.radiance.x / want);
            ++shadowed;
        } else if (r > 0.45f && r < 0.8f) {
            EXPECT_NEAR(px.radiance.x, want, 0.03f * want);
            ++lit;
        }
    }
    EXPECT_LT(worstUmbra, umbraBound);
    EXPECT_GT(shadowed, 50);
    EXPECT_GT(lit, 500);
}

TEST(RenderPipeline, BlockerCastsAShadow) {
    for (DirectShadows shadows : {DirectShadows::ShadowMaps, DirectShadows::Cones}) {
        SCOPED_TRACE(toString(shadows));
        expectBlockerShadow(false, shadows, 0.05f);
        // A one-voxel quad: trilinear filtering along the cone once blurred it over two texel
        // layers, and it let 16% of a narrow cone through at 64^3; a sample now reads its
        // texel layer (cone_sample_rules.glsl), so it blocks at least 95%.
        expectBlockerShadow(true, shadows, 0.05f);
    }
}

namespace {

// A blocker edge along z at x = 0, 0.4 m above the floor, the light 1 m up at x = 0: the
// shadow boundary runs along x = 0 on the floor. The visibility (rendered / Lambert) of the
// floor strip |z| < 0.2, |x| < 0.6, sorted by x.
std::vector<std::pair<float, float>> edgeShadowProfile(float radius, DirectShadows shadows,
                                                       int shadowResolution = 256) {
    Scene s = floorScene(radius);
    s.materials.push_back({.name = "black", .baseColorFactor = {0.0f, 0.0f, 0.0f, 1.0f}});
    addBox(s, {-1.0f, 0.4f, -0.5f}, {0.0f, 0.45f, 0.5f}, 1);
    s.cameras[0] = {.name = "side",
                    .position = {1.5f, 1.6f, 0.0f},
                    .target = {0.0f, 0.0f, 0.0f},
                    .yfov = glm::radians(60.0f)};
    RenderOptions o = smallOptions(ConeTraceMode::Direct);
    o.cone.directShadows = shadows;
    o.shadow.resolution = shadowResolution;
    RenderPipeline p(s, o);
    p.renderFrame();
    std::vector<std::pair<float, float>> profile;
    for (const SurfacePixel& px : surfacePixels(p))
        if (px.position.y < 0.01f && std::abs(px.position.z) < 0.2f && px.position.x > -0.6f &&
            px.position.x < 0.6f)
            profile.emplace_back(px.position.x,
                                 px.radiance.x / lambert(px.position, {0, 1, 0}, 0.5f, 1.0f));
    std::sort(profile.begin(), profile.end());
    return profile;
}

}  // namespace

TEST(RenderPipeline, LargerLightGivesAWiderPenumbra) {
    // The shadow cones': the penumbra's width grows with the light's radius.
    auto penumbraWidth = [](float radius) {
        const auto profile = edgeShadowProfile(radius, DirectShadows::Cones);
        float x10 = 1e9f, x90 = -1e9f;
        for (const auto& [x, v] : profile) {
            if (v > 0.1f)
                x10 = std::min(x10, x);
            if (v < 0.9f)
                x90 = std::max(x90, x);
        }
        EXPECT_LT(x10, x90);
        return x90 - x10;
    };
    const float narrow = penumbraWidth(0.02f);
    const float wide = penumbraWidth(0.25f);
    RecordProperty("penumbra_narrow_m", std::to_string(narrow));
    RecordProperty("penumbra_wide_m", std::to_string(wide));
    EXPECT_GT(wide, 1.5f * narrow);
    // Geometry: a light of radius r at height 1 over an edge at height 0.4 casts a penumbra of
    // about 2 r 0.4 / 0.6 on the floor; the wide one should be of that order.
    EXPECT_GT(wide, 0.5f * 2.0f * 0.25f * 0.4f / 0.6f);
}

TEST(RenderPipeline, ShadowMapSoftShadowIsTheVisibleFractionOfTheLight) {
    // Direct light from the shadow maps (soft_shadow.glsl). A floor point at x sees the light
    // (a sphere of radius R at height 1, nearly a disc from below) past the edge at (0, 0.4)
    // where the light's points satisfy x_light > -1.5 x: the visible fraction of a disc beyond
    // a chord at u = -1.5 x / R from its centre, (acos(u) - u sqrt(1 - u^2)) / pi. A hard
    // shadow (R = 0) is the step at x = 0, within a pixel and a shadow texel.
    auto visibleFraction = [](float x, float radius) {
        if (radius <= 0.0f)
            return x > 0.0f ? 1.0f : 0.0f;
        const float u = std::clamp(-1.5f * x / radius, -1.0f, 1.0f);
        return (std::acos(u) - u * std::sqrt(1.0f - u * u)) / kPi;
    };
    for (const float radius : {0.0f, 0.1f, 0.25f}) {
        SCOPED_TRACE("light radius " + std::to_string(radius));
        const auto profile = edgeShadowProfile(radius, DirectShadows::ShadowMaps, 1024);
        ASSERT_GT(profile.size(), 200u);
        double sumError = 0.0;
        float worst = 0.0f;
        int counted = 0;
        for (const auto& [x, v] : profile) {
            // A pixel (about 2.2 cm here) around the hard shadow's step is either value.
            if (radius == 0.0f && std::abs(x) < 0.03f)
                continue;
            const float error = std::abs(v - visibleFraction(x, radius));
            sumError += error;
            worst = std::max(worst, error);
            ++counted;
        }
        const double mean = sumError / counted;
        RecordProperty("mean_error_r" + std::to_string(radius), std::to_string(mean));
        // 32 filter taps quantise the fraction in steps of 1/32; the shadow map's texels and the
        // sphere-as-disc approximation (the light is seen up to 31 degrees off its axis) add a
        // little more. The blocker is a slab 5 cm thick, and the mean blocker distance comes
        // from the casters inside the light's cone (soft_shadow.glsl), its top face 0.55 m from
        // the light, while the umbra's side is bounded by its lower edge at 0.6 m: the penumbra
        // is about 20% too wide there. Measured on llvmpipe: mean 0.0047 and 0.0129, worst 0.073
        // and 0.117 (at x = -0.093, 0.25 for 0.164) for R = 0.1 and 0.25; before the cone rule
        // 0.0049 and 0.0074, 0.073 and 0.052.
        EXPECT_LT(mean, 0.02) << "worst " << worst;
        EXPECT_LT(worst, 0.13f);
    }
}

TEST(RenderPipeline, WhiteWallFacingAnEmissiveWallTakesItsColour) {
    auto wallColour = [](glm::vec3 emission) {
        Scene s;
        s.name = "walls";
        s.materials.push_back({.name = "white", .baseColorFactor = {0.8f, 0.8f, 0.8f, 1.0f}});
        s.materials.push_back({.name = "glow",
                               .baseColorFactor = {0.0f, 0.0f, 0.0f, 1.0f},
                               .emissiveFactor = emission});
        // White wall at x = 0 facing +x; the emissive wall at x = 0.6 facing it.
        addQuad(s, {0, 0, 0.5f}, {0, 0, -0.5f}, {0, 1, -0.5f}, {0, 1, 0.5f}, {1, 0, 0}, 0);
        addQuad(s, {0.6f, 0, -0.5f}, {0.6f, 0, 0.5f}, {0.6f, 1, 0.5f}, {0.6f, 1, -0.5f}, {-1, 0, 0},
                1);
        s.cameras.push_back({.name = "between",
                             .position = {0.55f, 0.5f, 0.0f},
                             .target = {0.0f, 0.5f, 0.0f},
                             .yfov = glm::radians(40.0f)});
        RenderPipeline p(s, smallOptions(ConeTraceMode::Indirect));
        p.renderFrame();
        glm::dvec3 sum(0.0);
        int n = 0;
        for (const SurfacePixel& px : surfacePixels(p))
            if (px.position.x < 0.01f && std::abs(px.position.z) < 0.3f &&
                std::abs(px.position.y - 0.5f) < 0.3f) {
                sum += glm::dvec3(px.radiance);
                ++n;
            }
        EXPECT_GT(n, 500);
        return glm::vec3(sum / static_cast<double>(std::max(n, 1)));
    };
    // Analytic: albedo * Le * F = 0.8 * 2 * F, F ~ 0.42 the mean view factor of the 1 m x 1 m
    // emitter 0.6 m away over the sampled window, so ~0.67. Six 60-degree cones over
    // anisotropic mips measured 0.29 here (isotropic mips: 0.015, walls dissolve at coarse
    // levels); the bound catches a return to that and any loss of the colour.
    const glm::vec3 red = wallColour({2.0f, 0.0f, 0.0f});
    RecordProperty("indirect_red", std::to_string(red.x));
    EXPECT_GT(red.x, 0.2f);
    EXPECT_GT(red.x, 20.0f * std::max(red.y, red.z));
    const glm::vec3 blue = wallColour({0.0f, 0.0f, 2.0f});
    EXPECT_GT(blue.z, 0.2f);
    EXPECT_GT(blue.z, 20.0f * std::max(blue.x, blue.y));
    // A uniform emitter of radiance Le filling most of the hemisphere gives at most
    // albedo * Le: the indirect term must not invent energy.
    EXPECT_LT(red.x, 0.8f * 2.0f);
}

TEST(RenderPipeline, StagePlanSkipsWhatTheFrameDoesNotNeed) {
    RenderPipeline p(floorScene(0.05f), smallOptions(ConeTraceMode::Gi, 32));
    auto ran = [&](const std::string& stage) {
        for (const StageDecision& d : p.stagePlan())
            if (d.stage == stage)
                return d.ran;
        ADD_FAILURE() << "no decision for " << stage;
        return false;
    };
    p.renderFrame();
    EXPECT_TRUE(ran("voxelize"));
    EXPECT_TRUE(ran("inject_light"));
    EXPECT_FALSE(ran("specular_cone"));  // roughness 1, metallic 0
    EXPECT_FALSE(ran("emission"));       // nothing emissive
    const Image first = p.readImage();
    p.renderFrame();  // nothing changed
    EXPECT_FALSE(ran("voxelize"));
    EXPECT_FALSE(ran("inject_light"));
    EXPECT_TRUE(ran("cone_trace"));
    EXPECT_EQ(rmse(p.readImage(), first), 0.0);
    p.scene().lights[0].position = glm::vec3(0.5f, 1.0f, 0.0f);  // move the light
    p.markLightsChanged();
    p.renderFrame();
    EXPECT_FALSE(ran("voxelize"));
    EXPECT_TRUE(ran("inject_light"));
    EXPECT_TRUE(ran("mip_filter"));
    EXPECT_GT(rmse(p.readImage(), first), 1e-3);
    const nlohmann::json r = p.report();
    EXPECT_EQ(r["frames"], 3);
    EXPECT_FALSE(r["stage_plan"].empty());
}

TEST(RenderPipeline, PhongViewRunsNoVoxelStage) {
    RenderPipeline p(floorScene(0.0f), smallOptions(ConeTraceMode::Phong, 32));
    p.renderFrame();
    for (const StageDecision& d : p.stagePlan())
        if (d.stage == "voxelize" || d.stage == "inject_light" || d.stage == "mip_filter") {
            EXPECT_FALSE(d.ran) << d.stage;
            EXPECT_NE(describe(d.reason).find("phong"), std::string::npos);
        }
    // Unshadowed local Lambert, as the direct mode without shadows.
    for (const SurfacePixel& px : surfacePixels(p))
        if (std::abs(px.position.x) < 0.8f && std::abs(px.position.z) < 0.8f) {
            const float want = lambert(px.position, {0, 1, 0}, 0.5f, 1.0f);
            ASSERT_NEAR(px.radiance.x, want, 0.01f * want);
        }
}

TEST(RenderPipeline, CornellBoxMatchesItsStoredReference) {
    const std::filesystem::path reference =
        std::filesystem::path(SVOGI_TEST_DATA_DIR) / "cornell_dense_res64_128px.exr";
    RenderOptions o = smallOptions(ConeTraceMode::Gi, 64);
    o.width = o.height = 128;
    RenderPipeline p(makeCornellBox(), o);
    p.renderFrame();
    const Image image = p.readImage();
    ASSERT_TRUE(image.isFinite());
    double mean = 0.0;
    for (const glm::vec4& px : image.pixels())
        mean += (px.x + px.y + px.z) / 3.0;
    mean /= static_cast<double>(image.pixels().size());
    EXPECT_GT(mean, 0.02) << "the image is (nearly) black";
    if (std::getenv("SVOGI_UPDATE_REFERENCES") != nullptr) {
        writeImage(reference, image);
        GTEST_SKIP() << "wrote " << reference;
    }
    const Image stored = readImage(reference);
    const double error = rmse(image, stored);
    RecordProperty("rmse", std::to_string(error));
    // The stored image came from this code on llvmpipe; the bound allows for rasteriser and
    // driver differences, not for a change in what is rendered (about 2% of the mean).
    EXPECT_LT(error, 0.02 * mean + 1e-4) << "mean " << mean;
}

TEST(RenderPipeline, BadSettingsAreClearErrors) {
    auto message = [](const RenderOptions& o) {
        try {
            RenderPipeline p(makeCornellBox(), o);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    RenderOptions o = smallOptions(ConeTraceMode::Gi, 48);
    EXPECT_NE(message(o).find("power of two"), std::string::npos);
    o.resolution = 4096;
    EXPECT_FALSE(message(o).empty());
    o.resolution = 32;
    o.cone.diffuseCones = 0;
    EXPECT_NE(message(o).find("cones"), std::string::npos);
    o.cone.diffuseCones = 6;
    o.memoryBudgetBytes = 1024;
    EXPECT_NE(message(o).find("budget"), std::string::npos);
}
