// The viewer's session without its window (EGL): only what changed is recomputed, and the
// stage plan says so; the trace is reduced while moving; a bad setting is refused and leaves
// the session as it was.
#include "tools/viewer/view_session.hpp"
#include "core/cornell_box.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace svogi;
using namespace svogi::viewer;

namespace {

ViewSessionOptions smallOptions(VolumeKind volume) {
    ViewSessionOptions o;
    o.render.volume = volume;
    o.render.resolution = 16;
    o.render.width = o.render.height = 64;
    o.render.shadow.resolution = 128;
    o.render.cone.diffuseCones = 1;
    return o;
}

std::set<std::string> ran(ViewSession& s, VolumeKind kind) {
    std::set<std::string> out;
    for (const StageDecision& d : s.pipeline(kind).stagePlan()) {
        if (d.ran)
            out.insert(d.stage);
        else
            EXPECT_FALSE(d.reason.empty()) << d.stage << " skipped without a reason";
    }
    return out;
}

ViewCommand command(ViewCommandKind kind, float a = 0.0f, float b = 0.0f) {
    ViewCommand c;
    c.kind = kind;
    c.values = {a, b, 0.0f};
    return c;
}

}  // namespace

// What a frame without voxel work runs: the G-buffer and the trace, with the trace's terms
// of mode gi (the Cornell box is not glossy: no specular cone; its light surface emits).
const std::set<std::string> kTraceOnly = {"gbuffer",      "cone_trace",         "emission",
                                          "direct_light", "shadow_map_lookups", "diffuse_cones"};

TEST(ViewSession, EachEditRerunsOnlyTheStagesItChanges) {
    for (const VolumeKind volume : {VolumeKind::Dense, VolumeKind::Octree}) {
        SCOPED_TRACE(toString(volume));
        const std::string inject = volume == VolumeKind::Dense ? "inject_light" : "octree_inject";
        const std::string filter = volume == VolumeKind::Dense ? "mip_filter" : "octree_filter";
        const std::string voxelize =
            volume == VolumeKind::Dense ? "voxelize" : "voxelize_fragments";
        ViewSession s(makeCornellBox(), smallOptions(volume));
        ASSERT_TRUE(s.renderFrame().rendered);
        EXPECT_TRUE(ran(s, volume).count(voxelize));

        // Nothing changed: no frame.
        EXPECT_FALSE(s.renderFrame().rendered);

        // A camera move: the G-buffer and the trace only.
        s.apply(command(ViewCommandKind::Orbit, 5.0f, 0.0f));
        EXPECT_TRUE(s.renderFrame().moving);
        EXPECT_EQ(ran(s, volume), kTraceOnly);

        // A cone setting: the same.
        s.set("cones", "2");
        ASSERT_TRUE(s.renderFrame().rendered);
        EXPECT_EQ(ran(s, volume), kTraceOnly);

        // A light: shadow maps, injection and filtering, no voxelization.
        s.set("light.0.radius", "0.2");
        ASSERT_TRUE(s.renderFrame().rendered);
        std::set<std::string> r = ran(s, volume);
        EXPECT_TRUE(r.count("shadow_maps") && r.count(inject) && r.count(filter));
        EXPECT_FALSE(r.count(voxelize));
        EXPECT_FLOAT_EQ(s.pipeline(volume).scene().lights[0].radius, 0.2f);

        // A material: voxelization again.
        s.set("material.0.base", "0.2,0.3,0.4");
        ASSERT_TRUE(s.renderFrame().rendered);
        r = ran(s, volume);
        EXPECT_TRUE(r.count(voxelize) && r.count(inject));
        EXPECT_FLOAT_EQ(s.pipeline(volume).scene().materials[0].baseColorFactor.z, 0.4f);

        // The voxelizer's method: a new pipeline that voxelizes with it.
        s.set("voxelizer", "compute");
        ASSERT_TRUE(s.renderFrame().rendered);
        EXPECT_TRUE(ran(s, volume).count(voxelize));
        EXPECT_EQ(s.pipeline(volume).options().voxelizer, VoxelizeMethod::Compute);
        EXPECT_THROW(s.set("voxelizer", "fast"), Error);
    }
}

TEST(ViewSession, SwitchingTheVolumeKeepsBothPipelinesInStep) {
    ViewSession s(makeCornellBox(), smallOptions(VolumeKind::Octree));
    s.renderFrame();
    s.set("volume", "dense");
    s.renderFrame();
    ASSERT_TRUE(s.hasPipeline(VolumeKind::Dense));
    ASSERT_TRUE(s.hasPipeline(VolumeKind::Octree));
    // A light edit reaches the pipeline not shown too, so that switching back shows it.
    s.set("light.0.intensity", "2");
    s.set("volume", "octree");
    s.renderFrame();
    EXPECT_FLOAT_EQ(s.pipeline(VolumeKind::Octree).scene().lights[0].intensity, 2.0f);
    EXPECT_TRUE(ran(s, VolumeKind::Octree).count("octree_inject"));
    // The resolution rebuilds.
    s.set("res", "32");
    s.renderFrame();
    EXPECT_EQ(s.pipeline(VolumeKind::Octree).options().resolution, 32);
    EXPECT_FALSE(s.hasPipeline(VolumeKind::Dense));
    // The split view composes dense on the left, octree on the right.
    s.set("split", "on");
    const Image split = s.readImage();
    const Image dense = s.pipeline(VolumeKind::Dense).readImage();
    const Image octree = s.pipeline(VolumeKind::Octree).readImage();
    EXPECT_EQ(split.at(10, 32), dense.at(10, 32));
    EXPECT_EQ(split.at(50, 32), octree.at(50, 32));
}

