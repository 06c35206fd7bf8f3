// The renderer over the sparse voxel octree: the Cornell box traced through the octree against
// the same frame through the isotropic dense volume, the octree's stage plan, and the memory
// of the bunny in its box (octree against dense at the same resolution).
#include "core/compare/image_metrics.hpp"
#include "core/error.hpp"
#include "core/io/image.hpp"
#include "core/scene/cornell_box.hpp"
#include "core/scene/scene_lighting.hpp"
#include "gl_test_environment.hpp"
#include "gpu/dense/dense_frame_volume.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/octree/octree_inject.hpp"
#include "gpu/octree/octree_volume.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "tests/test_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>

using namespace svogi;

namespace {

// The resolution of the memory claim (a few seconds on llvmpipe).
constexpr int kMemoryTestResolution = 256;

RenderOptions cornellOptions(VolumeKind volume, ConeTraceMode mode, bool anisotropic) {
    RenderOptions o;
    o.volume = volume;
    o.resolution = 64;
    o.width = o.height = 128;
    o.shadow.resolution = 256;
    o.cone.mode = mode;
    // Both volumes with the same filtering.
    o.mip.anisotropic = anisotropic;
    return o;
}

Image renderCornell(VolumeKind volume, ConeTraceMode mode, bool anisotropic = false) {
    RenderPipeline p(makeCornellBox(), cornellOptions(volume, mode, anisotropic));
    p.renderFrame();
    return p.readImage();
}

// Mean over pixels and the three channels.
double meanRadiance(const Image& image) {
    const glm::dvec3 m = svogi::meanRgb(image);
    return (m.r + m.g + m.b) / 3.0;
}

// Octree against dense in one mode and filtering: both finite and lit, and the RMSE below
// `maxRmse` (absolute) and below `maxRelative` times the dense frame's mean.
void expectOctreeMatchesDense(ConeTraceMode mode, double maxRmse, bool anisotropic = false,
                              double maxRelative = 1.0) {
    const Image octree = renderCornell(VolumeKind::Octree, mode, anisotropic);
    const Image dense = renderCornell(VolumeKind::Dense, mode, anisotropic);
    ASSERT_TRUE(octree.isFinite());
    ASSERT_TRUE(dense.isFinite());
    const double mean = meanRadiance(dense);
    EXPECT_GT(mean, 1e-3) << "the dense frame is black";
    EXPECT_GT(meanRadiance(octree), 1e-3) << "the octree frame is black";
    const double e = rmse(octree, dense);
    std::printf(
        "mode %s, %s: rmse octree vs dense %.5f (%.2f%% of the mean), dense mean %.5f, "
        "octree mean %.5f\n",
        toString(mode), anisotropic ? "anisotropic" : "isotropic", e, 100.0 * e / mean, mean,
        meanRadiance(octree));
    ::testing::Test::RecordProperty(std::string("rmse_") + toString(mode), std::to_string(e));
    ::testing::Test::RecordProperty(std::string("dense_mean_") + toString(mode),
                                    std::to_string(mean));
    EXPECT_LT(e, maxRmse) << "mode " << toString(mode) << ", dense mean " << mean;
    EXPECT_LT(e, maxRelative * mean) << "mode " << toString(mode) << ", dense mean " << mean;
}

bool ran(const RenderPipeline& p, const std::string& stage) {
    for (const StageDecision& d : p.stagePlan())
        if (d.stage == stage)
            return d.ran;
    ADD_FAILURE() << "no decision for " << stage;
    return false;
}

}  // namespace

// Bounds: about twice the RMSE measured on llvmpipe (Mesa 22, 64^3, 128x128), stated per mode
// with the dense frame's mean: gi 0.00160 (mean 0.0970), direct 0.00158 (mean 0.0888),
// indirect 0.00025 (mean 0.0082): a few percent of the mean. Leaves equal the dense voxels and
// bricks the dense trilinear levels, so what differs is the sampling between levels and at node
// borders.
TEST(OctreeRender, CornellBoxGiMatchesTheDenseVolume) {
    expectOctreeMatchesDense(ConeTraceMode::Gi, 0.0035);
}

