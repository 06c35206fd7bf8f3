// The octree's sampling interface (shaders/include/octree_volume_sampling.glsl) against the
// dense one (dense_volume_sampling.glsl), both evaluated by the same test kernel
// (shaders/test/sample_volume.comp.glsl) on the same premultiplied leaf values: the dense
// volume's level 0 holds them at their cells and is mip-filtered isotropically; the octree
// filters them into node values and bricks.
#include "core/grid/voxel_grid_map.hpp"
#include "core/reference/brick_format.hpp"
#include "core/reference/cpu_octree_bricks.hpp"
#include "core/reference/volume_filter.hpp"
#include "core/reference/voxel_fragments.hpp"
#include "core/scene/cornell_box.hpp"
#include "gl_test_environment.hpp"
#include "gpu/dense/mip_filter.hpp"
#include "gpu/frame/cone_trace.hpp"
#include "gpu/octree/octree_build.hpp"
#include "gpu/octree/octree_cells.hpp"
#include "gpu/octree/octree_filter.hpp"
#include "gpu/octree/octree_leaves.hpp"
#include "gpu/octree/voxel_fragment_list.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/volume/volume_sampling.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "octree_values_download.hpp"

#include "shaders/shared/bindings.h"
#include "shaders/shared/octree_types.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace svogi;

namespace {

constexpr std::size_t kBudget = std::size_t(1) << 30;

std::size_t cellIndex(const glm::uvec3& c, int n) {
    return c.x + std::size_t(n) * (c.y + std::size_t(n) * c.z);
}

/// Both volumes of the same leaf values, and the CPU view needed to classify sample points.
struct Volumes {
    explicit Volumes(const VoxelGridMap& g, BrickFormat format = BrickFormat::Rgba16f)
        : grid(g),
          dense(DenseVolume::allocate(g, false, kBudget)),
          filter(OctreeFilterOptions{.brickFormat = format}) {}

    VoxelGridMap grid;
    DenseVolume dense;
    OctreeBuildStage build;
    OctreeCellsStage cells;
    OctreeFilterStage filter;
    std::vector<std::uint32_t> pool;
    std::vector<std::uint32_t> nodeBricks;
    /// The CPU mip chain of the dense level 0 (fp32, unrounded), for local magnitudes.
    std::vector<std::vector<glm::vec4>> chain;
};

/// Builds the octree of `fragments` and its neighbour links.
void buildOctree(Volumes& v, const GlBuffer& fragments, std::uint32_t count, std::uint32_t words) {
    v.build.run(fragments, count, words, v.grid.resolution());
    v.cells.run(v.build);
    v.pool = v.build.nodePool().downloadValues<std::uint32_t>(0, v.build.tileCount() * 8u);
    v.nodeBricks = v.cells.nodeBricks().downloadValues<std::uint32_t>(
        0, v.build.levelFirstNode()[std::size_t(v.build.levelCount() - 1)]);
}

/// Takes each leaf slot's value from `leafValue(slot, cell)` rounded to fp16 (so that the dense
/// RGBA16F level 0 stores it exactly) and makes both volumes from those values.
template <typename LeafValue>
void filterBoth(Volumes& v, LeafValue leafValue) {
    const int n = v.grid.resolution();
    const int levels = v.build.levelCount();
    const std::vector<OctreeNodeCell> cells = octreeNodeCells(v.pool, levels);
    const auto& first = v.build.levelFirstNode();
    const std::size_t leafLevel = std::size_t(levels - 1);
    std::vector<glm::vec4> leafValues;
    std::vector<glm::vec4> level0(std::size_t(n) * n * n, glm::vec4(0.0f));
    for (std::uint32_t node = first[leafLevel]; node < first[leafLevel + 1]; ++node)
        leafValues.push_back(leafValue(node - first[leafLevel], cells[node].cell));
    // Rounded to binary16, the leaves' format and the dense radiance texture's.
    const GlBuffer leafBuffer = test::leafValueBuffer(leafValues);
    for (std::uint32_t node = first[leafLevel]; node < first[leafLevel + 1]; ++node)
        level0[cellIndex(cells[node].cell, n)] = leafValues[node - first[leafLevel]];
    v.filter.run(v.build, v.cells, leafBuffer);

    v.dense.radiance.uploadValues(std::span<const glm::vec4>(level0), GL_RGBA, GL_FLOAT, 0);
    MipFilterStage(MipFilterOptions{.anisotropic = false}).run(v.dense);
    ASSERT_EQ(v.dense.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0), level0);
    v.chain = buildMipChain(level0, n);
}

