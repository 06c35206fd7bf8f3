// Stages octree_cells and octree_filter: the node cells of GPU-built octrees against the
// walk from the root, and the node values and the brick pools' every texel against the CPU dense
// mip chains (isotropic and directional).
#include "gpu/octree/octree_filter.hpp"
#include "core/grid/voxel_grid_map.hpp"
#include "core/io/scene_loader.hpp"
#include "core/reference/brick_format.hpp"
#include "core/reference/cpu_octree.hpp"
#include "core/reference/cpu_octree_bricks.hpp"
#include "core/reference/packed_attributes.hpp"
#include "core/reference/volume_filter.hpp"
#include "core/reference/voxel_fragments.hpp"
#include "core/scene/cornell_box.hpp"
#include "gl_test_environment.hpp"
#include "gpu/octree/octree_build.hpp"
#include "gpu/octree/octree_cells.hpp"
#include "gpu/octree/octree_leaves.hpp"
#include "gpu/octree/voxel_fragment_list.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "octree_values_download.hpp"
#include "tests/test_meshes.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <tuple>
#include <vector>

using namespace svogi;

namespace {

/// Voxel positions as one-word fragments (enough for the build and the links).
GlBuffer positionFragments(const std::vector<glm::uvec3>& voxels) {
    std::vector<std::uint32_t> words;
    for (const glm::uvec3& v : voxels)
        words.push_back(packVoxelPosition(v));
    return GlBuffer::fromValues("test_positions", std::span<const std::uint32_t>(words));
}

std::vector<glm::uvec3> randomVoxels(int resolution, int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<unsigned> coord(0, static_cast<unsigned>(resolution) - 1);
    std::vector<glm::uvec3> voxels;
    for (int i = 0; i < count; ++i)
        voxels.push_back({coord(rng), coord(rng), coord(rng)});
    return voxels;
}

std::vector<glm::uvec3> cornellVoxels(int resolution) {
    const Scene scene = makeCornellBox();
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), resolution);
    std::vector<glm::uvec3> voxels;
    for (const VoxelFragment& f : cpuVoxelFragments(scene, grid))
        voxels.push_back(f.voxel);
    return voxels;
}

void expectCellsMatchTheWalk(const std::vector<glm::uvec3>& voxels, int resolution) {
    const GlBuffer fragments = positionFragments(voxels);
    OctreeBuildStage build;
    build.run(fragments, static_cast<std::uint32_t>(voxels.size()), 1, resolution);
    OctreeCellsStage cellStage;
    cellStage.run(build);
    const std::vector<std::uint32_t> pool =
        build.nodePool().downloadValues<std::uint32_t>(0, build.tileCount() * 8u);
    const auto gpuCells = cellStage.downloadNodeCells(0, static_cast<std::uint32_t>(pool.size()));
    // Each node's cell as the GPU recorded it (per tile: its parent's cell) equals the walk from
    // the root, and the descent to that cell finds the node.
    const std::vector<OctreeNodeCell> cells = octreeNodeCells(pool, build.levelCount());
    std::size_t reached = 0;
    for (std::size_t node = 0; node < cells.size(); ++node) {
        const std::uint32_t expected =
            cells[node].level < 0 ? kOctreeNoNode : packVoxelPosition(cells[node].cell);
        ASSERT_EQ(gpuCells[node], expected) << "node " << node;
        if (cells[node].level < 0)
            continue;
        ++reached;
        ASSERT_EQ(octreeFindNode(pool, cells[node].cell, cells[node].level, build.levelCount()),
                  node);
    }
    EXPECT_EQ(reached, pool.size() - 7);
}

