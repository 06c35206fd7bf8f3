// The cone model's rules (docs/cone_model.md) on scenes whose answer is known exactly: a plane
// alone under a sun receives no indirect light, is not occluded, and is not shadowed by itself,
// whatever its orientation, the volume, the filtering and the angle of the light.
#include "core/io/image.hpp"
#include "core/scene/cornell_box.hpp"
#include "gl_test_environment.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "small_frame.hpp"
#include "surface_pixels.hpp"
#include "test_geometry.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace svogi;
using test::addQuad;
using test::SurfacePixel;
using test::surfacePixels;

namespace {

// A 2 m square plane through the origin with unit normal n, albedo 0.8, under a sun at
// `elevationDeg` above the plane (its azimuth along the plane's first tangent), seen from
// 2.5 m along n + the tangent.
Scene planeScene(glm::vec3 n, float elevationDeg) {
    n = glm::normalize(n);
    const glm::vec3 helper = std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 t = glm::normalize(glm::cross(helper, n));
    const glm::vec3 b = glm::cross(n, t);
    Scene s;
    s.name = "plane";
    s.materials.push_back({.name = "white", .baseColorFactor = {0.8f, 0.8f, 0.8f, 1.0f}});
    addQuad(s, -t - b, t - b, t + b, -t + b, n, 0);
    const float e = glm::radians(elevationDeg);
    s.lights.push_back({.name = "sun",
                        .type = LightType::Directional,
                        .intensity = 3.0f,
                        .direction = -(std::sin(e) * n + std::cos(e) * t)});
    s.cameras.push_back({.name = "view",
                         .position = 2.0f * n + 1.2f * t,
                         .target = {0.0f, 0.0f, 0.0f},
                         .yfov = glm::radians(50.0f)});
    return s;
}

struct Case {
    VolumeKind volume;
    bool anisotropic;
    glm::vec3 normal;
    float elevationDeg;
};

std::string describe(const Case& c) {
    return std::string(c.volume == VolumeKind::Dense ? "dense" : "octree") +
           (c.anisotropic ? " anisotropic" : " isotropic") + ", normal (" +
           std::to_string(c.normal.x) + ", " + std::to_string(c.normal.y) + ", " +
           std::to_string(c.normal.z) + "), sun " + std::to_string(c.elevationDeg) + " deg";
}

// The four terms of one case from one pipeline: a mode change re-runs only the G-buffer and the
// cone trace, so the volume is built and lit once.
struct Terms {
    std::vector<SurfacePixel> indirect, ao, direct, phong;
};

Terms render(const Case& c) {
    RenderOptions o;
    o.volume = c.volume;
    o.resolution = 64;
    o.width = o.height = 96;
    o.shadow.resolution = 256;
    o.mip.anisotropic = c.anisotropic;
    // The shadow cones: the direct term then tests the cone model too (the rings).
    o.cone.directShadows = DirectShadows::Cones;
    RenderPipeline p(planeScene(c.normal, c.elevationDeg), o);
    Terms t;
    for (auto [mode, out] :
         {std::pair{ConeTraceMode::Indirect, &t.indirect}, std::pair{ConeTraceMode::Ao, &t.ao},
          std::pair{ConeTraceMode::Direct, &t.direct}, std::pair{ConeTraceMode::Phong, &t.phong}}) {
        p.options().cone.mode = mode;
        p.renderFrame();
        *out = surfacePixels(p);
    }
    return t;
}

}  // namespace

