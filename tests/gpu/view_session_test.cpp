// The viewer's session without its window (EGL): only what changed is recomputed, and the
// stage plan says so; the trace is reduced while moving; a bad setting is refused and leaves
// the session as it was.
#include "tools/viewer/view_session.hpp"
#include "core/compare/image_metrics.hpp"
#include "core/error.hpp"
#include "core/scene/cornell_box.hpp"
#include "core/setting_names.hpp"
#include "render_setting_values.hpp"
#include "tools/viewer/viewer_panel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <optional>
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
const std::set<std::string> kTraceOnly = {"gbuffer",        "cone_trace",         "emission",
                                          "direct_light",   "shadow_map_lookups", "diffuse_cones",
                                          "indirect_filter"};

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
        // One shared cone set: the trace without the gather's filter.
        s.set("interleaved-cones", "off");
        ASSERT_TRUE(s.renderFrame().rendered);
        std::set<std::string> shared = kTraceOnly;
        shared.erase("indirect_filter");
        EXPECT_EQ(ran(s, volume), shared);
        EXPECT_FALSE(s.pipeline(volume).options().cone.interleavedCones);
        s.set("interleaved-cones", "on");
        ASSERT_TRUE(s.renderFrame().rendered);
        EXPECT_EQ(ran(s, volume), kTraceOnly);
        // Temporal accumulation: the trace only.
        s.set("temporal-history", "0.5");
        ASSERT_TRUE(s.renderFrame().rendered);
        EXPECT_EQ(ran(s, volume), kTraceOnly);
        EXPECT_FLOAT_EQ(s.pipeline(volume).options().cone.temporalHistory, 0.5f);
        EXPECT_THROW(s.set("temporal-history", "1"), Error);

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