/// The test kernel over `queries` (xyz world position, w level) with either volume bound.
std::vector<glm::vec4> sampleVolume(const Volumes& v, bool octree, bool fetchVoxel,
                                    const std::vector<glm::vec4>& queries) {
    ShaderProgram program = ShaderProgram::fromFiles(
        octree ? "test sample octree" : "test sample dense", {"test/sample_volume.comp.glsl"},
        {{octree ? "SVOGI_VOLUME_OCTREE" : "SVOGI_VOLUME_DENSE", "1"}});
    const GlBuffer queryBuffer =
        GlBuffer::fromValues("test_queries", std::span<const glm::vec4>(queries));
    std::vector<glm::vec4> zeros(queries.size(), glm::vec4(0.0f));
    const GlBuffer results =
        GlBuffer::fromValues("test_results", std::span<const glm::vec4>(zeros));
    // The grid's members as the tracers set them; the march's do not matter here.
    VolumeSamplingParams sampling =
        coneMarchParams(v.grid, v.build.levelCount(), 0.5f, false, false);
    program.setUniform("uQueryCount", static_cast<unsigned>(queries.size()));
    program.setUniform("uFetchVoxel", fetchVoxel ? 1 : 0);
    if (octree) {
        sampling.octreeLevelCount = v.build.levelCount();
        sampling.brickPoolBricks = v.filter.bricksPerAxis();
        // The isotropic bricks only: the directional pool stays unused.
        sampling.anisotropic = 0;
        sampling.directionalStride = 0;
        sampling.directionalBricks = 1;
        v.build.nodePool().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_POOL_BINDING);
        v.cells.nodeBricks().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_BRICK_BINDING);
        sampling.compactBricks = v.filter.brickFormat() == BrickFormat::Compact ? 1 : 0;
        v.filter.brickPool().bindSamplers(SVOGI_VOLUME_RADIANCE_UNIT,
                                          SVOGI_OCTREE_BRICK_OPACITY_UNIT);
    } else {
        // The isotropic chain only: the directional samplers stay unused.
        sampling.anisotropic = 0;
        v.dense.radiance.bindUnit(SVOGI_VOLUME_RADIANCE_UNIT);
    }
    VolumeSamplingBlock block("test_sampling");
    block.check(program);
    block.set(sampling);
    queryBuffer.bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    results.bindBase(GL_SHADER_STORAGE_BUFFER, 2);
    glMemoryBarrier(GL_ALL_BARRIER_BITS);
    program.dispatchInvocations(glm::uvec3(static_cast<unsigned>(queries.size()), 1u, 1u));
    glMemoryBarrier(GL_ALL_BARRIER_BITS);
    return results.downloadValues<glm::vec4>(0, queries.size());
}

/// Random points inside the grid at random fractional levels in [0, L-1] (one in 8 whole).
std::vector<glm::vec4> randomQueries(const Volumes& v, int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double maxLevel = v.build.levelCount() - 1;
    std::vector<glm::vec4> queries;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 p = v.grid.origin() + v.grid.extent() * glm::dvec3(u(rng), u(rng), u(rng));
        double level = u(rng) * maxLevel;
        if (i % 8 == 0)
            level = std::floor(level + 0.5);
        queries.emplace_back(glm::vec3(p), static_cast<float>(level));
    }
    return queries;
}

/// The finest voxel of a query point as the shaders find it (float arithmetic).
glm::uvec3 queryVoxel(const Volumes& v, const glm::vec4& q) {
    const glm::vec3 g =
        (glm::vec3(q) - glm::vec3(v.grid.origin())) / static_cast<float>(v.grid.voxelSize());
    const auto n = static_cast<float>(v.grid.resolution() - 1);
    return glm::uvec3(glm::clamp(glm::floor(g), glm::vec3(0.0f), glm::vec3(n)));
}

