// The complete stage plan (docs/stage_plan.md): every stage, cone and mip level the frame's
// image does not read is left out, and each skip leaves the image bit for bit as the full plan
// (RenderOptions::skipUnneeded false) renders it; what it leaves out is reported, with the
// memory not allocated.
//
// The dense volume is deterministic, so its images compare across pipelines. The octree's node
// and brick placement is not (atomic allocation on several llvmpipe threads), so the octree's
// skips are compared within one pipeline, on the same octree: the full plan first, then the
// plan with its skips.
#include "core/error.hpp"
#include "core/io/image.hpp"
#include "core/scene/cornell_box.hpp"
#include "gl_test_environment.hpp"
#include "gpu/dense/dense_frame_volume.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/octree/octree_frame_volume.hpp"
#include "gpu/octree/octree_volume.hpp"
#include "tests/gpu/small_frame.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>

using namespace svogi;

namespace {

Scene planScene() {
    return makeStagePlanCornellBox();
}

RenderOptions planOptions(VolumeKind volume, ConeTraceMode mode, bool skip) {
    RenderOptions o = test::smallFrameOptions(volume);
    o.cone.mode = mode;
    o.skipUnneeded = skip;
    return o;
}

bool bitIdentical(const Image& a, const Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.data(), b.data(), a.pixels().size() * sizeof(glm::vec4)) == 0;
}

double meanOf(const Image& image) {
    double sum = 0.0;
    for (const glm::vec4& p : image.pixels())
        sum += p.x + p.y + p.z;
    return sum / (3.0 * static_cast<double>(image.pixels().size()));
}

Image renderOnce(const Scene& scene, const RenderOptions& options) {
    RenderPipeline p(scene, options);
    p.renderFrame();
    return p.readImage();
}

struct ModeCase {
    ConeTraceMode mode;
    DirectShadows shadows;
    // A stage the plan must leave out in this mode (the skip under test).
    const char* skipped;
};

const ModeCase kModeCases[] = {
    {ConeTraceMode::Gi, DirectShadows::ShadowMaps, "shadow_cones"},
    {ConeTraceMode::Direct, DirectShadows::ShadowMaps, "diffuse_cones"},
    {ConeTraceMode::Direct, DirectShadows::Cones, "diffuse_cones"},
    {ConeTraceMode::Direct, DirectShadows::None, "shadow_maps"},
    {ConeTraceMode::Indirect, DirectShadows::ShadowMaps, "direct_light"},
    {ConeTraceMode::Specular, DirectShadows::ShadowMaps, "diffuse_cones"},
    {ConeTraceMode::Ao, DirectShadows::ShadowMaps, "shadow_maps"},
    {ConeTraceMode::Phong, DirectShadows::ShadowMaps, "shadow_map_lookups"},
    {ConeTraceMode::Voxels, DirectShadows::ShadowMaps, "gbuffer"},
};

std::string caseName(const ModeCase& c) {
    return std::string(toString(c.mode)) + "/" + toString(c.shadows);
}

}  // namespace

TEST(StagePlan, EveryDenseModeWithItsSkipsEqualsTheFullPlan) {
    const Scene scene = planScene();
    for (const ModeCase& c : kModeCases) {
        SCOPED_TRACE(caseName(c));
        RenderOptions full = planOptions(VolumeKind::Dense, c.mode, false);
        full.cone.directShadows = c.shadows;
        RenderOptions planned = full;
        planned.skipUnneeded = true;
        RenderPipeline p(scene, planned);
        p.renderFrame();
        EXPECT_FALSE(p.decision(c.skipped).ran);
        const Image image = p.readImage();
        const Image reference = renderOnce(scene, full);
        EXPECT_GT(meanOf(reference), 1e-4) << "a black image proves nothing";
        EXPECT_TRUE(bitIdentical(image, reference));
    }
}

TEST(StagePlan, EveryOctreeModeWithItsSkipsEqualsTheFullPlanOnTheSameOctree) {
    const Scene scene = planScene();
    for (const ModeCase& c : kModeCases) {
        SCOPED_TRACE(caseName(c));
        RenderOptions full = planOptions(VolumeKind::Octree, c.mode, false);
        full.cone.directShadows = c.shadows;
        RenderPipeline p(scene, full);
        p.renderFrame();
        const Image reference = p.readImage();
        p.options().skipUnneeded = true;
        p.renderFrame();
        EXPECT_FALSE(p.decision(c.skipped).ran);
        EXPECT_GT(meanOf(reference), 1e-4) << "a black image proves nothing";
        EXPECT_TRUE(bitIdentical(p.readImage(), reference));
    }
}

