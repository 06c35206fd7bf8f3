// Issue 14's faint emitter: a material emitting 1e-4 W/(m^2 sr) keeps that radiance through
// the voxelizer's fixed-point sums (core/reference/cpu_voxelizer.hpp voxelEmissionUnit: the unit
// follows the scene's brightest emitter, 2^-44 here) in both volumes, to the fp16 the voxels store
// (2^-11 relative), not merely a finite image.
#include "core/reference/packed_attributes.hpp"
#include "gl_test_environment.hpp"
#include "gpu/dense/dense_frame_volume.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/octree/octree_frame_volume.hpp"
#include "gpu/octree/octree_volume.hpp"
#include "test_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace svogi;

namespace {

constexpr float kFaint = 1e-4f;

Scene faintEmitter() {
    Scene s;
    s.name = "faint";
    s.materials.push_back({.name = "faint",
                           .baseColorFactor = {0.5f, 0.5f, 0.5f, 1.0f},
                           .emissiveFactor = {kFaint, kFaint, kFaint}});
    test::addQuad(s, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}, {0, 1, 0}, 0);
    s.cameras.push_back({.name = "above", .position = {0, 2, 1}, .target = {0, 0, 0}});
    return s;
}

RenderOptions options(VolumeKind volume) {
    RenderOptions o;
    o.volume = volume;
    o.resolution = 16;
    o.width = o.height = 16;
    o.shadow.resolution = 64;
    return o;
}

}  // namespace

TEST(FaintEmission, A1eMinus4EmitterKeepsItsRadianceInTheDenseVoxels) {
    RenderPipeline p(faintEmitter(), options(VolumeKind::Dense));
    p.renderFrame();
    const std::vector<std::uint16_t> raw =
        denseVolumeOf(p.frameVolume())
            .emission.downloadValues<std::uint16_t>(GL_RGBA, GL_HALF_FLOAT);
    int emitting = 0;
    for (std::size_t i = 0; i + 3 < raw.size(); i += 4) {
        const float e = halfBitsToFloat(raw[i]);
        if (e == 0.0f)
            continue;
        ++emitting;
        ASSERT_NEAR(e, kFaint, kFaint / 1024.0f) << "voxel " << i / 4;
    }
    EXPECT_GT(emitting, 100);
}

TEST(FaintEmission, A1eMinus4EmitterKeepsItsRadianceInTheOctreeLeaves) {
    RenderPipeline p(faintEmitter(), options(VolumeKind::Octree));
    p.renderFrame();
    const OctreeLeavesStage& leaves = octreeOf(p.frameVolume()).leaves();
    ASSERT_TRUE(leaves.hasEmission());
    const std::vector<std::uint32_t> words =
        leaves.emission().downloadValues<std::uint32_t>(0, 2 * leaves.leafCount());
    int emitting = 0;
    for (std::size_t i = 0; i + 1 < words.size(); i += 2) {
        const glm::vec3 e = unpackLeafEmission(words[i], words[i + 1]);
        if (e.x == 0.0f)
            continue;
        ++emitting;
        ASSERT_NEAR(e.x, kFaint, kFaint / 1024.0f) << "leaf " << i / 2;
    }
    EXPECT_GT(emitting, 100);
}