/// Whether the brick that holds mip level `mip` at the query point exists: the node of octree
/// level L - 2 - mip holding the point shifted down by half a cell of the mip (clamped into the
/// grid) has a brick pointer (octree_volume_sampling.glsl; float arithmetic as there). The
/// coarsest level's brick, the root's virtual parent's, always exists.
bool brickExists(const Volumes& v, const glm::vec4& q, int mip) {
    const int levels = v.build.levelCount();
    const int level = levels - 2 - mip;
    if (level < 0)
        return true;
    const glm::vec3 g =
        (glm::vec3(q) - glm::vec3(v.grid.origin())) / static_cast<float>(v.grid.voxelSize());
    const glm::vec3 p = glm::max(g - 0.5f * std::ldexp(1.0f, mip), glm::vec3(0.0f));
    const auto n = static_cast<unsigned>(v.grid.resolution() - 1);
    const glm::uvec3 voxel = glm::min(glm::uvec3(p), glm::uvec3(n));
    const std::uint32_t node = octreeFindNode(v.pool, voxel >> unsigned(mip + 1), level, levels);
    return node != kOctreeNoNode && v.nodeBricks.at(node) != 0;
}

/// Per channel, the largest |texel| of the CPU chain in the 2x2x2 dense trilinear footprint of
/// the query at mip level `mip`: what the fp16 rounding errors of that footprint scale with.
glm::vec4 footprintMagnitude(const Volumes& v, const glm::vec4& q, int mip) {
    const int size = v.grid.resolution() >> mip;
    const glm::vec3 g = (glm::vec3(q) - glm::vec3(v.grid.origin())) /
                        static_cast<float>(v.grid.voxelSize() * std::ldexp(1.0, mip));
    const glm::ivec3 i0 = glm::ivec3(glm::floor(g - 0.5f));
    glm::vec4 m(0.0f);
    for (int c = 0; c < 8; ++c) {
        const glm::ivec3 t = i0 + glm::ivec3(c & 1, (c >> 1) & 1, c >> 2);
        if (glm::any(glm::lessThan(t, glm::ivec3(0))) ||
            glm::any(glm::greaterThanEqual(t, glm::ivec3(size))))
            continue;
        m = glm::max(m, glm::abs(v.chain[std::size_t(mip)][cellIndex(glm::uvec3(t), size)]));
    }
    return m;
}

/// The bricks' own rounding beyond fp16's, channel k, for texels whose channels are up to
/// `magnitude`: the compact format stores each texel's radiance as the nearest RGB9_E5 value,
/// within half a step of its shared exponent, and the step is at most 1/256 of the texel's
/// largest channel (its mantissa is 256..511 steps), so 2^-9 of the largest channel (2^-25 at
/// the smallest exponent); the opacity's 16-bit code is within 1/131070. Trilinear weights sum
/// to 1, so a filtered sample is off by no more than that of the footprint's largest texel. The
/// opacity gets 2/65535: the filtered value may be quantised to the format's steps too
/// (llvmpipe filters an 8-bit normalised texture in 8-bit fixed point: an R8 opacity measured
/// 15/255 where the texels' exact mean was 13.86/255). rgba16f: 0 (the fp16 ulp is in the
/// tolerance already).
double brickFormatStep(const Volumes& v, int k, const glm::vec4& magnitude) {
    if (v.filter.brickFormat() != BrickFormat::Compact)
        return 0.0;
    if (k == 3)
        return 2.0 / 65535.0;
    const double largest = std::max({magnitude.r, magnitude.g, magnitude.b});
    return std::ldexp(1.0, -9) * largest + std::ldexp(1.0, -25);
}