/// One octree with bricks, from position fragments and per-leaf values.
struct Filtered {
    explicit Filtered(bool anisotropic = false, BrickFormat format = BrickFormat::Rgba16f)
        : filter(OctreeFilterOptions{
              .anisotropic = anisotropic, .brickFormat = format, .keepValues = true}) {}
    OctreeBuildStage build;
    OctreeCellsStage cellStage;
    OctreeFilterStage filter;
    std::vector<std::uint32_t> pool;
    std::vector<OctreeNodeCell> cells;
    std::vector<glm::vec4> bricks;  // the stored texels, (3B)^3
    std::vector<glm::vec4> leafValues;
    std::vector<std::uint32_t> nodeBricks;  // brick pointer per node above the leaves
};

/// The node's brick pointer (0: none; nodes above the leaves only).
std::uint32_t brickOf(const Filtered& f, std::uint32_t node) {
    return node < f.nodeBricks.size() ? f.nodeBricks[node] : 0u;
}

void downloadNodeBricks(Filtered& f) {
    const std::uint32_t above = f.build.levelFirstNode()[std::size_t(f.build.levelCount() - 1)];
    f.nodeBricks = f.cellStage.nodeBricks().downloadValues<std::uint32_t>(0, above);
}

/// Builds the octree of `voxels`, then filters leaf values given per leaf cell by `valueAt`.
template <typename ValueAt>
void buildFiltered(Filtered& f, const GlBuffer& fragments, std::uint32_t count, std::uint32_t words,
                   int resolution, ValueAt valueAt) {
    f.build.run(fragments, count, words, resolution);
    f.cellStage.run(f.build);
    f.pool = f.build.nodePool().downloadValues<std::uint32_t>(0, f.build.tileCount() * 8u);
    f.cells = octreeNodeCells(f.pool, f.build.levelCount());
    const auto& first = f.build.levelFirstNode();
    const std::size_t leafLevel = std::size_t(f.build.levelCount() - 1);
    f.leafValues.clear();
    for (std::uint32_t node = first[leafLevel]; node < first[leafLevel + 1]; ++node)
        f.leafValues.push_back(valueAt(f.cells[node].cell));
    const GlBuffer leafBuffer = test::leafValueBuffer(f.leafValues);
    f.filter.run(f.build, f.cellStage, leafBuffer);
    f.bricks = f.filter.brickPool().downloadTexels();
    downloadNodeBricks(f);
}

/// The texel of `sample` in brick `index` of a pool of b bricks per axis.
std::size_t brickTexelIn(std::uint32_t index, std::uint32_t b, const glm::ivec3& sample) {
    const glm::uvec3 t =
        3u * glm::uvec3(index % b, (index / b) % b, index / (b * b)) + glm::uvec3(sample);
    const std::size_t size = 3 * std::size_t(b);
    return t.x + size * (t.y + size * std::size_t(t.z));
}

/// The brick of the node with child tile `tile` (0: the root's virtual parent).
std::size_t brickTexel(const Filtered& f, std::uint32_t tile, const glm::ivec3& sample) {
    return brickTexelIn(tile, f.filter.bricksPerAxis(), sample);
}

std::uint32_t childTile(const Filtered& f, std::uint32_t node) {
    return (f.pool[node] & SVOGI_NODE_CHILD_MASK) / SVOGI_TILE_NODES;
}

/// Every texel of brick `index` (of a pool of b bricks per axis) against its CPU reference in
/// the pool's format (storedInFormat): rgba16f, each channel one of the two binary16 values
/// around the reference's (llvmpipe rounds toward zero); compact, exactly the reference's
/// encodeCompactTexel (the shader encodes it by the same float operations).
template <typename Reference>
std::size_t countTexelErrors(const std::vector<glm::vec4>& bricks, std::uint32_t index,
                             std::uint32_t b, BrickFormat format, Reference reference,
                             const char* what) {
    std::size_t errors = 0;
    for (int s = 0; s < 27; ++s) {
        const glm::ivec3 sample(s % 3, (s / 3) % 3, s / 9);
        const glm::vec4 expected = reference(sample);
        const glm::vec4 gpu = bricks[brickTexelIn(index, b, sample)];
        if (!storedInFormat(format, expected, gpu) && ++errors <= 3)
            ADD_FAILURE() << what << " brick " << index << " sample " << sample.x << sample.y
                          << sample.z << ": " << gpu.r << " " << gpu.g << " " << gpu.b << " "
                          << gpu.a << " vs " << expected.r << " " << expected.g << " " << expected.b
                          << " " << expected.a;
    }
    return errors;
}

