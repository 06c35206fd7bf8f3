// Stage octree_inject: the leaves' radiance against the dense injection of the same scene and
// grid (VoxelizeStage + InjectLightStage; the Cornell box, whose ceiling spot needs a cube map
// and whose ceiling quad is emissive), after a light move, with emission only, and filtered up
// the octree (OctreeFilterStage) against the dense isotropic mip chain (MipFilterStage).
//
// Tolerance (rel, per channel): |octree - dense| <= (d + 2) * (2^-10 * |x| + 2^-24), x the larger
// magnitude, d the levels above the leaves (0 for the leaves). Why: both paths shade with the
// same code (shaders/include/voxel_lighting.glsl) in fp32; the dense path stores RGBA16F, which
// llvmpipe rounds toward zero (up to one half spacing, <= 2^-10 relative), and its emission and
// normal inputs were RGBA16F too (the leaves' are full floats): one spacing each. Every dense mip
// level rounds again (one more spacing per level; premultiplied values are >= 0, so the mean of
// relative errors stays relative). 2^-24 covers fp16 subnormals. Plus, on rgb, the one input
// rounding that grazing light amplifies: the dense RGBA16F normal against the leaf's float one
// (normalInputBounds, 2 |dn| / (n.l) of the value; 0 on axis-aligned walls, observed ~0.9% on
// the blocks' sides the spot grazes), averaged down the levels. A real error (a wrong cell, a
// missing light, a shadow where there is none) is orders of magnitude larger.
#include "gpu/octree/octree_inject.hpp"
#include "core/grid/voxel_grid_map.hpp"
#include "core/reference/cpu_octree_bricks.hpp"
#include "core/reference/packed_attributes.hpp"
#include "core/scene/cornell_box.hpp"
#include "gl_test_environment.hpp"
#include "gpu/dense/inject_light.hpp"
#include "gpu/dense/mip_filter.hpp"
#include "gpu/octree/octree_build.hpp"
#include "gpu/octree/octree_cells.hpp"
#include "gpu/octree/octree_filter.hpp"
#include "gpu/octree/octree_leaves.hpp"
#include "gpu/octree/voxel_fragment_list.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/scene/shadow_map.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "octree_values_download.hpp"
#include "tests/test_scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

using namespace svogi;

namespace {

constexpr std::size_t kBudget = std::size_t(1) << 30;

/// The octree chain of tests/gpu/octree_pipeline_test.cpp and the dense path, on one scene.
struct Chain {
    Scene scene;
    VoxelGridMap grid;
    GpuScene gpuScene;
    VoxelFragmentListStage fragments;
    OctreeBuildStage build;
    // The sums kept: MovingTheLight... compares every leaf buffer before and after.
    OctreeLeavesStage leaves{OctreeLeavesOptions{.keepSums = true}};
    OctreeCellsStage cellStage;
    DenseVolume volume;  // with emission: the Cornell box has an emissive quad
    std::vector<OctreeNodeCell> cells;

    Chain(const Scene& s, int n)
        : scene(s),
          grid(VoxelGridMap::around(s.bounds(), n)),
          gpuScene(s),
          volume(DenseVolume::allocate(grid, true, kBudget)) {
        fragments.run(gpuScene, grid);
        build.run(fragments.fragments(), fragments.fragmentCount(), fragments.wordsPerFragment(),
                  n);
        leaves.run(fragments.fragments(), fragments.fragmentCount(), fragments.wordsPerFragment(),
                   build, fragments.emissionUnit());
        cellStage.run(build);
        VoxelizeStage voxelize;
        voxelize.run(gpuScene, volume);
        const auto pool = build.nodePool().downloadValues<std::uint32_t>(0, build.tileCount() * 8u);
        cells = octreeNodeCells(pool, build.levelCount());
    }