/// Compares the two implementations at random points. Where the point's brick exists at both
/// levels (a brick counts absent cells as 0 exactly as the dense texture does), the brick
/// reproduces the dense level's trilinear function exactly, so the values agree up to fp16
/// rounding: the dense chain rounds to fp16 at every level (llvmpipe truncates: up to one ulp
/// each, so ceil(m) + 1 ulps at mip ceil(m)), a brick once from exact fp32 node values (one
/// ulp); tolerance (ceil(m) + 2) 2^-10 times the largest texel of the footprint, per channel,
/// plus 2^-13 of the largest texel of any level (the filter's coordinate rounding at a brick's
/// outer texel centre), plus 2^-24. Elsewhere the octree returns 0 at the absent level(s) where
/// the dense texture still blends in the cells beyond the brick's lower faces: reported, not
/// bounded, except that without either brick the octree must give 0 up to that coordinate
/// rounding.
void compareAtRandomPoints(const Volumes& v, const char* name, int count, unsigned seed) {
    const std::vector<glm::vec4> queries = randomQueries(v, count, seed);
    const std::vector<glm::vec4> dense = sampleVolume(v, false, false, queries);
    const std::vector<glm::vec4> octree = sampleVolume(v, true, false, queries);
    // Per channel, the largest |texel| of any level: on a brick's outer texel centre (f = 0,
    // e.g. where the grid's lower border clamps the shifted point) the normalised coordinate's
    // rounding, about 1e-5 texel, gives the next brick in the pool, whatever it holds, that
    // weight under llvmpipe's fp32 filter weights; 2^-13 of the largest texel bounds it.
    glm::vec4 largest(0.0f);
    for (const auto& level : v.chain)
        for (const glm::vec4& t : level)
            largest = glm::max(largest, glm::abs(t));
    std::size_t inside = 0, outOfTolerance = 0, absent = 0, absentDiffering = 0, nonZero = 0;
    double maxInside = 0.0, maxAll = 0.0, sumAll = 0.0, worstRatio = 0.0;
    for (std::size_t i = 0; i < queries.size(); ++i) {
        const glm::vec4& q = queries[i];
        const float m = q.w;
        const int fine = static_cast<int>(std::floor(m)), coarse = static_cast<int>(std::ceil(m));
        const glm::uvec3 voxel = queryVoxel(v, q);
        const bool coarseExists = brickExists(v, q, coarse);
        const bool fineExists = brickExists(v, q, fine);
        const bool exists = coarseExists && fineExists;
        const glm::vec4 scale =
            glm::max(footprintMagnitude(v, q, fine), footprintMagnitude(v, q, coarse));
        double diff = 0.0;
        bool within = true;
        for (int k = 0; k < 4; ++k) {
            const double d = std::abs(double(dense[i][k]) - double(octree[i][k]));
            const double tolerance = (coarse + 2) * std::ldexp(1.0, -10) * scale[k] +
                                     std::ldexp(1.0, -13) * largest[k] + std::ldexp(1.0, -24) +
                                     brickFormatStep(v, k, scale);
            diff = std::max(diff, d);
            within = within && d <= tolerance;
            if (exists)
                worstRatio = std::max(worstRatio, d / tolerance);
        }
        maxAll = std::max(maxAll, diff);
        sumAll += diff;
        if (dense[i] != glm::vec4(0.0f))
            ++nonZero;
        if (exists) {
            ++inside;
            maxInside = std::max(maxInside, diff);
            if (!within && ++outOfTolerance <= 5)
                ADD_FAILURE() << name << ": point " << q.x << " " << q.y << " " << q.z << " level "
                              << m << ": dense " << dense[i].x << " " << dense[i].y << " "
                              << dense[i].z << " " << dense[i].w << " octree " << octree[i].x << " "
                              << octree[i].y << " " << octree[i].z << " " << octree[i].w;
        } else {
            ++absent;
            // Without either brick: 0 at both levels, but for the filter's coordinate rounding
            // at a texel centre (the layer sampling of cone_sample_rules.glsl puts every sample
            // on one along the cone's axis), which can weight a texel of the brick before it in
            // the pool by about 1e-5: bounded by 2^-13 of the largest texel, as above.
            bool nearZero = true;
            for (int k = 0; k < 4; ++k)
                nearZero =
                    nearZero && std::abs(octree[i][k]) <=
                                    std::ldexp(1.0f, -13) * largest[k] + std::ldexp(1.0f, -24);
            if (!coarseExists && !fineExists && !nearZero && ++outOfTolerance <= 5)
                ADD_FAILURE() << name << ": absent node, point " << q.x << " " << q.y << " " << q.z
                              << " level " << m << " voxel " << voxel.x << " " << voxel.y << " "
                              << voxel.z << ": octree " << octree[i].x << " " << octree[i].w;
            if (!within)
                ++absentDiffering;
        }
    }
    EXPECT_EQ(outOfTolerance, 0u) << name;
    EXPECT_GT(inside, queries.size() / 10) << name;
    EXPECT_GT(nonZero, queries.size() / 10) << name;
    std::printf(
        "[ %s ] %zu points: %zu with their node at both levels, max |diff| %.3g (worst "
        "%.2f of the tolerance); all points: max |diff| %.3g, mean %.3g; %zu (%.1f%%) without "
        "a node at one level or both, %zu (%.1f%% of all) of them differing beyond the "
        "tolerance "
        "(the "
        "dense texture blends in neighbours, the octree gives 0)\n",
        name, queries.size(), inside, maxInside, worstRatio, maxAll,
        sumAll / double(queries.size()), absent, 100.0 * double(absent) / double(count),
        absentDiffering, 100.0 * double(absentDiffering) / double(count));
}

