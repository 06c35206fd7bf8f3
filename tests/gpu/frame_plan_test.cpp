// The frame plan without GL (gpu/frame/frame_plan.hpp): what a frame's voxel and light stages do
// and why, from what the image reads, what the radiance holds and what changed. A stand-in
// volume (PlanVolume) gives the plan a grid and the words of its filter's scope, so these rules
// are checked without any structure allocated; tests/gpu/stage_plan_test.cpp checks the same
// plan end to end, against the images.

#include "gpu/frame/frame_plan.hpp"

#include <fmt/format.h>
#include "core/scene/cornell_box.hpp"

#include <gtest/gtest.h>

#include <bit>

namespace svogi {
namespace {

class PlanVolume final : public FrameVolume {
  public:
    explicit PlanVolume(const Scene& scene, int resolution = 32)
        : m_grid(VoxelGridMap::around(scene.bounds(), resolution)) {}

    const char* name() const override { return "plan"; }
    const VoxelGridMap& grid() const override { return m_grid; }
    void updateVoxels(const GpuScene&, const VoxelUpdate&, StagePlan&, GpuTimer*) override {}
    void relight(const RelightPlan&, const RelightLights&, const ConeTraceOptions&, int, StagePlan&,
                 GpuTimer*) override {}
    std::string filterScope(int lastLevel, bool regional) const override {
        return fmt::format("levels to {}{}", lastLevel, regional ? ", a region" : "");
    }
    int levelFilteredBy(const RelightPlan& relight) const override { return relight.lastLevel; }
    ShaderDefine samplingDefine() const override { return {"SVOGI_VOLUME_PLAN", "1"}; }
    int samplingLevels() const override { return 1; }
    std::string samplingProblem() const override { return {}; }
    bool bindForSampling(VolumeSamplingParams&) const override { return false; }
    void noteMemoryLeftOut(std::vector<MemoryLeftOut>&, const SkipReason&, bool) const override {}
    void addMemoryBytes(nlohmann::json&) const override {}
    std::size_t voxelStructureBytes() const override { return 0; }
    nlohmann::json report() const override { return {}; }

  private:
    VoxelGridMap m_grid;
};

struct Frame {
    Scene scene = makeStagePlanCornellBox();
    RenderOptions options;
    PlanVolume volume{scene};
    RadianceState radiance;