/// Every node value equals the dense mip chain's texel (bit for bit); a node above the leaves has
/// a brick exactly when its window (the dense child level's 3x3x3 texels 2 cell + (0..2)^3)
/// holds anything, each brick used once; every brick texel (and the root's virtual parent's
/// brick 0) equals the dense child level's texel within one half spacing; the shared border
/// texels of face-adjacent bricks are bit-identical.
void expectBricksMatchDense(const Filtered& f, const std::vector<glm::vec4>& denseValues, int n) {
    // The leaves hold their values as fp16 (test::leafValueBuffer), and so does the reference.
    const std::vector<glm::vec4> dense = test::inLeafFormat(denseValues);
    const auto chain = buildMipChain(dense, n);
    const int levels = f.build.levelCount();
    ASSERT_EQ(f.filter.tiles(), f.build.tileCount());
    const std::uint32_t brickCount = f.cellStage.brickCount();
    EXPECT_EQ(f.filter.bricksPerAxis(), brickPoolBricksPerAxis(brickCount));
    const std::uint32_t b = f.filter.bricksPerAxis();
    std::vector<int> brickUses(brickCount, 0);
    std::size_t windowErrors = 0, emptyNodeBricks = 0;
    const auto values = test::octreeValuesPerNode(f.build, f.filter, f.pool, f.leafValues);
    std::size_t valueErrors = 0, texelErrors = 0, borderErrors = 0, borders = 0, bricks = 0;
    const BrickFormat format = f.filter.brickFormat();
    texelErrors += countTexelErrors(
        f.bricks, 0, b, format,
        [&](const glm::ivec3& s) { return s == glm::ivec3(0) ? chain.back()[0] : glm::vec4(0.0f); },
        "virtual");
    for (std::uint32_t node = 0; node < f.cells.size(); ++node) {
        const int level = f.cells[node].level;
        if (level < 0)
            continue;
        const int size = 1 << level;
        const auto& mip = chain[std::size_t(levels - 1 - level)];
        const glm::uvec3 c = f.cells[node].cell;
        if (values[node] != mip[c.x + std::size_t(size) * (c.y + std::size_t(size) * c.z)] &&
            ++valueErrors <= 3)
            ADD_FAILURE() << "node " << node << " level " << level << " value";
        if (level + 1 >= levels)
            continue;
        const std::uint32_t brick = brickOf(f, node);
        const auto& childMip = chain[std::size_t(levels - 2 - level)];
        bool windowHoldsSomething = false;
        for (int s = 0; s < 27; ++s)
            windowHoldsSomething =
                windowHoldsSomething ||
                denseBrickSample(childMip, 2 * size, c, glm::ivec3(s % 3, (s / 3) % 3, s / 9)) !=
                    glm::vec4(0.0f);
        // A brick where the window holds something (values are opacity-weighted, so a window
        // of zero-opacity voxels may get one too: the rule looks at occupancy).
        if (windowHoldsSomething && brick == 0 && ++windowErrors <= 3)
            ADD_FAILURE() << "node " << node << " level " << level << ": no brick";
        if (brick == 0)
            continue;
        ASSERT_LT(brick, brickCount);
        ++brickUses[brick];
        ++bricks;
        emptyNodeBricks += childTile(f, node) == 0 ? 1 : 0;
        texelErrors += countTexelErrors(
            f.bricks, brick, b, format,
            [&](const glm::ivec3& s) { return denseBrickSample(childMip, 2 * size, c, s); },
            "isotropic");
        for (int axis = 0; axis < 3; ++axis) {
            glm::uvec3 next = c;
            next[axis] += 1;
            if (next[axis] >= unsigned(size))
                continue;
            const std::uint32_t other = octreeFindNode(f.pool, next, level, levels);
            if (other == kOctreeNoNode || brickOf(f, other) == 0)
                continue;
            for (int u = 0; u < 3; ++u)
                for (int v = 0; v < 3; ++v) {
                    // The face between them: sample 2 of this node, sample 0 of the other.
                    glm::ivec3 mine(0), theirs(0);
                    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
                    mine[a1] = theirs[a1] = u;
                    mine[a2] = theirs[a2] = v;
                    mine[axis] = 2;
                    theirs[axis] = 0;
                    ++borders;
                    if (std::memcmp(&f.bricks[brickTexel(f, brick, mine)],
                                    &f.bricks[brickTexel(f, brickOf(f, other), theirs)],
                                    sizeof(glm::vec4)) != 0)
                        ++borderErrors;
                }
        }
    }
    EXPECT_EQ(valueErrors, 0u);
    EXPECT_EQ(texelErrors, 0u);
    EXPECT_EQ(borderErrors, 0u);
    EXPECT_EQ(windowErrors, 0u);
    EXPECT_GT(borders, 0u);
    EXPECT_GT(bricks, 8u);
    EXPECT_GT(emptyNodeBricks, 0u) << "empty nodes below geometry need bricks";
    for (std::uint32_t i = 1; i < brickCount; ++i)
        EXPECT_EQ(brickUses[i], 1) << "brick " << i;
}

