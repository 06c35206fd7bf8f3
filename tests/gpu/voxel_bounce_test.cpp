// More bounces of light in the voxels (gpu/dense/dense_bounce.hpp, gpu/octree/octree_bounce.hpp):
// each bounce adds less than the one before in a closed room of albedo 0.95 (the loop's gain stays
// below 1, and below the albedo: a bounce cannot return more than the surfaces reflect), the two
// volumes agree, and a bounce is the stage plan's to run or skip.
#include "core/error.hpp"
#include "core/scene/cornell_box.hpp"
#include "gl_test_environment.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "test_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace svogi;

namespace {

// A closed 2 m room of albedo 0.95, walls facing in, a point light in the middle and the camera
// inside looking at a corner.
Scene closedRoom() {
    Scene s;
    s.name = "closed_room";
    s.materials.push_back({.name = "white", .baseColorFactor = {0.95f, 0.95f, 0.95f, 1.0f}});
    test::addBox(s, {-1, -1, -1}, {1, 1, 1}, 0);
    for (Mesh& m : s.meshes) {  // inward: normals and winding flipped
        for (glm::vec3& n : m.normals)
            n = -n;
        m.indices = {0, 2, 1, 0, 3, 2};
    }
    s.lights.push_back({.name = "bulb", .type = LightType::Point, .intensity = 1.0f});
    s.cameras.push_back({.name = "inside",
                         .position = {0.2f, 0.1f, 0.3f},
                         .target = {-1.0f, -0.8f, -1.0f},
                         .yfov = 1.2f});
    return s;
}

RenderOptions bounceOptions(VolumeKind volume, int bounces, ConeTraceMode mode,
                            int resolution = 32) {
    RenderOptions o;
    o.volume = volume;
    o.resolution = resolution;
    o.width = o.height = 24;
    o.shadow.resolution = 128;
    o.cone.mode = mode;
    o.cone.diffuseCones = 5;
    o.bounces = bounces;
    return o;
}

double meanOf(const Image& image) {
    double sum = 0.0;
    for (const glm::vec4& p : image.pixels())
        sum += (p.x + p.y + p.z) / 3.0;
    return sum / static_cast<double>(image.pixels().size());
}

double renderMean(const Scene& scene, const RenderOptions& o) {
    RenderPipeline p(scene, o);
    p.renderFrame();
    const Image image = p.readImage();
    EXPECT_TRUE(image.isFinite());
    return meanOf(image);
}

}  // namespace

TEST(VoxelBounce, EachBounceInAClosedRoomOfAlbedo095AddsLessThanTheLast) {
    const Scene room = closedRoom();
    for (const VolumeKind volume : {VolumeKind::Dense, VolumeKind::Octree}) {
        SCOPED_TRACE(toString(volume));
        std::vector<double> means;
        for (int bounces = 1; bounces <= 4; ++bounces)
            means.push_back(
                renderMean(room, bounceOptions(volume, bounces, ConeTraceMode::Gi, 16)));
        for (std::size_t b = 2; b < means.size(); ++b) {
            const double before = means[b - 1] - means[b - 2];
            const double added = means[b] - means[b - 1];
            RecordProperty("gain_" + std::string(toString(volume)) + "_" + std::to_string(b),
                           std::to_string(added / before));
            std::printf("%s bounce %zu: mean %.5f, gain %.3f\n", toString(volume), b + 1, means[b],
                        added / before);
            EXPECT_GT(before, 0.0) << "bounce " << b;
            EXPECT_LT(added, 0.95 * before) << "bounce " << b + 1 << ": the loop's gain";
        }
    }
}

TEST(VoxelBounce, TheTwoVolumesAgreeOnASecondBounce) {
    const Scene box = makeCornellBox();
    const double dense1 =
        renderMean(box, bounceOptions(VolumeKind::Dense, 1, ConeTraceMode::Indirect));
    const double dense2 =
        renderMean(box, bounceOptions(VolumeKind::Dense, 2, ConeTraceMode::Indirect));
    const double octree2 =
        renderMean(box, bounceOptions(VolumeKind::Octree, 2, ConeTraceMode::Indirect));
    EXPECT_GT(dense2, 1.1 * dense1) << "a second bounce adds light";
    EXPECT_NEAR(octree2, dense2, 0.02 * dense2);
}

TEST(VoxelBounce, ThePlanRunsItOnlyWithTheRadianceAndSaysWhy) {
    const Scene box = makeCornellBox();
    RenderPipeline one(box, bounceOptions(VolumeKind::Dense, 1, ConeTraceMode::Gi));
    one.renderFrame();
    EXPECT_FALSE(one.decision("voxel_bounce").ran);
    EXPECT_NE(describe(one.decision("voxel_bounce").reason).find("(bounces 1)"), std::string::npos);
    RenderPipeline two(box, bounceOptions(VolumeKind::Octree, 3, ConeTraceMode::Gi));
    two.renderFrame();
    EXPECT_TRUE(two.decision("voxel_bounce").ran);
    EXPECT_EQ(two.decision("voxel_bounce").detail, "2 more bounces");
    two.renderFrame();  // nothing changed
    EXPECT_FALSE(two.decision("voxel_bounce").ran);
    // A moved light spreads through every bounce: the whole volume is re-injected.
    two.scene().lights[0].position.x += 0.01f;
    two.markLightsChanged();
    two.renderFrame();
    EXPECT_TRUE(two.decision("voxel_bounce").ran);
    EXPECT_TRUE(two.decision("octree_inject").detail.empty());
    RenderOptions bad = bounceOptions(VolumeKind::Dense, 9, ConeTraceMode::Gi);
    EXPECT_THROW(RenderPipeline(box, bad), Error);
}