    int n() const { return grid.resolution(); }
    std::size_t texel(const glm::uvec3& c, int size) const {
        return c.x + std::size_t(size) * (c.y + std::size_t(size) * c.z);
    }
};

bool close(float a, float b, int levelsAbove, float inputBound) {
    const float x = std::max(std::abs(a), std::abs(b));
    return std::abs(a - b) <=
           float(levelsAbove + 2) * (std::ldexp(x, -10) + std::ldexp(1.0f, -24)) + inputBound;
}

/// The leaves' packed normals and emission, decoded (core/reference/packed_attributes.hpp).
std::vector<glm::vec4> leafNormals(const OctreeLeavesStage& leaves) {
    std::vector<glm::vec4> result;
    for (std::uint32_t word : leaves.normal().downloadValues<std::uint32_t>(0, leaves.leafCount()))
        result.push_back(unpackLeafNormal(word));
    return result;
}

std::vector<glm::vec4> leafEmissions(const OctreeLeavesStage& leaves) {
    const auto words =
        leaves.emission().downloadValues<std::uint32_t>(0, 2 * std::size_t(leaves.leafCount()));
    std::vector<glm::vec4> result;
    for (std::size_t i = 0; i + 1 < words.size(); i += 2)
        result.emplace_back(unpackLeafEmission(words[i], words[i + 1]), 0.0f);
    return result;
}

/// Per dense texel (level 0), the bound on |octree - dense| that comes from the dense path's
/// RGBA16F normal: the leaf's unit normal n and the dense texel's n' differ by dn = |n - n'|
/// (up to ~2^-10 on tilted faces), which changes n.l by up to dn, i.e. L relatively by
/// dn / (n.l): large on faces the light grazes. Twice that (the shadow lookup point moves by
/// dn voxels too) times the texel's value; 0 where the normal is exact (axis-aligned walls).
std::vector<float> normalInputBounds(const Chain& c, const glm::vec3& lightPosition,
                                     const std::vector<glm::vec4>& dense) {
    const int n = c.n();
    const auto denseNormal = c.volume.normal.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);
    const auto leafNormal = leafNormals(c.leaves);
    std::vector<float> bound(dense.size(), 0.0f);
    for (std::uint32_t leaf = 0; leaf < c.leaves.leafCount(); ++leaf) {
        const glm::uvec3 cell = c.cells[c.leaves.firstLeafNode() + leaf].cell;
        const std::size_t t = c.texel(cell, n);
        const glm::vec3 a(leafNormal[leaf]), b(denseNormal[t]);
        if (glm::length(a) == 0.0f || glm::length(b) == 0.0f)
            continue;
        const float dn = glm::length(glm::normalize(a) - glm::normalize(b));
        const glm::vec3 p = glm::vec3(c.grid.voxelCenter(glm::ivec3(cell)));
        const float cosTheta = glm::dot(glm::normalize(a), glm::normalize(lightPosition - p));
        if (dn > 0.0f)
            bound[t] = 2.0f * dn / std::max(cosTheta, 1e-3f) *
                       std::max({dense[t].r, dense[t].g, dense[t].b});
    }
    return bound;
}

/// Every leaf's radiance equals the dense level 0 texel of its cell; every cell without a leaf
/// is 0 in the dense volume. Returns the leaves with opacity > 0 (so that tests see work).
std::size_t expectLeavesMatchDense(const Chain& c, const OctreeInjectStage& inject,
                                   const glm::vec3& lightPosition) {
    const int n = c.n();
    const auto dense = c.volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);
    const auto bound = normalInputBounds(c, lightPosition, dense);
    const auto radiance = test::downloadLeafRadiance(inject.radiance(), c.leaves.leafCount());
    const std::uint32_t first = c.leaves.firstLeafNode();
    std::vector<bool> covered(dense.size(), false);
    std::size_t errors = 0, occupied = 0, lit = 0;
    for (std::uint32_t leaf = 0; leaf < c.leaves.leafCount(); ++leaf) {
        const OctreeNodeCell& nc = c.cells[first + leaf];
        if (nc.level != c.build.levelCount() - 1) {  // ASSERT_* needs a void function
            ADD_FAILURE() << "leaf " << leaf << " is not at the leaf level";
            return 0;
        }
        const std::size_t t = c.texel(nc.cell, n);
        covered[t] = true;
        const glm::vec4 expected = dense[t];
        const glm::vec4 got = radiance[leaf];
        occupied += got.a > 0.0f ? 1 : 0;
        lit += got.r > 0.0f ? 1 : 0;
        for (int k = 0; k < 4; ++k)
            if (!close(got[k], expected[k], 0, k < 3 ? bound[t] : 0.0f) && ++errors <= 5)
                ADD_FAILURE() << "N " << n << " leaf " << leaf << " cell " << nc.cell.x << ","
                              << nc.cell.y << "," << nc.cell.z << " channel " << k << ": " << got[k]
                              << " vs dense " << expected[k];
    }
    std::size_t strays = 0;
    for (std::size_t t = 0; t < dense.size(); ++t)
        if (!covered[t] && dense[t] != glm::vec4(0.0f))
            ++strays;
    EXPECT_EQ(errors, 0u);
    EXPECT_EQ(strays, 0u) << "dense texels with radiance but no leaf";
    EXPECT_GT(lit, occupied / 4) << "the light should reach many leaves";
    return occupied;
}