/// Anisotropic: for each of the 6 directions, every node above the leaves with children has its
/// directional value equal to the CPU dense directional chain's texel of its cell (the chain's
/// first directional level filtered from the isotropic finest level, each coarser one from the
/// one below in the same direction, as DenseVolume's), bit for bit, and the nodes up to L - 3
/// (and the root's virtual parent) a directional brick of the child level's texels within one
/// half spacing.
void expectDirectionalBricksMatchDense(const Filtered& f, const std::vector<glm::vec4>& denseValues,
                                       int n) {
    const std::vector<glm::vec4> dense = test::inLeafFormat(denseValues);
    ASSERT_TRUE(f.filter.anisotropic());
    const int levels = f.build.levelCount();
    const std::uint32_t stride = f.filter.directionalStride();
    ASSERT_EQ(stride, f.cellStage.directionalBrickCount());
    const std::vector<glm::vec4> bricks = f.filter.directionalPool().downloadTexels();
    const BrickFormat format = f.filter.brickFormat();
    const std::uint32_t b = f.filter.directionalBricksPerAxis();
    EXPECT_EQ(b, brickPoolBricksPerAxis(6u * stride));
    std::size_t checked = 0, valueErrors = 0, texelErrors = 0;
    for (int d = 0; d < 6; ++d) {
        // chain[m]: mip level m (m = 0 the finest, isotropic).
        std::vector<std::vector<glm::vec4>> chain{dense};
        for (int size = n; size > 1; size /= 2)
            chain.push_back(downsampleDirectional(chain.back(), size, VolumeDirection(d)));
        const auto values = test::octreeValuesPerNode(f.build, f.filter, f.pool, f.leafValues, d);
        texelErrors += countTexelErrors(
            bricks, std::uint32_t(d) * stride, b, format,
            [&](const glm::ivec3& s) {
                return s == glm::ivec3(0) ? chain.back()[0] : glm::vec4(0.0f);
            },
            "directional virtual");
        for (std::uint32_t node = 0; node < f.cells.size(); ++node) {
            const int level = f.cells[node].level;
            if (level < 0 || level + 1 >= levels)
                continue;
            const int size = 1 << level;
            const auto& mip = chain[std::size_t(levels - 1 - level)];
            const glm::uvec3 c = f.cells[node].cell;
            ++checked;
            if (values[node] != mip[c.x + std::size_t(size) * (c.y + std::size_t(size) * c.z)] &&
                ++valueErrors <= 5)
                ADD_FAILURE() << "direction " << d << " node " << node << " level " << level;
            const std::uint32_t brick = brickOf(f, node);
            if (level + 2 >= levels || brick == 0)
                continue;
            ASSERT_LT(brick, stride);
            const auto& childMip = chain[std::size_t(levels - 2 - level)];
            texelErrors += countTexelErrors(
                bricks, std::uint32_t(d) * stride + brick, b, format,
                [&](const glm::ivec3& s) { return denseBrickSample(childMip, 2 * size, c, s); },
                "directional");
        }
    }
    EXPECT_GT(checked, 6u);
    EXPECT_EQ(valueErrors, 0u);
    EXPECT_EQ(texelErrors, 0u);
}