TEST(OctreeRender, CornellBoxDirectMatchesTheDenseVolume) {
    expectOctreeMatchesDense(ConeTraceMode::Direct, 0.0035);
}

TEST(OctreeRender, CornellBoxIndirectMatchesTheDenseVolume) {
    expectOctreeMatchesDense(ConeTraceMode::Indirect, 0.0005);
}

// Anisotropic (step 6): the octree's directional bricks against the dense directional mips,
// within the target of 2% of the image mean (issue 11; measured on llvmpipe at 64^3, 128x128:
// see the test's printed line).
TEST(OctreeRender, AnisotropicCornellBoxGiMatchesTheDenseVolume) {
    expectOctreeMatchesDense(ConeTraceMode::Gi, 1.0, true, 0.02);
}

TEST(OctreeRender, AnisotropicCornellBoxDirectMatchesTheDenseVolume) {
    expectOctreeMatchesDense(ConeTraceMode::Direct, 1.0, true, 0.02);
}

TEST(OctreeRender, AnisotropicCornellBoxIndirectMatchesTheDenseVolume) {
    expectOctreeMatchesDense(ConeTraceMode::Indirect, 1.0, true, 0.02);
}

TEST(OctreeRender, StagePlanRunsOnlyWhatChanged) {
    RenderOptions o = cornellOptions(VolumeKind::Octree, ConeTraceMode::Gi, false);
    o.resolution = 32;
    o.width = o.height = 32;
    RenderPipeline p(makeCornellBox(), o);
    const char* staticStages[] = {"voxelize_fragments", "octree_build", "octree_leaves",
                                  "octree_cells"};
    p.renderFrame();
    for (const char* stage : staticStages)
        EXPECT_TRUE(ran(p, stage)) << stage;
    EXPECT_TRUE(ran(p, "shadow_maps"));
    EXPECT_TRUE(ran(p, "octree_inject"));
    EXPECT_TRUE(ran(p, "octree_filter"));
    EXPECT_TRUE(ran(p, "cone_trace"));
    const Image first = p.readImage();

    p.renderFrame();  // nothing changed
    for (const char* stage : staticStages)
        EXPECT_FALSE(ran(p, stage)) << stage;
    EXPECT_FALSE(ran(p, "shadow_maps"));
    EXPECT_FALSE(ran(p, "octree_inject"));
    EXPECT_FALSE(ran(p, "octree_filter"));
    EXPECT_TRUE(ran(p, "cone_trace"));
    EXPECT_EQ(rmse(p.readImage(), first), 0.0);

    p.scene().lights[0].position.x -= 0.15f;  // move the ceiling light
    p.markLightsChanged();
    p.renderFrame();
    for (const char* stage : staticStages)
        EXPECT_FALSE(ran(p, stage)) << stage;
    EXPECT_TRUE(ran(p, "shadow_maps"));
    EXPECT_TRUE(ran(p, "octree_inject"));
    EXPECT_TRUE(ran(p, "octree_filter"));
    EXPECT_GT(rmse(p.readImage(), first), 1e-4);
    EXPECT_EQ(p.report()["volume"]["kind"], "octree");
    EXPECT_THROW(denseVolumeOf(p.frameVolume()), Error);
}