struct AttributeBytes {
    std::vector<std::uint32_t> sums, albedo, normal, emission;

    explicit AttributeBytes(const OctreeLeavesStage& l)
        : sums(
              l.sums().downloadValues<std::uint32_t>(0, std::size_t(l.leafCount()) * l.sumWords())),
          albedo(l.albedo().downloadValues<std::uint32_t>(0, l.leafCount())),
          normal(l.normal().downloadValues<std::uint32_t>(0, l.leafCount())),
          emission(l.hasEmission() ? l.emission().downloadValues<std::uint32_t>(
                                         0, 2 * std::size_t(l.leafCount()))
                                   : std::vector<std::uint32_t>{}) {}

    bool operator==(const AttributeBytes& o) const {
        const auto same = [](const auto& a, const auto& b) {
            return a.size() == b.size() &&
                   (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
        };
        return same(sums, o.sums) && same(albedo, o.albedo) && same(normal, o.normal) &&
               same(emission, o.emission);
    }
};

void expectSceneLightMatchesDense(int n) {
    Chain c(test::cornellBoxWithVoxelEmission(), n);
    ASSERT_TRUE(c.leaves.hasEmission());
    ShadowMapStage shadows;
    shadows.run(c.scene, c.gpuScene);
    ASSERT_GT(shadows.cubeMapCount(), 0) << "the ceiling spot (90 deg) should need a cube map";
    InjectLightStage dense;
    dense.run(c.volume, shadows);
    OctreeInjectStage inject;
    GpuTimer timer;
    inject.run(c.build, c.cellStage, c.leaves, c.grid, shadows, &timer);
    EXPECT_GE(inject.bytes(), std::size_t(c.leaves.leafCount()) * SVOGI_LEAF_RADIANCE_BYTES);
    timer.collect(true);
    const auto timings = timer.results();
    EXPECT_TRUE(std::any_of(timings.begin(), timings.end(),
                            [](const StageTiming& t) { return t.stage == "octree_inject"; }));
    EXPECT_GT(expectLeavesMatchDense(c, inject, c.scene.lights.at(0).position), 0u);
}

}  // namespace

TEST(OctreeInject, CornellBoxLeavesEqualTheDenseInjection) {
    expectSceneLightMatchesDense(32);
    expectSceneLightMatchesDense(64);
}

TEST(OctreeInject, MovingTheLightReinjectsWithoutTouchingTheLeaves) {
    for (const int n : {32, 64}) {
        Chain c(test::cornellBoxWithVoxelEmission(), n);
        ShadowMapStage shadows;
        shadows.run(c.scene, c.gpuScene);
        InjectLightStage dense;
        OctreeInjectStage inject;
        inject.run(c.build, c.cellStage, c.leaves, c.grid, shadows);
        const auto before = test::downloadLeafRadiance(inject.radiance(), c.leaves.leafCount());
        const AttributeBytes attributesBefore(c.leaves);

        // The light moves (towards the red wall and down), the geometry does not: new shadow
        // maps and a new injection on both paths, no voxelization and no leaf pass.
        Scene moved = c.scene;
        ASSERT_FALSE(moved.lights.empty());
        moved.lights[0].position += glm::vec3(-0.15f, -0.2f, 0.1f);
        shadows.run(moved, c.gpuScene);
        dense.run(c.volume, shadows);
        inject.run(c.build, c.cellStage, c.leaves, c.grid, shadows);
        expectLeavesMatchDense(c, inject, moved.lights[0].position);

        const auto after = test::downloadLeafRadiance(inject.radiance(), c.leaves.leafCount());
        std::size_t changed = 0;
        for (std::size_t i = 0; i < after.size(); ++i)
            changed += after[i] != before[i] ? 1 : 0;
        EXPECT_GT(changed, after.size() / 10) << "N " << n;
        EXPECT_TRUE(AttributeBytes(c.leaves) == attributesBefore) << "N " << n;
    }
}