glm::vec4 premultipliedAlbedo(std::uint32_t rgba8) {
    const glm::vec4 v(float(rgba8 & 255u), float((rgba8 >> 8) & 255u), float((rgba8 >> 16) & 255u),
                      float(rgba8 >> 24));
    const glm::vec4 u = v / 255.0f;
    return {u.r * u.a, u.g * u.a, u.b * u.a, u.a};
}

using CellKey = std::tuple<int, unsigned, unsigned, unsigned>;

/// Brick texels (as stored) by (level, cell).
std::map<CellKey, std::vector<glm::vec4>> bricksByCell(const Filtered& f) {
    std::map<CellKey, std::vector<glm::vec4>> result;
    for (std::uint32_t node = 0; node < f.cells.size(); ++node) {
        const OctreeNodeCell& nc = f.cells[node];
        if (nc.level < 0 || nc.level + 1 >= f.build.levelCount() || brickOf(f, node) == 0)
            continue;
        std::vector<glm::vec4>& texels = result[{nc.level, nc.cell.x, nc.cell.y, nc.cell.z}];
        for (int s = 0; s < 27; ++s)
            texels.push_back(
                f.bricks[brickTexel(f, brickOf(f, node), glm::ivec3(s % 3, (s / 3) % 3, s / 9))]);
    }
    return result;
}

}  // namespace

TEST(OctreeCells, CornellBoxCellsMatchTheWalkFromTheRoot) {
    expectCellsMatchTheWalk(cornellVoxels(32), 32);
    expectCellsMatchTheWalk(cornellVoxels(64), 64);
}

TEST(OctreeCells, RandomSparseCellsMatchTheWalkFromTheRoot) {
    expectCellsMatchTheWalk(randomVoxels(32, 200, 11), 32);
    expectCellsMatchTheWalk(randomVoxels(16, 3, 5), 16);
}

namespace {

// Every brick of the scene's octree, built from the GPU's own fragments and leaves, equals the
// dense mip chain of the dense voxelizer's albedo (premultiplied).
void expectSceneBricksMatchDense(const Scene& scene, int n, bool anisotropic = false,
                                 BrickFormat format = BrickFormat::Rgba16f) {
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), n);
    const GpuScene gpuScene(scene);
    VoxelFragmentListStage fragments;
    fragments.run(gpuScene, grid);
    DenseVolume volume = DenseVolume::allocate(grid, true, std::size_t(1) << 30);
    VoxelizeStage voxelize;
    voxelize.run(gpuScene, volume);
    const auto albedo = volume.albedo.downloadValues<std::uint32_t>(GL_RGBA, GL_UNSIGNED_BYTE);
    std::vector<glm::vec4> dense;
    for (std::uint32_t a : albedo)
        dense.push_back(premultipliedAlbedo(a));

    // The leaves' own albedo (octree_leaves), premultiplied: equal to the dense voxels'.
    Filtered f(anisotropic, format);
    f.build.run(fragments.fragments(), fragments.fragmentCount(), fragments.wordsPerFragment(), n);
    OctreeLeavesStage leaves;
    leaves.run(fragments.fragments(), fragments.fragmentCount(), fragments.wordsPerFragment(),
               f.build, fragments.emissionUnit());
    const auto leafAlbedo = leaves.albedo().downloadValues<std::uint32_t>(0, leaves.leafCount());
    for (std::uint32_t a : leafAlbedo)
        f.leafValues.push_back(premultipliedAlbedo(a));
    const GlBuffer leafBuffer = test::leafValueBuffer(f.leafValues);
    f.cellStage.run(f.build);
    f.filter.run(f.build, f.cellStage, leafBuffer);
    f.pool = f.build.nodePool().downloadValues<std::uint32_t>(0, f.build.tileCount() * 8u);
    f.cells = octreeNodeCells(f.pool, f.build.levelCount());
    f.bricks = f.filter.brickPool().downloadTexels();
    downloadNodeBricks(f);
    expectBricksMatchDense(f, dense, n);
    if (anisotropic)
        expectDirectionalBricksMatchDense(f, dense, n);
}

}  // namespace