TEST(StagePlan, ViewsWithoutVoxelsAllocateNoneAndSayWhat) {
    const Scene scene = planScene();
    for (const VolumeKind volume : {VolumeKind::Dense, VolumeKind::Octree}) {
        SCOPED_TRACE(toString(volume));
        RenderOptions o = planOptions(volume, ConeTraceMode::Direct, true);
        RenderPipeline p(scene, o);
        p.renderFrame();
        for (const char* stage : {"inject_light", "octree_inject", "voxelize", "octree_build"})
            for (const StageDecision& d : p.stagePlan())
                if (d.stage == stage) {
                    EXPECT_FALSE(d.ran) << stage;
                    EXPECT_EQ(d.reason.cause, SkipCause::NoVoxelRead) << stage;
                    EXPECT_NE(describe(d.reason).find("reads no voxel"), std::string::npos)
                        << describe(d.reason);
                }
        EXPECT_TRUE(p.decision("shadow_maps").ran);  // the direct light's shadows
        const nlohmann::json memory = p.memoryBytes();
        ASSERT_FALSE(p.memoryLeftOut().empty());
        const MemoryLeftOut& left = p.memoryLeftOut().front();
        if (volume == VolumeKind::Dense) {
            EXPECT_EQ(memory["dense_volume"], 0);
            EXPECT_EQ(left.structure, "dense_volume");
            ASSERT_TRUE(left.bytes.has_value());
            EXPECT_GE(*left.bytes, denseVolumeBytes(16, false, true));
            EXPECT_THROW((void)denseVolumeOf(p.frameVolume()), Error);
        } else {
            EXPECT_EQ(left.structure, "octree_volume");
            EXPECT_EQ(octreeOf(p.frameVolume()).levelCount(), 0);
        }
        // Switching to a view that reads voxels allocates and builds them then.
        p.options().cone.mode = ConeTraceMode::Gi;
        p.renderFrame();
        EXPECT_TRUE(p.decision(volume == VolumeKind::Dense ? "voxelize" : "octree_build").ran);
        if (volume == VolumeKind::Dense) {
            EXPECT_GT(p.memoryBytes()["dense_volume"].get<std::size_t>(), 0u);
            const Image reference =
                renderOnce(scene, planOptions(volume, ConeTraceMode::Gi, false));
            EXPECT_TRUE(bitIdentical(p.readImage(), reference));
        }
    }
}

TEST(StagePlan, AoInjectsOpacityOnlyAndAModeThatShowsLightReinjects) {
    const Scene scene = planScene();
    RenderPipeline p(scene, planOptions(VolumeKind::Dense, ConeTraceMode::Ao, true));
    p.renderFrame();
    EXPECT_TRUE(p.decision("inject_light").ran);
    EXPECT_NE(p.decision("inject_light").detail.find("opacity only"), std::string::npos);
    EXPECT_FALSE(p.decision("shadow_maps").ran);
    bool shadowMapsLeftOut = false;
    for (const MemoryLeftOut& m : p.memoryLeftOut())
        shadowMapsLeftOut |= m.structure == "shadow_maps" && m.bytes.value_or(0) > 0;
    EXPECT_TRUE(shadowMapsLeftOut);
    // A moved light changes no opacity.
    p.scene().lights[0].position.x += 0.05f;
    p.markLightsChanged();
    p.renderFrame();
    EXPECT_FALSE(p.decision("inject_light").ran);
    EXPECT_FALSE(p.decision("mip_filter").ran);
    // The gi view needs the light: injected in full, as a fresh full plan does.
    p.options().cone.mode = ConeTraceMode::Gi;
    p.renderFrame();
    EXPECT_TRUE(p.decision("shadow_maps").ran);
    EXPECT_TRUE(p.decision("inject_light").ran);
    EXPECT_TRUE(p.decision("inject_light").detail.empty()) << "a full injection";
    Scene moved = scene;
    moved.lights[0].position.x += 0.05f;
    EXPECT_TRUE(
        bitIdentical(p.readImage(),
                     renderOnce(moved, planOptions(VolumeKind::Dense, ConeTraceMode::Gi, false))));
}