// The octree's point: the bunny in its box takes less memory as an octree than as the dense
// volume of the same resolution and filtering. The static part plus the filter of the
// emission-only radiance is every structure the octree path holds (lights change only the
// values), the fragment list included. Bounds: about 1.25 times the shares measured at 256^3
// with the compact layout (0.20 isotropic, 0.28 anisotropic on llvmpipe, Mesa 22).
TEST(OctreeRender, BunnyInTheBoxOctreeIsSmallerThanTheDenseVolume) {
    const std::filesystem::path bunny = test::testMeshPath("bunny00");
    SVOGI_SKIP_IF_MISSING_DATA(bunny);
    CornellBoxOptions box;
    box.blocks = false;
    box.inserts.push_back({.path = bunny});
    const Scene scene = makeCornellBox(box);
    const int resolution = kMemoryTestResolution;
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), resolution);
    const GpuScene gpuScene(scene);
    for (const bool anisotropic : {false, true}) {
        OctreeVolume volume(grid, OctreeVolumeOptions{.anisotropic = anisotropic});
        volume.build(gpuScene);
        OctreeInjectStage inject;
        inject.run(volume.octree(), volume.cells(), volume.leaves(), volume.grid(),
                   std::span<const GpuLight>(), nullptr);
        volume.filter(inject.radiance());

        const nlohmann::json r = volume.report();
        const std::size_t octreeBytes = volume.bytes() + inject.bytes();
        // The box's light quad carries no voxel emission, so the dense volume has no emission
        // texture either.
        const std::size_t dense =
            denseVolumeBytes(resolution, hasVoxelEmission(scene), anisotropic);
        EXPECT_EQ(r["dense_bytes_same_resolution"][anisotropic ? "anisotropic" : "isotropic"]
                      .get<std::size_t>(),
                  dense);
        const double share = double(octreeBytes) / double(dense);
        std::printf(
            "bunny in box at %d^3, %s: octree %zu bytes (radiance included), dense %zu: "
            "%.3f\n%s\n",
            resolution, anisotropic ? "anisotropic" : "isotropic", octreeBytes, dense, share,
            r["bytes"].dump().c_str());
        RecordProperty(anisotropic ? "anisotropic_share" : "isotropic_share",
                       std::to_string(share));
        EXPECT_LT(share, anisotropic ? 0.35 : 0.25);
    }
}

namespace {

// The bunny in the Cornell box through the anisotropic octree, counting the cone samples.
RenderPipeline bunnyPipeline(ConeTraceMode mode) {
    const std::filesystem::path bunny = test::testMeshPath("bunny00");
    CornellBoxOptions box;
    if (std::filesystem::exists(bunny)) {
        box.blocks = false;
        box.inserts.push_back({.path = bunny});
    }
    RenderOptions o = cornellOptions(VolumeKind::Octree, mode, true);
    o.cone.countSamples = true;
    return RenderPipeline(makeCornellBox(box), o);
}

}  // namespace

// Empty-space skipping leaves out only samples that read exactly 0 (cone_tracing.glsl), so the
// frame is bit-identical to the plain march (diffuse, shadow and occlusion cones); and it does
// skip (7.7% of the samples here, 64^3: wide cones soon have footprints larger than the empty
// nodes; the share is printed).
TEST(OctreeRender, EmptySpaceSkippingIsBitIdenticalToThePlainDescent) {
    for (ConeTraceMode mode : {ConeTraceMode::Gi, ConeTraceMode::Direct, ConeTraceMode::Ao}) {
        // One pipeline, so that both frames read the same octree (two builds allocate bricks
        // in other pool positions, which moves the filter's weights by rounding).
        RenderPipeline p = bunnyPipeline(mode);
        // The shadow cones, not the shadow maps: the direct mode then traces cones too.
        p.options().cone.directShadows = DirectShadows::Cones;
        p.options().cone.emptySpaceSkipping = false;
        p.renderFrame();
        const Image a = p.readImage();
        const ConeTraceStage::SampleCounts plain = p.coneTrace().sampleCounts();
        p.options().cone.emptySpaceSkipping = true;
        p.renderFrame();
        const Image b = p.readImage();
        const ConeTraceStage::SampleCounts skipping = p.coneTrace().sampleCounts();
        ASSERT_TRUE(a.isFinite());
        EXPECT_GT(meanRadiance(a), 1e-3) << toString(mode);
        EXPECT_TRUE(a.pixels() == b.pixels()) << toString(mode) << ": rmse " << rmse(a, b);
        EXPECT_EQ(plain.skipped, 0u);
        EXPECT_GT(plain.taken, 0u);
        // The same sample positions: taken plus skipped is the plain march's count.
        EXPECT_EQ(skipping.taken + skipping.skipped, plain.taken) << toString(mode);
        EXPECT_GT(skipping.skipped, plain.taken / 100) << toString(mode);
        std::printf("mode %s: %llu samples, %llu (%.1f%%) skipped\n", toString(mode),
                    static_cast<unsigned long long>(plain.taken),
                    static_cast<unsigned long long>(skipping.skipped),
                    100.0 * double(skipping.skipped) / double(plain.taken));
    }
}