// The library's messages name a setting by what carried it (core/setting_names.hpp): the set
// command for a setting it changed, the flag of svogi view for the others.
TEST(ViewSession, AMessageNamesTheSetCommandThatCarriedTheValue) {
    ViewSession s(makeCornellBox(), smallOptions(VolumeKind::Octree));
    s.renderFrame();
    // The panel's reasons too: the plan keeps values, and the session words them.
    const SkipReason oneBounce = s.pipeline(VolumeKind::Octree).decision("voxel_bounce").reason;
    EXPECT_NE(s.reasonWords(oneBounce).find("(--bounces 1)"), std::string::npos)
        << s.reasonWords(oneBounce);
    s.set("bounces", "1");
    EXPECT_NE(s.reasonWords(oneBounce).find("(set bounces 1)"), std::string::npos)
        << s.reasonWords(oneBounce);
    const auto messageOf = [](const auto& f) {
        try {
            f();
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string bad = messageOf([&] { s.set("res", "33"); });
    EXPECT_NE(bad.find("set res 33: the voxel resolution must be a power of two"),
              std::string::npos)
        << bad;
    EXPECT_EQ(bad.find("--res"), std::string::npos) << bad;
    // Checked when the next frame builds the octree, still in the set command's words.
    s.set("res", "4096");
    const std::string large = messageOf([&] { s.renderFrame(); });
    EXPECT_NE(large.find("set res 4096: the octree holds at most 2048 voxels per side"),
              std::string::npos)
        << large;
    // Outside the session, the library names a setting by its key.
    EXPECT_EQ(settingName("res", "33"), "res 33");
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
        // Both pipelines render the session's one scene, where the block moved once.
        std::size_t block = 0;
        for (std::size_t i = 0; i < scene.meshes.size(); ++i)
            if (scene.meshes[i].name == "short_block")
                block = i;
        EXPECT_EQ(&s.pipeline(volume).scene(), &s.scene());
        EXPECT_EQ(s.scene().meshes[block].positions.front(),
                  scene.meshes[block].positions.front() + glm::vec3(0.05f, 0.0f, 0.02f));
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

// From the built-in Cornell box's camera (its target 1 mm ahead of its eye), a scripted orbit
// and a dolly, about the default pivot (the view ray's point nearest the box's centre), change
// the image: before the fix orbit turned the view in place about that target and the dolly
// left the image identical. The surface under the image's centre (the pivot the viewer takes
// for a drag or a wheel click there) lies on the view axis inside the box.
TEST(ViewSession, OrbitAndDollyFromTheCornellCameraChangeTheImage) {
    const Scene cornell = makeCornellBox();
    ViewSession s(cornell, smallOptions(VolumeKind::Dense));
    const Image start = s.readImage();
    const std::optional<glm::vec3> seen = s.surfaceAt(0.5f, 0.5f);
    ASSERT_TRUE(seen.has_value());
    // On the view axis (within a pixel: 12 mm there), inside the box: the tall block's face.
    EXPECT_NEAR(seen->x, cornell.cameras[0].position.x, 0.012f);
    EXPECT_NEAR(seen->y, cornell.cameras[0].position.y, 0.012f);
    EXPECT_GT(seen->z, 0.1f);
    EXPECT_LT(seen->z, cornell.bounds().max.z + 1e-3f);
    EXPECT_FALSE(s.surfaceAt(1.5f, 0.5f).has_value()) << "outside the image";

    // Dolly in: the box fills more of the image; the back wall's centre stays at the centre.
    const std::vector<ViewCommand> script = parseViewScript("dolly 0.7\n", "test");
    s.apply(script[0]);
    const Image dollied = s.readImage();
    const double mean = meanRgb(start).x;
    ASSERT_GT(mean, 0.01);
    EXPECT_GT(rmse(start, dollied), 0.05 * mean) << "the dolly changed nothing";
    const glm::vec4 centreBefore = start.at(32, 32), centreAfter = dollied.at(32, 32);
    EXPECT_NEAR(centreAfter.x, centreBefore.x, 0.05 * centreBefore.x + 1e-3);
    // Back to the start, then round the box by 20 degrees.
    s.apply(parseViewScript("reset\n", "test")[0]);
    s.apply(parseViewScript("orbit 20 0\n", "test")[0]);
    const Image orbited = s.readImage();
    EXPECT_GT(rmse(start, orbited), 0.05 * mean) << "the orbit changed nothing";
    // The eye went round the box's centre, not round a point 1 mm ahead of itself.
    const glm::vec3 eye = s.camera().camera().position;
    const glm::vec3 centre = cornell.bounds().center();
    EXPECT_GT(glm::length(eye - cornell.cameras[0].position), 0.3f);
    EXPECT_NEAR(
        glm::length(glm::vec2(eye.x, eye.z) - glm::vec2(centre.x, centre.z)),
        glm::length(glm::vec2(cornell.cameras[0].position.x, cornell.cameras[0].position.z) -
                    glm::vec2(centre.x, centre.z)),
        1e-3f);
}

// The panel's rate and time describe the same frames: a run of 9 ms frames after slow ones
// reads 9 ms and 111 fps, not a mean rate over all of them beside the last frame's time.
TEST(ViewerPanel, FrameRateAndTimeAreOverTheSameFrames) {
    std::deque<float> ms(200, 2500.0f);
    for (int i = 0; i < 30; ++i)
        ms.push_back(9.0f);
    PanelFrameStats s = panelFrameStats(ms, 30);
    EXPECT_EQ(s.frames, 30);
    EXPECT_FLOAT_EQ(s.meanMs, 9.0f);
    EXPECT_NEAR(s.fps, 1000.0f / 9.0f, 1e-3f);
    ms.push_back(1000.0f);  // one slow frame in the window: both move together
    s = panelFrameStats(ms, 30);
    EXPECT_NEAR(s.meanMs, (29.0f * 9.0f + 1000.0f) / 30.0f, 1e-3f);
    EXPECT_NEAR(s.fps * s.meanMs, 1000.0f, 1e-2f);
    EXPECT_EQ(panelFrameStats({}, 30).frames, 0);
    EXPECT_EQ(panelFrameStats(std::deque<float>{4.0f, 6.0f}, 30).meanMs, 5.0f);
}

// The panel's first size follows the window: at 640x400 it leaves two thirds of the view.
TEST(ViewerPanel, FirstSizeFollowsTheWindow) {
    EXPECT_EQ(panelFirstSize({640.0f, 400.0f}), glm::vec2(640.0f / 3.0f, 384.0f));
    EXPECT_EQ(panelFirstSize({1920.0f, 1080.0f}), glm::vec2(520.0f, 1064.0f));
    EXPECT_EQ(panelFirstSize({300.0f, 60.0f}), glm::vec2(200.0f, 100.0f));
}

// Every row of the settings table (gpu/frame/render_settings.hpp) is a `set` key, and what the
// row says a change invalidates is what the next frame runs again: a trace setting no voxel
// stage, a rebuild setting the voxelization, the volume setting nothing of the volume shown
// before.
TEST(ViewSession, EverySettingOfTheTableIsASetKeyThatRerunsWhatItsRowSays) {
    for (const RenderSetting& setting : renderSettings()) {
        SCOPED_TRACE(std::string(setting.key));
        ViewSession s(makeCornellBox(), smallOptions(VolumeKind::Octree));
        ASSERT_TRUE(s.renderFrame().rendered);
        s.set(std::string(setting.key), otherValue(setting, s.options().render));
        ASSERT_TRUE(s.renderFrame().rendered);
        const VolumeKind shown = s.options().render.volume;
        const std::set<std::string> stages = ran(s, shown);
        const bool voxelized =
            stages.count(shown == VolumeKind::Dense ? "voxelize" : "voxelize_fragments") > 0;
        switch (setting.effect) {
            case SettingEffect::Shown:
                EXPECT_EQ(shown, VolumeKind::Dense);  // the other volume, built at its first frame
                EXPECT_TRUE(voxelized);
                break;
            case SettingEffect::Trace:
                EXPECT_FALSE(voxelized);
                break;
            case SettingEffect::Rebuild:
                EXPECT_TRUE(voxelized);
                break;
        }
    }
}