namespace {

/// A dense n^3 volume, zero but at `voxels`, which get random premultiplied values: opacity a in
/// [0, 1), colour (r a, g a, blueScale b a) with r, g, b in [0, 1) (blue above 1 for HDR).
std::vector<glm::vec4> randomPremultipliedValues(const std::vector<glm::uvec3>& voxels, int n,
                                                 std::mt19937& rng, float blueScale) {
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    std::vector<glm::vec4> dense(std::size_t(n) * n * n, glm::vec4(0.0f));
    for (const glm::uvec3& v : voxels) {
        const float a = value(rng);
        dense[v.x + std::size_t(n) * (v.y + std::size_t(n) * v.z)] =
            glm::vec4(value(rng) * a, value(rng) * a, blueScale * value(rng) * a, a);
    }
    return dense;
}

}  // namespace

TEST(OctreeFilter, CornellBoxBricksEqualTheDenseMipChain) {
    expectSceneBricksMatchDense(makeCornellBox(), 32);
}

TEST(OctreeFilter, BunnyBricksEqualTheDenseMipChain) {
    const std::filesystem::path bunny = test::testMeshPath("bunny00");
    SVOGI_SKIP_IF_MISSING_DATA(bunny);
    expectSceneBricksMatchDense(loadScene(bunny), 32);
}

TEST(OctreeFilter, CornellBoxDirectionalBricksEqualTheDenseDirectionalChain) {
    expectSceneBricksMatchDense(makeCornellBox(), 32, true);
}

TEST(OctreeFilter, RandomSparseDirectionalBricksEqualTheDenseDirectionalChain) {
    // Partial opacities, so that the front-to-back compositing of each column matters.
    const int n = 16;
    const std::vector<glm::uvec3> voxels = randomVoxels(n, 400, 11);
    std::mt19937 rng(5);
    const std::vector<glm::vec4> dense = randomPremultipliedValues(voxels, n, rng, 3.0f);
    Filtered f(true);
    const GlBuffer fragments = positionFragments(voxels);
    buildFiltered(f, fragments, std::uint32_t(voxels.size()), 1, n, [&](const glm::uvec3& c) {
        return dense[c.x + std::size_t(n) * (c.y + std::size_t(n) * c.z)];
    });
    expectBricksMatchDense(f, dense, n);
    expectDirectionalBricksMatchDense(f, dense, n);
}

// The compact brick format (RGB9_E5 radiance, R16 opacity): the same bricks, each texel
// exactly the reference's encoded in the format.
TEST(OctreeFilter, CompactCornellBoxBricksEqualTheDenseChainsInTheFormat) {
    expectSceneBricksMatchDense(makeCornellBox(), 32, false, BrickFormat::Compact);
    expectSceneBricksMatchDense(makeCornellBox(), 32, true, BrickFormat::Compact);
}