TEST(OctreeInject, WithoutLightsOnlyEmissionIsInjected) {
    Chain c(test::cornellBoxWithVoxelEmission(), 32);
    OctreeInjectStage inject;
    inject.run(c.build, c.cellStage, c.leaves, c.grid, std::span<const GpuLight>(), nullptr);
    const std::uint32_t count = c.leaves.leafCount();
    const auto radiance = test::downloadLeafRadiance(inject.radiance(), count);
    const auto albedo = c.leaves.albedo().downloadValues<std::uint32_t>(0, count);
    const auto emission = leafEmissions(c.leaves);
    std::size_t errors = 0, emissive = 0;
    for (std::uint32_t leaf = 0; leaf < count; ++leaf) {
        const float opacity = float(albedo[leaf] >> 24) / 255.0f;
        const glm::vec4 expected = opacity > 0.0f
                                       ? glm::vec4(glm::vec3(emission[leaf]) * opacity, opacity)
                                       : glm::vec4(0.0f);
        emissive += expected.r > 0.0f ? 1 : 0;
        // fp32 on both sides; 1e-6 relative for the shader's x / 255 (maybe x * (1 / 255)).
        for (int k = 0; k < 4; ++k)
            if (!(std::abs(radiance[leaf][k] - expected[k]) <= 1e-6f * std::abs(expected[k])) &&
                ++errors <= 5)
                ADD_FAILURE() << "leaf " << leaf << " channel " << k << ": " << radiance[leaf][k]
                              << " vs " << expected[k];
    }
    EXPECT_EQ(errors, 0u);
    EXPECT_GT(emissive, 0u) << "the ceiling light's quad is emissive";
}

TEST(OctreeInject, FilteredRadianceEqualsTheDenseMipChain) {
    for (const int n : {32, 64}) {
        Chain c(test::cornellBoxWithVoxelEmission(), n);
        ShadowMapStage shadows;
        shadows.run(c.scene, c.gpuScene);
        InjectLightStage dense;
        dense.run(c.volume, shadows);
        MipFilterStage mip(MipFilterOptions{.lastLevel = -1, .anisotropic = false});
        mip.run(c.volume);
        OctreeInjectStage inject;
        inject.run(c.build, c.cellStage, c.leaves, c.grid, shadows);
        OctreeFilterStage filter(OctreeFilterOptions{.keepValues = true});
        filter.run(c.build, c.cellStage, inject.radiance());

        const int levels = c.build.levelCount();
        ASSERT_EQ(levels, c.volume.levels());
        std::vector<std::vector<glm::vec4>> chain;
        for (int l = 0; l < levels; ++l)
            chain.push_back(c.volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, l));
        // The normal-input bounds, averaged down the levels as the values are (a mean's error
        // is at most the mean of its children's).
        std::vector<std::vector<float>> bounds{
            normalInputBounds(c, c.scene.lights.at(0).position, chain[0])};
        for (int l = 1, size = n / 2; l < levels; ++l, size /= 2) {
            std::vector<float> next(std::size_t(size) * size * size, 0.0f);
            for (int z = 0; z < size; ++z)
                for (int y = 0; y < size; ++y)
                    for (int x = 0; x < size; ++x)
                        for (int o = 0; o < 8; ++o) {
                            const glm::uvec3 child(2 * x + (o & 1), 2 * y + ((o >> 1) & 1),
                                                   2 * z + (o >> 2));
                            next[c.texel(glm::uvec3(x, y, z), size)] +=
                                bounds.back()[c.texel(child, 2 * size)] / 8.0f;
                        }
            bounds.push_back(std::move(next));
        }
        const std::vector<std::uint32_t> pool =
            c.build.nodePool().downloadValues<std::uint32_t>(0, c.cells.size());
        const auto values = test::octreeValuesPerNode(
            c.build, filter, pool,
            test::downloadLeafRadiance(inject.radiance(), inject.leafCount()));
        std::vector<std::size_t> errors(std::size_t(levels), 0), nodes(std::size_t(levels), 0);
        for (std::uint32_t node = 0; node < c.cells.size(); ++node) {
            const int level = c.cells[node].level;
            if (level < 0)
                continue;
            const int above = levels - 1 - level;  // dense mip level
            const std::size_t t = c.texel(c.cells[node].cell, 1 << level);
            const glm::vec4 expected = chain[std::size_t(above)][t];
            const float bound = bounds[std::size_t(above)][t];
            ++nodes[std::size_t(level)];
            for (int k = 0; k < 4; ++k)
                if (!close(values[node][k], expected[k], above, k < 3 ? bound : 0.0f) &&
                    ++errors[std::size_t(level)] <= 3)
                    ADD_FAILURE() << "N " << n << " node " << node << " level " << level
                                  << " channel " << k << ": " << values[node][k] << " vs dense "
                                  << expected[k];
        }
        for (int l = 0; l < levels; ++l) {
            EXPECT_EQ(errors[std::size_t(l)], 0u) << "N " << n << " level " << l;
            EXPECT_GT(nodes[std::size_t(l)], 0u) << "N " << n << " level " << l;
        }
    }
}