// The trilinear reach of a cone sample at a level coarser than its height above the surface
// covers the surface's own voxels: before the level cap, a lit plane alone received 0.68 of
// its direct light as indirect light (60-degree cones, 64^3), its AO was 0.74 and a grazing
// sun drew rings of self-shadow on it. With the cap, every term is exact.
TEST(ConeModel, APlaneAloneNeitherLightsNorOccludesNorShadowsItself) {
    const Case cases[] = {
        {VolumeKind::Dense, true, {0, 1, 0}, 60.0f},
        {VolumeKind::Octree, true, {0, 1, 0}, 60.0f},
        {VolumeKind::Dense, false, {0, 1, 0}, 60.0f},
        {VolumeKind::Octree, false, {0, 1, 0}, 60.0f},
        // A diagonal plane: its voxel layer is |n|_1 = sqrt(3) voxels thick along n.
        {VolumeKind::Dense, true, {1, 1, 1}, 45.0f},
        {VolumeKind::Octree, true, {1, 1, 1}, 45.0f},
        {VolumeKind::Dense, true, {1, 2, 0}, 30.0f},
        // Grazing light: the case that drew concentric shadow rings.
        {VolumeKind::Dense, true, {0, 1, 0}, 8.0f},
        {VolumeKind::Octree, true, {0, 1, 0}, 8.0f},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(describe(c));
        const Terms terms = render(c);
        const auto& indirect = terms.indirect;
        const auto& ao = terms.ao;
        const auto& direct = terms.direct;
        const auto& phong = terms.phong;
        ASSERT_GT(indirect.size(), 1500u);
        ASSERT_EQ(direct.size(), phong.size());
        float maxIndirect = 0.0f, minAo = 1.0f, worstShadow = 0.0f;
        for (const SurfacePixel& px : indirect)
            maxIndirect = std::max(maxIndirect, px.radiance.x);
        for (const SurfacePixel& px : ao)
            minAo = std::min(minAo, px.radiance.x);
        for (std::size_t i = 0; i < direct.size(); ++i)
            worstShadow =
                std::max(worstShadow, std::abs(direct[i].radiance.x - phong[i].radiance.x) /
                                          std::max(phong[i].radiance.x, 1e-6f));
        // Exactly 0 and 1 through the dense volume; the octree's brick lookups may give a
        // neighbouring brick's texel a weight of the filter's rounding (2^-13 or less,
        // octree_sampling_test.cpp), hence the bound of 1e-4 (the direct light is about 0.7).
        EXPECT_LE(maxIndirect, 1e-4f);
        EXPECT_GE(minAo, 1.0f - 1e-4f);
        // Visibility exactly 1: the direct term is the unshadowed one (up to float rounding).
        EXPECT_LT(worstShadow, 1e-5f);
    }
}

// A closed box alone under a sun: a convex body cannot light itself, so the path-traced answer
// is no indirect light anywhere on it, in particular none on the faces the sun does not see.
// Every sample lies in front of its surface's tangent plane, and the box's other faces lie
// behind it, so the cones read nothing of the box.
namespace {

// The volumes the leak tests hold to the same bounds: the dense volume, the octree, and the
// octree with compact bricks (RGB9_E5 and a 16-bit opacity; docs/octree.md, "Brick formats").
struct VolumeUnderTest {
    const char* name;
    VolumeKind volume;
    BrickFormat bricks;
    RenderOptions options(int resolution, int size, ConeTraceMode mode) const {
        RenderOptions o = test::frameOptions(volume, resolution, size, mode);
        o.brickFormat = bricks;
        return o;
    }
};
const VolumeUnderTest kVolumesUnderTest[] = {
    {"dense", VolumeKind::Dense, BrickFormat::Rgba16f},
    {"octree", VolumeKind::Octree, BrickFormat::Rgba16f},
    {"octree, compact bricks", VolumeKind::Octree, BrickFormat::Compact},
};

}  // namespace

TEST(ConeModel, AClosedBoxLitFromOneSideGetsNoIndirectLight) {
    for (const VolumeUnderTest& v : kVolumesUnderTest) {
        SCOPED_TRACE(v.name);
        Scene s;
        s.name = "box";
        s.materials.push_back({.name = "white", .baseColorFactor = {0.8f, 0.8f, 0.8f, 1.0f}});
        test::addBox(s, {-0.4f, -0.4f, -0.4f}, {0.4f, 0.4f, 0.4f}, 0);
        s.lights.push_back({.name = "sun",
                            .type = LightType::Directional,
                            .intensity = 3.0f,
                            .direction = glm::normalize(glm::vec3(1.0f, -0.3f, 0.2f))});
        // From the side the sun does not reach, seeing three faces.
        s.cameras.push_back({.name = "view",
                             .position = {1.6f, 1.2f, -1.4f},
                             .target = {0.0f, 0.0f, 0.0f},
                             .yfov = glm::radians(50.0f)});
        RenderPipeline p(s, v.options(64, 96, ConeTraceMode::Indirect));
        p.renderFrame();
        const auto pixels = surfacePixels(p);
        ASSERT_GT(pixels.size(), 1500u);
        float worst = 0.0f;
        for (const SurfacePixel& px : pixels)
            worst = std::max(worst, px.radiance.x);
        // The lit face's direct radiance is 0.8 / pi * 3 * cos, about 0.7.
        EXPECT_LE(worst, 1e-4f);
    }
}