TEST(OctreeFilter, CompactRandomSparseHdrBricksEqualTheDenseChainsInTheFormat) {
    // Partial opacities and blue up to 3 (above 1, where the opacity's format ends).
    const int n = 16;
    const std::vector<glm::uvec3> voxels = randomVoxels(n, 400, 11);
    std::mt19937 rng(5);
    const std::vector<glm::vec4> dense = randomPremultipliedValues(voxels, n, rng, 3.0f);
    Filtered f(true, BrickFormat::Compact);
    const GlBuffer fragments = positionFragments(voxels);
    buildFiltered(f, fragments, std::uint32_t(voxels.size()), 1, n, [&](const glm::uvec3& c) {
        return dense[c.x + std::size_t(n) * (c.y + std::size_t(n) * c.z)];
    });
    EXPECT_EQ(f.filter.brickPool().bytes(), std::size_t(27) * 6 * f.filter.bricksPerAxis() *
                                                f.filter.bricksPerAxis() *
                                                f.filter.bricksPerAxis());
    expectBricksMatchDense(f, dense, n);
    expectDirectionalBricksMatchDense(f, dense, n);
}

TEST(OctreeFilter, ValuesAreScratchFreedAfterTheRunUnlessKept) {
    const int n = 16;
    const std::vector<glm::uvec3> voxels = randomVoxels(n, 100, 4);
    const GlBuffer fragments = positionFragments(voxels);
    OctreeBuildStage build;
    build.run(fragments, std::uint32_t(voxels.size()), 1, n);
    OctreeCellsStage cells;
    cells.run(build);
    const auto& first = build.levelFirstNode();
    const std::size_t leafLevel = std::size_t(build.levelCount() - 1);
    std::vector<glm::vec4> leafValues(first[leafLevel + 1] - first[leafLevel], glm::vec4(0.5f));
    const GlBuffer leaves = test::leafValueBuffer(leafValues);
    OctreeFilterStage filter(OctreeFilterOptions{.anisotropic = true});
    filter.run(build, cells, leaves);
    EXPECT_FALSE(filter.nodeValues());
    EXPECT_FALSE(filter.directionalValues());
    EXPECT_EQ(filter.bytes(), filter.brickPool().bytes() + filter.directionalPool().bytes());
    EXPECT_EQ(filter.peakBytes(), filter.bytes() + std::size_t(build.tileCount()) * 16 * 7);
    // A second run (a relight) makes them again and gives the same pools.
    const std::vector<glm::vec4> before = filter.brickPool().downloadTexels();
    filter.run(build, cells, leaves);
    EXPECT_TRUE(filter.brickPool().downloadTexels() == before);
}

TEST(OctreeFilter, RandomSparseBricksEqualTheDenseMipChainInAnyOrder) {
    const int n = 32;
    std::vector<glm::uvec3> voxels = randomVoxels(n, 300, 3);
    std::mt19937 rng(9);
    const std::vector<glm::vec4> dense = randomPremultipliedValues(voxels, n, rng, 4.0f);
    const auto valueAt = [&](const glm::uvec3& c) {
        return dense[c.x + std::size_t(n) * (c.y + std::size_t(n) * c.z)];
    };
    Filtered a;
    const GlBuffer fragmentsA = positionFragments(voxels);
    buildFiltered(a, fragmentsA, std::uint32_t(voxels.size()), 1, n, valueAt);
    expectBricksMatchDense(a, dense, n);

    // Another order of the same voxels: other node indices, the same texels in every cell.
    std::shuffle(voxels.begin(), voxels.end(), rng);
    Filtered b;
    const GlBuffer fragmentsB = positionFragments(voxels);
    buildFiltered(b, fragmentsB, std::uint32_t(voxels.size()), 1, n, valueAt);
    EXPECT_TRUE(bricksByCell(a) == bricksByCell(b));
}