    FrameNeeds needs() const {
        const VoxelGridMap& g = volume.grid();
        return frameNeeds(scene, options.cone, options.inject, options.skipUnneeded,
                          std::bit_width(static_cast<unsigned>(g.resolution())), g.voxelSize(),
                          g.extent());
    }
    // Plans a frame, and notes what its light stages leave in the radiance.
    RelightPlan plan(bool revoxelize = false) {
        const RelightPlan r = planRelight(needs(), revoxelize, radiance, scene, options, volume);
        noteRelight(radiance, r, scene, options, volume);
        return r;
    }
};

TEST(FramePlan, RevoxelizesOnlyWhatChangedAndOnlyWhenVoxelsAreRead) {
    FrameNeeds reads;
    FrameNeeds readsNone;
    readsNone.voxels = false;
    EXPECT_EQ(planRevoxelize(readsNone, true, true, DynamicUpdate::Full), Revoxelize::None);
    EXPECT_EQ(planRevoxelize(reads, true, false, DynamicUpdate::Partial), Revoxelize::Full);
    EXPECT_EQ(planRevoxelize(reads, false, true, DynamicUpdate::Partial), Revoxelize::Dynamic);
    EXPECT_EQ(planRevoxelize(reads, false, true, DynamicUpdate::Full), Revoxelize::Full);
    EXPECT_EQ(planRevoxelize(reads, false, false, DynamicUpdate::Partial), Revoxelize::None);
}

TEST(FramePlan, AFrameThatReadsNoVoxelPlansNoLightStage) {
    Frame f;
    f.options.cone.mode = ConeTraceMode::Phong;
    const RelightPlan r = f.plan();
    EXPECT_FALSE(r.voxelsRead);
    EXPECT_FALSE(r.inject);
    EXPECT_FALSE(r.filter);
    EXPECT_EQ(r.injectReason.cause, SkipCause::NoVoxelRead);
    EXPECT_EQ(describe(r.injectReason), "mode phong reads no voxel");
    EXPECT_EQ(r.filterReason, r.injectReason);
    // It leaves the radiance as it was: the next frame that reads voxels injects them.
    EXPECT_TRUE(f.radiance.lightsDirty);
    EXPECT_TRUE(f.radiance.injectedLights.empty());
    f.options.cone.mode = ConeTraceMode::Gi;
    EXPECT_TRUE(f.plan().inject);
}

TEST(FramePlan, InjectsOnceThenWaitsForALightToMove) {
    Frame f;
    const RelightPlan first = f.plan(true);
    EXPECT_TRUE(first.inject);
    EXPECT_TRUE(first.filter);
    EXPECT_TRUE(first.region.isEmpty());  // everything
    EXPECT_EQ(first.filterDetail, fmt::format("levels to {}", first.lastLevel));
    EXPECT_FALSE(f.radiance.lightsDirty);
    EXPECT_EQ(f.radiance.filteredLevel, first.lastLevel);

    const RelightPlan still = f.plan();
    EXPECT_FALSE(still.inject);
    EXPECT_FALSE(still.filter);
    EXPECT_EQ(still.injectReason.cause, SkipCause::NoLightMoved);
    EXPECT_EQ(describe(still.injectReason), "no light moved");
    EXPECT_EQ(describe(still.filterReason), "the radiance did not change");

    // A voxelization makes the radiance stale whatever the lights did.
    EXPECT_TRUE(f.plan(true).inject);
}

TEST(FramePlan, AMovedRangedLightReinjectsOnlyTheBoxItReaches) {
    Frame f;
    f.plan(true);
    ASSERT_EQ(f.scene.lights[1].name, "ranged_spot");
    f.scene.lights[1].position.x += 0.02f;
    f.radiance.lightsDirty = true;
    const RelightPlan moved = f.plan();
    ASSERT_TRUE(moved.inject);
    ASSERT_FALSE(moved.region.isEmpty());
    const VoxelBox whole = VoxelBox::whole(f.volume.grid().resolution());
    EXPECT_LT(moved.region.voxelCount(), whole.voxelCount() / 4);
    EXPECT_NE(moved.injectDetail.find("the box the changed lights reach"), std::string::npos);
    EXPECT_EQ(moved.filterDetail, fmt::format("levels to {}, a region", moved.lastLevel));

    // The ceiling light reaches everywhere: all of it again.
    f.scene.lights[0].intensity *= 1.5f;
    f.radiance.lightsDirty = true;
    EXPECT_TRUE(f.plan().region.isEmpty());

    // The full plan never limits the injection to a box.
    f.options.skipUnneeded = false;
    f.scene.lights[1].position.x += 0.02f;
    f.radiance.lightsDirty = true;
    EXPECT_TRUE(f.plan().region.isEmpty());
}

TEST(FramePlan, ModeAoInjectsOpacityOnceAndNoLight) {
    Frame f;
    f.options.cone.mode = ConeTraceMode::Ao;
    const RelightPlan first = f.plan(true);
    EXPECT_TRUE(first.inject);
    EXPECT_TRUE(first.opacityOnly);
    EXPECT_EQ(first.injectDetail, "opacity only, without light: mode ao reads nothing else");
    // The radiance holds no light yet, so the lights stay to be injected.
    EXPECT_TRUE(f.radiance.lightsDirty);
    EXPECT_FALSE(f.plan().inject);
    f.options.cone.mode = ConeTraceMode::Gi;
    const RelightPlan gi = f.plan();
    EXPECT_TRUE(gi.inject);
    EXPECT_FALSE(gi.opacityOnly);
}

TEST(FramePlan, MoreBouncesFilterEveryLevelAndBounceOnlyNewLight) {
    Frame f;
    f.options.bounces = 3;
    const int levels = std::bit_width(static_cast<unsigned>(f.volume.grid().resolution()));
    const RelightPlan first = f.plan(true);
    EXPECT_TRUE(first.bounce);
    EXPECT_EQ(first.lastLevel, levels - 1);
    const RelightPlan still = f.plan();
    EXPECT_FALSE(still.bounce);
    EXPECT_EQ(still.bounceReason.cause, SkipCause::RadianceUnchanged);
    EXPECT_EQ(describe(still.bounceReason), "the radiance did not change");
}

TEST(FramePlan, TheTraceTracesOnlyTheTermsTheModeShowsAndSaysWhyInOrder) {
    Frame f;
    f.options.cone.mode = ConeTraceMode::Indirect;
    const FrameNeeds needs = f.needs();
    const ConeTraceOptions trace = traceOptions(needs, f.options.cone);
    EXPECT_FALSE(trace.terms.direct);
    EXPECT_TRUE(trace.terms.diffuse);
    StagePlan plan;
    plan.begin("");
    planTraceStages(needs, f.options.cone, trace, f.scene, true, plan);
    std::vector<std::string> order;
    for (const StageDecision& d : plan.decisions())
        order.push_back(d.stage);
    EXPECT_EQ(order, (std::vector<std::string>{"direct_light", "shadow_map_lookups", "shadow_cones",
                                               "diffuse_cones", "specular_cone", "emission",
                                               "gbuffer", "cone_trace", "indirect_filter"}));
    EXPECT_FALSE(plan.decision("direct_light").ran);
    EXPECT_EQ(describe(plan.decision("direct_light").reason), "mode indirect does not show it");
    EXPECT_EQ(plan.decision("shadow_cones").reason, plan.decision("direct_light").reason);
    EXPECT_TRUE(plan.decision("diffuse_cones").ran);
    EXPECT_TRUE(plan.decision("gbuffer").ran);
    EXPECT_TRUE(plan.decision("indirect_filter").ran);
    // Mode voxels ray-marches from the camera: no G-buffer, no gather to filter.
    f.options.cone.mode = ConeTraceMode::Voxels;
    const FrameNeeds voxels = f.needs();
    StagePlan march;
    march.begin("");
    planTraceStages(voxels, f.options.cone, traceOptions(voxels, f.options.cone), f.scene, false,
                    march);
    EXPECT_FALSE(march.decision("gbuffer").ran);
    EXPECT_EQ(describe(march.decision("gbuffer").reason),
              "mode voxels ray-marches the volume from the camera");
    EXPECT_FALSE(march.decision("indirect_filter").ran);
}

TEST(FramePlan, ShadowMapsThatNothingReadsSayWhatReadsTheLightsInstead) {
    Frame f;
    f.options.cone.mode = ConeTraceMode::Phong;
    EXPECT_EQ(describe(shadowMapsIdleReason(f.needs(), f.scene, f.options.cone)),
              "no light's shadows are read: the direct light is local Phong, unshadowed, and "
              "the voxels are not read");
    f.options.cone.mode = ConeTraceMode::Gi;
    EXPECT_EQ(describe(shadowMapsIdleReason(f.needs(), f.scene, f.options.cone)), "no light moved");
    Scene dark = f.scene;
    dark.lights.clear();
    EXPECT_EQ(shadowMapsIdleReason(f.needs(), dark, f.options.cone).cause, SkipCause::NoLights);
    EXPECT_EQ(describe(shadowMapsIdleReason(f.needs(), dark, f.options.cone)),
              "the scene has no lights");
}

}  // namespace
}  // namespace svogi