TEST(ViewSession, TheTraceIsReducedWhileMovingAndNeverBelow320x180) {
    ViewSessionOptions o = smallOptions(VolumeKind::Octree);
    o.render.width = 1280;
    o.render.height = 720;
    const ViewSession s(makeCornellBox(), o);  // no frame rendered: sizes only
    EXPECT_EQ(s.movingSize(), (std::pair<int, int>{320, 180}));
    o.movingScale = 0.5f;
    EXPECT_EQ(ViewSession(makeCornellBox(), o).movingSize(), (std::pair<int, int>{640, 360}));
    o.movingScale = 0.1f;
    EXPECT_EQ(ViewSession(makeCornellBox(), o).movingSize(), (std::pair<int, int>{320, 180}));
    o.render.width = o.render.height = 96;
    EXPECT_EQ(ViewSession(makeCornellBox(), o).movingSize(), (std::pair<int, int>{96, 96}));
}

TEST(ViewSession, ABadSettingIsRefusedAndChangesNothing) {
    ViewSession s(makeCornellBox(), smallOptions(VolumeKind::Dense));
    s.renderFrame();
    const float radius = s.scene().lights[0].radius;
    EXPECT_THROW(s.set("light.0.radius", "-1"), Error);
    EXPECT_THROW(s.set("light.7.radius", "1"), Error);
    EXPECT_THROW(s.set("res", "33"), Error);
    EXPECT_THROW(s.set("mode", "sepia"), Error);
    EXPECT_THROW(s.set("no-such-setting", "1"), Error);
    const glm::vec3 emission = s.scene().materials[0].emission();
    EXPECT_THROW(s.set("material.0.emission", "1e5,0,0"), Error);  // past fp16
    EXPECT_EQ(s.scene().materials[0].emission(), emission);
    EXPECT_FLOAT_EQ(s.scene().lights[0].radius, radius);
    EXPECT_EQ(s.options().render.resolution, 16);
    EXPECT_FALSE(s.renderFrame().rendered);
    ViewCommand bad;
    bad.kind = ViewCommandKind::Set;
    bad.key = "step-factor";
    bad.value = "9";
    bad.source = "script.txt:4";
    try {
        s.apply(bad);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("script.txt:4"), std::string::npos) << e.what();
    }
}

TEST(ViewSession, DraggingADynamicMeshReVoxelizesOnlyItInBothVolumes) {
    Scene scene = makeCornellBox();
    for (Mesh& m : scene.meshes)
        m.dynamic = m.name == "short_block";
    ViewSessionOptions o = smallOptions(VolumeKind::Octree);
    o.split = true;
    ViewSession s(scene, o);
    ASSERT_TRUE(s.renderFrame().rendered);
    EXPECT_EQ(s.dynamicMeshNames(), std::vector<std::string>{"short_block"});

    // A script line, as the viewer's Ctrl + drag records it.
    const std::vector<ViewCommand> script =
        parseViewScript("drag short_block 0.05 0 0.02\n", "test");
    ASSERT_EQ(script.size(), 1u);
    EXPECT_EQ(formatViewCommand(script[0]), "drag short_block 0.0500000007 0 0.0199999996");
    s.apply(script[0]);
    ASSERT_TRUE(s.renderFrame().rendered);
    EXPECT_EQ(s.lastFrame().why, "dragged short_block");
    for (const VolumeKind volume : {VolumeKind::Dense, VolumeKind::Octree}) {
        const char* stage = volume == VolumeKind::Dense ? "voxelize" : "voxelize_fragments";
        const StageDecision& d = s.pipeline(volume).decision(stage);
        EXPECT_TRUE(d.ran) << toString(volume);
        EXPECT_NE(d.detail.find("dynamic meshes only"), std::string::npos) << d.detail;
        // The session's scene and the pipeline's moved together.
        std::size_t block = 0;
        for (std::size_t i = 0; i < scene.meshes.size(); ++i)
            if (scene.meshes[i].name == "short_block")
                block = i;
        EXPECT_EQ(s.pipeline(volume).scene().meshes[block].positions,
                  s.scene().meshes[block].positions);
        EXPECT_EQ(s.pipeline(volume).dynamicOffset(block), glm::vec3(0.05f, 0.0f, 0.02f));
    }
    // A static mesh or an unknown one: refused, naming the dynamic meshes.
    try {
        s.drag("tall_block", glm::vec3(0.1f));
        ADD_FAILURE() << "a static mesh was dragged";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("dynamic meshes: short_block"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW((void)parseViewScript("drag short_block 1 2\n", "test"), Error);
    EXPECT_THROW((void)parseViewScript("drag short_block 1 2 nan\n", "test"), Error);
}