TEST(StagePlan, AMovedRangedLightRedrawsItsMapAndReinjectsOnlyTheBoxItReaches) {
    for (const VolumeKind volume : {VolumeKind::Dense, VolumeKind::Octree}) {
        SCOPED_TRACE(toString(volume));
        const char* inject = volume == VolumeKind::Dense ? "inject_light" : "octree_inject";
        const char* filter = volume == VolumeKind::Dense ? "mip_filter" : "octree_filter";
        RenderPipeline p(planScene(), planOptions(volume, ConeTraceMode::Gi, true));
        p.renderFrame();
        const Image before = p.readImage();
        Light& spot = p.scene().lights[1];
        ASSERT_EQ(spot.name, "ranged_spot");
        spot.position.x += 0.05f;
        p.markLightsChanged();
        p.renderFrame();
        const StageDecision& injected = p.decision(inject);
        EXPECT_TRUE(injected.ran);
        EXPECT_NE(injected.detail.find("the box the changed lights reach"), std::string::npos)
            << injected.detail;
        EXPECT_TRUE(p.decision(filter).ran);
        EXPECT_EQ(p.decision("shadow_maps").detail,
                  "1 of 2 lights' maps: the others did not change");
        const Image boxed = p.readImage();
        EXPECT_FALSE(bitIdentical(boxed, before)) << "the light moved";
        // The same frame with the whole volume re-injected and re-filtered.
        p.options().skipUnneeded = false;
        p.markLightsChanged();
        p.renderFrame();
        EXPECT_TRUE(p.decision(inject).detail.empty());
        EXPECT_TRUE(p.decision("shadow_maps").detail.empty()) << "every map drawn";
        EXPECT_TRUE(bitIdentical(boxed, p.readImage()));
        // A light that reaches everywhere (the ceiling's, no range) re-injects everything.
        p.options().skipUnneeded = true;
        p.scene().lights[0].intensity *= 1.5f;
        p.markLightsChanged();
        p.renderFrame();
        EXPECT_TRUE(p.decision(inject).ran);
        EXPECT_TRUE(p.decision(inject).detail.empty());
        // Marked as changed, but no light differs: nothing to inject.
        p.markLightsChanged();
        p.renderFrame();
        EXPECT_FALSE(p.decision(inject).ran);
        EXPECT_EQ(describe(p.decision(inject).reason), "no light differs from the injected ones");
    }
}

TEST(StagePlan, CoarseLevelsAreFilteredOnlyWhereAConeCanReachThem) {
    const Scene scene = planScene();
    RenderOptions o = planOptions(VolumeKind::Dense, ConeTraceMode::Gi, true);
    o.cone.maxDistance = 0.2f;  // 0.2 of the volume: footprints of at most ~3.7 voxels
    RenderPipeline p(scene, o);
    p.renderFrame();
    const StageDecision& filtered = p.decision("mip_filter");
    EXPECT_TRUE(filtered.ran);
    EXPECT_NE(filtered.detail.find("no cone reads a coarser one"), std::string::npos)
        << filtered.detail;
    RenderOptions full = o;
    full.skipUnneeded = false;
    EXPECT_TRUE(bitIdentical(p.readImage(), renderOnce(scene, full)));
    // Cones that reach further: the missing levels are filtered, nothing is re-injected.
    p.options().cone.maxDistance = 1.0f;
    p.renderFrame();
    EXPECT_FALSE(p.decision("inject_light").ran);
    EXPECT_TRUE(p.decision("mip_filter").ran);
    full.cone.maxDistance = 1.0f;
    EXPECT_TRUE(bitIdentical(p.readImage(), renderOnce(scene, full)));
}

TEST(StagePlan, ACornellBoxReportListsEveryStageAndWhatItLeftOut) {
    RenderOptions o = planOptions(VolumeKind::Octree, ConeTraceMode::Gi, true);
    RenderPipeline p(makeCornellBox(), o);
    p.renderFrame();
    const nlohmann::json r = p.report();
    std::vector<std::string> stages;
    for (const nlohmann::json& d : r["stage_plan"]) {
        stages.push_back(d["stage"]);
        if (!d["ran"].get<bool>()) {
            EXPECT_FALSE(d["reason"].get<std::string>().empty()) << d["stage"];
        }
    }
    for (const char* stage :
         {"voxelize_fragments", "octree_build", "octree_leaves", "octree_cells", "shadow_maps",
          "octree_inject", "octree_filter", "direct_light", "shadow_map_lookups", "shadow_cones",
          "diffuse_cones", "specular_cone", "emission", "gbuffer", "cone_trace", "indirect_filter"})
        EXPECT_NE(std::find(stages.begin(), stages.end(), stage), stages.end()) << stage;
    // The box's materials are diffuse and its light surface emits only in the image.
    EXPECT_FALSE(p.decision("specular_cone").ran);
    ASSERT_FALSE(r["memory_left_out"].empty());
    EXPECT_EQ(r["memory_left_out"][0]["structure"], "emission_voxels");
    EXPECT_GT(r["memory_left_out"][0]["bytes"].get<std::size_t>(), 0u);
}
