// Temporal accumulation of the diffuse gather (ConeTraceOptions::temporalHistory,
// gpu/frame/indirect_filter.hpp, docs/cone_model.md section 7): a still frame is unchanged bit
// for bit, and the light on static geometry beside a block moved in 1/8-voxel steps goes back
// and forth less and changes by smaller steps (core/compare/motion_metrics, issue 26).
#include "core/compare/motion_metrics.hpp"
#include "core/grid/voxel_grid_map.hpp"
#include "core/io/image.hpp"
#include "core/scene/cornell_box.hpp"
#include "core/scene/dynamic_objects.hpp"
#include "gl_test_environment.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "small_frame.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

using namespace svogi;

namespace {

RenderOptions options(VolumeKind volume, float history) {
    RenderOptions o = test::frameOptions(volume, 32, 64, ConeTraceMode::Indirect);
    o.cone.temporalHistory = history;
    return o;
}

double maxDifference(const Image& a, const Image& b) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        const glm::vec4 d = glm::abs(a.pixels()[i] - b.pixels()[i]);
        worst = std::max({worst, double(d.x), double(d.y), double(d.z)});
    }
    return worst;
}

// The Cornell box's short block moved along x by 2 voxels in 16 steps of 1/8 voxel, one frame
// each (the bench's motion rows, bench/README.md, at 32^3 and 64x64).
MotionMetrics measure(VolumeKind volume, float history) {
    Scene scene = makeCornellBox();
    const std::vector<std::string> names = {"short_block"};
    markDynamicMeshes(scene, names);
    const std::size_t block = dynamicMeshIndices(scene).at(0);
    RenderOptions o = options(volume, history);
    const double voxel = VoxelGridMap::around(scene.bounds(), o.resolution).voxelSize();
    o.gridBounds = scene.bounds();  // the block stays inside the box: the grid does not change
    RenderPipeline p(scene, o);
    constexpr int kSteps = 16;
    const float step = static_cast<float>(voxel / 8.0);
    Bounds3f swept = scene.meshes[block].bounds();
    std::vector<Image> frames;
    std::vector<MotionFrameGeometry> geometry;
    for (int k = 0; k <= kSteps; ++k) {
        p.setDynamicOffset({step * static_cast<float>(k), 0.0f, 0.0f});
        swept.expand(p.scene().meshes[block].bounds());
        p.renderFrame();
        frames.push_back(p.readImage());
        // The G-buffer's positions, top row first as the image.
        std::vector<glm::vec4> seen =
            p.gbuffer().position().downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
        std::vector<glm::vec4> flipped(seen.size());
        for (int y = 0; y < o.height; ++y)
            for (int x = 0; x < o.width; ++x)
                flipped[static_cast<std::size_t>(y * o.width + x)] =
                    seen[static_cast<std::size_t>((o.height - 1 - y) * o.width + x)];
        std::vector<glm::vec3> triangles;
        const Mesh& m = p.scene().meshes[block];
        for (const std::uint32_t v : m.indices)
            triangles.push_back(m.positions[v]);
        geometry.push_back({flipped, triangles});
    }
    return measureMotion(frames, staticGeometryMask(geometry, 1e-3 * voxel));
}

}  // namespace

// g + h (previous - g) is g where nothing changed: three still frames with history equal the
// frame without it, bit for bit (the dense volume: the octree's atomics may place bricks
// differently in a new pipeline).
TEST(TemporalAccumulation, AStillFrameIsUnchanged) {
    RenderPipeline plain(makeCornellBox(), options(VolumeKind::Dense, 0.0f));
    plain.renderFrame();
    const Image reference = plain.readImage();
    RenderPipeline accumulated(makeCornellBox(), options(VolumeKind::Dense, 0.875f));
    for (int frame = 0; frame < 3; ++frame) {
        accumulated.renderFrame();
        EXPECT_EQ(maxDifference(accumulated.readImage(), reference), 0.0) << "frame " << frame;
    }
    EXPECT_GT(accumulated.memoryBytes().value("indirect_filter_history", 0), 0);
}

// Measured on llvmpipe (octree, 32^3, 64x64): without history the path ratio is 1.92 and the
// 99th-percentile step 9.9% of the image mean (largest 110%); with h = 0.875, 1.09 and 3.1%
// (22%). The bench at 64^3 and 128x128: 2.06 and 4.1% against 1.09 and 1.3%. Bounds: a path
// ratio below 1.2 and under 0.7 of the one without history, a p99 step under half of it.
TEST(TemporalAccumulation, AMovingBlockChangesTheLightGradually) {
    const MotionMetrics off = measure(VolumeKind::Octree, 0.0f);
    const MotionMetrics on = measure(VolumeKind::Octree, 0.875f);
    ASSERT_TRUE(off.pathRatio && on.pathRatio) << off.note << " / " << on.note;
    std::printf("path ratio %.3f -> %.3f, p99 step %.4f -> %.4f, max %.3f -> %.3f\n",
                *off.pathRatio, *on.pathRatio, off.p99Step, on.p99Step, off.maxStep, on.maxStep);
    RecordProperty("path_ratio_without", std::to_string(*off.pathRatio));
    RecordProperty("path_ratio_with", std::to_string(*on.pathRatio));
    EXPECT_LT(*on.pathRatio, 1.2);
    EXPECT_LT(*on.pathRatio, 0.7 * *off.pathRatio);
    EXPECT_LT(on.p99Step, 0.5 * off.p99Step);
}