/// volumeFetchVoxel at whole levels: the octree's texel of the cell in its parent's brick (the
/// node value, 0 where the node is absent) against the dense texel, which is 0 for a cell
/// without a node too, so they agree everywhere within the same fp16 tolerance. One dispatch
/// per level: the level is uniform, as in the voxel view (llvmpipe's textureSize, which the
/// dense fetch calls, takes one level per SIMD batch, so a level varying between invocations
/// would read other texels).
void compareFetchedVoxels(const Volumes& v, const char* name, int count, unsigned seed) {
    std::vector<glm::vec4> queries = randomQueries(v, count, seed);
    std::size_t failures = 0;
    for (int mip = 0; mip < v.build.levelCount(); ++mip) {
        for (glm::vec4& q : queries)
            q.w = static_cast<float>(mip);
        const std::vector<glm::vec4> dense = sampleVolume(v, false, true, queries);
        const std::vector<glm::vec4> octree = sampleVolume(v, true, true, queries);
        for (std::size_t i = 0; i < queries.size(); ++i)
            for (int k = 0; k < 4; ++k) {
                const float tolerance =
                    float(mip + 2) * std::ldexp(1.0f, -10) * std::abs(dense[i][k]) +
                    std::ldexp(1.0f, -24) + float(brickFormatStep(v, k, glm::abs(dense[i])));
                if (!(std::abs(dense[i][k] - octree[i][k]) <= tolerance) && ++failures <= 5)
                    ADD_FAILURE() << name << ": fetch " << i << " level " << mip << " channel " << k
                                  << ": dense " << dense[i][k] << " octree " << octree[i][k];
            }
    }
    EXPECT_EQ(failures, 0u) << name;
}

/// A point whose leaf neighbourhood of Chebyshev radius 4 is empty gives 0 in both at levels 0
/// to 1 (a level-1 footprint reaches at most 2 voxels plus its own cell beyond the point).
void expectZeroFarFromGeometry(const Volumes& v, const char* name) {
    const int n = v.grid.resolution();
    const auto& level0 = v.chain[0];
    bool found = false;
    glm::ivec3 far(0);
    for (int z = 4; z < n - 4 && !found; ++z)
        for (int y = 4; y < n - 4 && !found; ++y)
            for (int x = 4; x < n - 4 && !found; ++x) {
                bool empty = true;
                for (int dz = -4; dz <= 4 && empty; ++dz)
                    for (int dy = -4; dy <= 4 && empty; ++dy)
                        for (int dx = -4; dx <= 4 && empty; ++dx)
                            empty = level0[cellIndex(glm::uvec3(x + dx, y + dy, z + dz), n)] ==
                                    glm::vec4(0.0f);
                if (empty) {
                    found = true;
                    far = glm::ivec3(x, y, z);
                }
            }
    ASSERT_TRUE(found) << name << ": no empty region";
    const glm::vec3 p = glm::vec3(
        v.grid.origin() + v.grid.voxelSize() * (glm::dvec3(far) + glm::dvec3(0.3, 0.6, 0.45)));
    const std::vector<glm::vec4> queries = {{p, 0.0f}, {p, 0.5f}, {p, 1.0f}};
    for (bool octree : {false, true}) {
        for (const glm::vec4& s : sampleVolume(v, octree, false, queries))
            EXPECT_EQ(s, glm::vec4(0.0f)) << name << (octree ? " octree" : " dense");
        EXPECT_EQ(sampleVolume(v, octree, true, {{p, 0.0f}})[0], glm::vec4(0.0f)) << name;
    }
}