// One quad parts a lit room from a dark one (tools/thin_wall.py's scene: rooms [0, 1] and [1, 2]
// in x inside one closed box, a point light in the first), so every bit of the dark room's
// indirect light leaked through the wall (the path-traced answer is exactly 0). Edge-on views
// show a surface to rays from both sides, so a cone from the dark room that travels along the
// wall read its lit side; the side rule (cone_sample_rules.glsl, directionalBlendSided)
// darkens them for cones that cross the wall from behind. Measured (octree, 64x64, indirect,
// dark room over lit room): 13.3% before the side rule and 10.6% with it at 32^3; 11.1% and
// 8.6% at 64^3. The rest comes from coarse texels that straddle the wall (docs/cone_model.md
// section 8), so the 2% is not met.
TEST(ConeModel, AOneVoxelWallBetweenTwoRoomsKeepsMostOfTheLightOut) {
    Scene s;
    s.name = "two rooms";
    s.materials.push_back({.name = "white", .baseColorFactor = {0.8f, 0.8f, 0.8f, 1.0f}});
    // The outer box, every normal into the rooms, each quad wound counter-clockwise seen from
    // its normal's side (the voxels take the side from the winding); the wall faces the lit room.
    addQuad(s, {0, 0, 0}, {0, 0, 1}, {2, 0, 1}, {2, 0, 0}, {0, 1, 0}, 0);
    addQuad(s, {0, 1, 0}, {2, 1, 0}, {2, 1, 1}, {0, 1, 1}, {0, -1, 0}, 0);
    addQuad(s, {0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {0, 0, 1}, 0);
    addQuad(s, {0, 0, 1}, {0, 1, 1}, {2, 1, 1}, {2, 0, 1}, {0, 0, -1}, 0);
    addQuad(s, {0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, {1, 0, 0}, 0);
    addQuad(s, {2, 0, 0}, {2, 0, 1}, {2, 1, 1}, {2, 1, 0}, {-1, 0, 0}, 0);
    addQuad(s, {1, 0, 0}, {1, 0, 1}, {1, 1, 1}, {1, 1, 0}, {-1, 0, 0}, 0);
    s.lights.push_back({.name = "lamp",
                        .type = LightType::Point,
                        .intensity = 0.5f,
                        .position = {0.5f, 0.6f, 0.5f}});
    s.cameras.push_back({.name = "lit",
                         .position = {0.1f, 0.8f, 0.5f},
                         .target = {0.9f, 0.2f, 0.5f},
                         .yfov = glm::radians(80.0f)});
    s.cameras.push_back({.name = "dark",
                         .position = {1.9f, 0.8f, 0.5f},
                         .target = {1.1f, 0.2f, 0.5f},
                         .yfov = glm::radians(80.0f)});
    for (const VolumeUnderTest& v : kVolumesUnderTest) {
        SCOPED_TRACE(v.name);
        RenderPipeline p(s, v.options(32, 64, ConeTraceMode::Indirect));
        double mean[2] = {0.0, 0.0};
        for (int camera = 0; camera < 2; ++camera) {
            p.setCamera(s.cameras[static_cast<std::size_t>(camera)]);
            p.renderFrame();
            const auto pixels = surfacePixels(p);
            ASSERT_GT(pixels.size(), 3000u);
            for (const SurfacePixel& px : pixels)
                mean[camera] += (px.radiance.x + px.radiance.y + px.radiance.z) / 3.0;
            mean[camera] /= static_cast<double>(pixels.size());
        }
        ASSERT_GT(mean[0], 0.0);
        EXPECT_LE(mean[1] / mean[0], 0.12) << "dark room " << mean[1] << ", lit room " << mean[0];
    }
}

// The cone model's step rule (cone_tracing.glsl): samples stepFactor of a texel layer apart,
// each corrected to its share of the path, so the indirect light does not change with the step
// factor. Before it, the Cornell box's indirect light at 64^3 was 0.0575, 0.0596 and 0.0624
// (mean red) for step factors 0.25, 0.5 and 1 (issue 12), and 0.0188, 0.0192 and 0.0151 for the
// bunny scene after the level cap; now they agree within 4.6% here (64^3, 64x64) and 2% on the
// bunny scene at 256x256.
TEST(ConeModel, IndirectLightDoesNotDependOnTheStepFactor) {
    std::vector<double> means;
    for (float stepFactor : {0.25f, 0.5f, 1.0f}) {
        RenderOptions o = test::frameOptions(VolumeKind::Octree, 64, 64, ConeTraceMode::Indirect);
        o.cone.stepFactor = stepFactor;
        RenderPipeline p(makeCornellBox(), o);
        p.renderFrame();
        double sum = 0.0;
        const Image image = p.readImage();
        for (const glm::vec4& px : image.pixels())
            sum += px.x;
        means.push_back(sum / static_cast<double>(image.pixels().size()));
        RecordProperty("indirect_mean_step_" + std::to_string(stepFactor),
                       std::to_string(means.back()));
    }
    const auto [lo, hi] = std::minmax_element(means.begin(), means.end());
    EXPECT_GT(*lo, 0.01);
    EXPECT_LT(*hi / *lo, 1.06) << means[0] << " " << means[1] << " " << means[2];
}