glm::vec4 premultipliedAlbedo(std::uint32_t rgba8) {
    const glm::vec4 u = glm::vec4(float(rgba8 & 255u), float((rgba8 >> 8) & 255u),
                                  float((rgba8 >> 16) & 255u), float(rgba8 >> 24)) /
                        255.0f;
    return {u.r * u.a, u.g * u.a, u.b * u.a, u.a};
}

void expectCornellBoxMatchesTheDenseVolume(BrickFormat format, const char* name) {
    const int n = 32;
    const Scene scene = makeCornellBox();
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), n);
    const GpuScene gpuScene(scene);
    VoxelFragmentListStage fragments;
    fragments.run(gpuScene, grid);
    Volumes v(grid, format);
    buildOctree(v, fragments.fragments(), fragments.fragmentCount(), fragments.wordsPerFragment());
    // The leaves' premultiplied albedo (octree_leaves), the values light injection would
    // replace.
    OctreeLeavesStage leaves;
    leaves.run(fragments.fragments(), fragments.fragmentCount(), fragments.wordsPerFragment(),
               v.build, fragments.emissionUnit());
    const auto albedo = leaves.albedo().downloadValues<std::uint32_t>(0, leaves.leafCount());
    filterBoth(v, [&](std::uint32_t slot, const glm::uvec3&) {
        return premultipliedAlbedo(albedo[slot]);
    });
    compareAtRandomPoints(v, name, 20000, 1);
    compareFetchedVoxels(v, name, 4000, 2);
    expectZeroFarFromGeometry(v, name);
}

void expectRandomSparseSetMatchesTheDenseVolume(BrickFormat format, const char* name) {
    const int n = 32;
    // An origin and voxel size that are not round, so that world-to-grid arithmetic is
    // exercised.
    const VoxelGridMap grid(glm::dvec3(-1.3, 0.25, 2.1), 0.0625, n);
    std::mt19937 rng(7);
    std::uniform_int_distribution<unsigned> coord(0, n - 1);
    std::vector<std::uint32_t> words;
    for (int i = 0; i < 300; ++i)
        words.push_back(packVoxelPosition({coord(rng), coord(rng), coord(rng)}));
    const GlBuffer fragments =
        GlBuffer::fromValues("test_positions", std::span<const std::uint32_t>(words));
    Volumes v(grid, format);
    buildOctree(v, fragments, std::uint32_t(words.size()), 1);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    filterBoth(v, [&](std::uint32_t, const glm::uvec3& cell) {
        // Empty siblings of occupied leaves stay 0, as the leaves stage leaves them.
        bool occupied = false;
        for (std::uint32_t w : words)
            occupied = occupied || unpackVoxelPosition(w) == cell;
        if (!occupied)
            return glm::vec4(0.0f);
        const float a = std::max(value(rng), 0.05f);
        return glm::vec4(value(rng) * a, value(rng) * a, 4.0f * value(rng) * a, a);
    });
    compareAtRandomPoints(v, name, 20000, 3);
    compareFetchedVoxels(v, name, 4000, 4);
    expectZeroFarFromGeometry(v, name);
}

}  // namespace

TEST(OctreeSampling, CornellBoxMatchesTheDenseVolume) {
    expectCornellBoxMatchesTheDenseVolume(BrickFormat::Rgba16f, "cornell 32");
}

TEST(OctreeSampling, RandomSparseSetMatchesTheDenseVolume) {
    expectRandomSparseSetMatchesTheDenseVolume(BrickFormat::Rgba16f, "random 32");
}

// The compact brick format (RGB9_E5 radiance beside an R16 opacity pool, sampled together):
// the same trilinear function within the format's rounding (brickFormatStep).
TEST(OctreeSampling, CompactBricksMatchTheDenseVolumeWithinTheirFormat) {
    expectCornellBoxMatchesTheDenseVolume(BrickFormat::Compact, "cornell 32 compact");
    expectRandomSparseSetMatchesTheDenseVolume(BrickFormat::Compact, "random 32 compact");
}

TEST(OctreeSampling, ConeTraceCompilesTheOctreeProgram) {
    // Both programs of the stage (SVOGI_VOLUME_DENSE and SVOGI_VOLUME_OCTREE) compile and link:
    // the shading code is shared, only the sampling file differs.
    EXPECT_NO_THROW(ConeTraceStage(8, 8));
}
