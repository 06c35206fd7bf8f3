// GPU octree build against the CPU reference octree (core/reference/cpu_octree.hpp): node counts
// per level and the canonical occupied cells at every level, for the Cornell box, the bunny and
// random sets; order independence; no node in empty space; pool overflow and budget.
//
// Fragment lists are made on the CPU from core/reference/cpu_voxelizer.hpp's voxels, one fragment
// per triangle that covered the voxel (its count), packed as octree_types.h words 0 and 2; the
// other bits hold junk, so that a kernel reading the wrong word or stride would fail.
#include "gpu/octree/octree_build.hpp"
#include "core/error.hpp"
#include "core/io/scene_loader.hpp"
#include "core/reference/cpu_octree.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "core/scene/cornell_box.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "shaders/shared/octree_types.h"
#include "tests/gpu/gl_test_environment.hpp"
#include "tests/test_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <map>
#include <random>
#include <tuple>
#include <vector>

namespace svogi {
namespace {

struct FragmentList {
    std::vector<glm::uvec3> positions;  ///< one per fragment
    std::uint32_t wordsPerFragment = SVOGI_FRAGMENT_WORDS;

    std::vector<std::uint32_t> pack() const {
        std::vector<std::uint32_t> words(positions.size() * wordsPerFragment, 0xDEADBEEFu);
        for (std::size_t i = 0; i < positions.size(); ++i) {
            // Words 0 and 2 as octree_types.h lays them out: 10 bits per axis in word 0, the
            // 11th bit of x and y in its bits 30, 31, and of z in bit 30 of word 2 (whose other
            // bits stay junk).
            const glm::uvec3 low = positions[i] & 1023u, high = positions[i] >> 10u;
            words[i * wordsPerFragment] =
                low.x | (low.y << 10) | (low.z << 20) | (high.x << 30) | (high.y << 31);
            if (wordsPerFragment >= 3)
                words[i * wordsPerFragment + 2] = (0xDEADBEEFu & ~(1u << 30)) | (high.z << 30);
        }
        return words;
    }
    GlBuffer upload() const {
        std::vector<std::uint32_t> words = pack();
        if (words.empty())
            words.push_back(0u);  // GL buffers cannot be empty; the count says 0
        return GlBuffer::fromValues("test_fragments", std::span<const std::uint32_t>(words));
    }
    std::uint32_t count() const { return static_cast<std::uint32_t>(positions.size()); }
};

FragmentList fragmentsOf(const CpuVoxelization& v) {
    FragmentList list;
    for (const CpuVoxel& voxel : v.voxels)
        for (std::uint32_t i = 0; i < voxel.count; ++i)
            list.positions.push_back(glm::uvec3(voxel.voxel));
    return list;
}

FragmentList cornellFragments(int n) {
    const Scene box = makeCornellBox();
    return fragmentsOf(voxelizeOnCpu(box, VoxelGridMap::around(box.bounds(), n)));
}

std::filesystem::path bunnyPath() {
    return test::testMeshPath("bunny00");
}

struct GpuOctree {
    std::vector<std::uint32_t> nodesPerLevel;
    std::vector<std::uint32_t> pool;
    OctreeCells cells;
    int rebuilds = 0;
};

GpuOctree buildOnGpu(const FragmentList& list, int n, const OctreeBuildOptions& options = {}) {
    OctreeBuildStage stage(options);
    const GlBuffer fragments = list.upload();
    GpuTimer timer;
    stage.run(fragments, list.count(), list.wordsPerFragment, n, &timer);
    GpuOctree out;
    out.nodesPerLevel = stage.nodesPerLevel();
    out.pool = stage.nodePool().downloadValues<std::uint32_t>(0, stage.tileCount() * 8u);
    out.cells = canonicalCells(out.pool, stage.levelCount());
    out.rebuilds = stage.rebuilds();
    EXPECT_EQ(stage.levelCount(), std::countr_zero(static_cast<unsigned>(n)) + 1);
    // The info buffer agrees with what the stage reports.
    const auto info = stage.info().downloadValues<std::uint32_t>();
    EXPECT_EQ(info[SVOGI_INFO_OVERFLOW], 0u);
    EXPECT_EQ(info[SVOGI_INFO_TILE_COUNTER], stage.tileCount());
    EXPECT_EQ(info[SVOGI_INFO_LEVEL_FIRST_NODE + static_cast<unsigned>(stage.levelCount())],
              stage.tileCount() * 8u);
    return out;
}

/// GPU == CPU: node counts per level and every level's canonical cell set (expectedRebuilds
/// < 0: any).
void expectMatchesCpu(const FragmentList& list, int n, const OctreeBuildOptions& options = {},
                      int expectedRebuilds = 0) {
    const CpuOctree cpu(list.positions, n);
    const GpuOctree gpu = buildOnGpu(list, n, options);
    if (expectedRebuilds >= 0) {
        EXPECT_EQ(gpu.rebuilds, expectedRebuilds);
    }
    EXPECT_EQ(gpu.nodesPerLevel, cpu.nodesPerLevel());
    ASSERT_EQ(gpu.cells.size(), cpu.cells().size());
    for (std::size_t l = 0; l < gpu.cells.size(); ++l) {
        EXPECT_TRUE(gpu.cells[l] == cpu.cells()[l])
            << "level " << l << ": " << gpu.cells[l].size() << " GPU cells, "
            << cpu.cells()[l].size() << " CPU cells";
    }
}

TEST(OctreeBuild, CornellBox32MatchesCpu) {
    const FragmentList list = cornellFragments(32);
    ASSERT_GT(list.count(), 1000u);
    expectMatchesCpu(list, 32);
}

TEST(OctreeBuild, CornellBox64MatchesCpu) {
    const FragmentList list = cornellFragments(64);
    ASSERT_GT(list.count(), 10000u);
    expectMatchesCpu(list, 64);
}

TEST(OctreeBuild, Bunny64MatchesCpu) {
    SVOGI_SKIP_IF_MISSING_DATA(bunnyPath());
    const Scene bunny = loadScene(bunnyPath());
    const FragmentList list =
        fragmentsOf(voxelizeOnCpu(bunny, VoxelGridMap::around(bunny.bounds(), 64)));
    ASSERT_GT(list.count(), 1000u);
    expectMatchesCpu(list, 64);
}

TEST(OctreeBuild, RandomSetsMatchCpu) {
    std::mt19937 rng(99);
    for (int n : {1, 2, 4, 16, 64}) {
        std::uniform_int_distribution<unsigned> coord(0, static_cast<unsigned>(n - 1));
        FragmentList list;
        list.wordsPerFragment = n % 4 == 0 ? 6u : 1u;  // with and without emission words
        for (int i = 0; i < 3 * n + 5; ++i)
            list.positions.push_back({coord(rng), coord(rng), coord(rng)});
        SCOPED_TRACE(n);
        // Scattered sets need more tiles per fragment than the initial estimate assumes, so
        // some of these rebuild once.
        expectMatchesCpu(list, n, {}, -1);
    }
    // No fragments: only the root tile, no occupied cell.
    const GpuOctree empty = buildOnGpu(FragmentList{}, 16);
    EXPECT_EQ(empty.nodesPerLevel, (std::vector<std::uint32_t>{8, 0, 0, 0, 0}));
    for (const auto& level : empty.cells)
        EXPECT_TRUE(level.empty());
}

// 2048^3, the largest grid: positions need the 11th bit of each axis (octree_types.h), here in
// every combination, at the grid's corners and faces and scattered, with a cluster that fills
// whole tiles.
TEST(OctreeBuild, A2048GridMatchesCpu) {
    std::mt19937 rng(2048);
    std::uniform_int_distribution<unsigned> coord(0, 2047);
    FragmentList list;
    for (unsigned corner = 0; corner < 8; ++corner)
        list.positions.push_back(
            {corner & 1u ? 2047u : 0u, corner & 2u ? 2047u : 0u, corner & 4u ? 2047u : 0u});
    for (unsigned high = 0; high < 8; ++high)
        for (int i = 0; i < 40; ++i)
            list.positions.push_back({(coord(rng) & 1023u) | (high & 1u ? 1024u : 0u),
                                      (coord(rng) & 1023u) | (high & 2u ? 1024u : 0u),
                                      (coord(rng) & 1023u) | (high & 4u ? 1024u : 0u)});
    for (unsigned z = 1020; z < 1028; ++z)
        for (unsigned x = 1022; x < 1026; ++x)
            list.positions.push_back({x, 1023u + (z & 1u), z});
    expectMatchesCpu(list, 2048, {}, -1);
    // Fewer than 3 words cannot hold the 11th bit of z.
    list.wordsPerFragment = 1;
    EXPECT_THROW(buildOnGpu(list, 2048), Error);
}

TEST(OctreeBuild, ShuffledFragmentsGiveTheSameOctree) {
    FragmentList list = cornellFragments(64);
    const GpuOctree a = buildOnGpu(list, 64);
    std::shuffle(list.positions.begin(), list.positions.end(), std::mt19937(2024));
    const GpuOctree b = buildOnGpu(list, 64);
    const GpuOctree c = buildOnGpu(list, 64);
    EXPECT_EQ(a.nodesPerLevel, b.nodesPerLevel);
    EXPECT_TRUE(a.cells == b.cells);
    EXPECT_TRUE(b.cells == c.cells);
    // The pools themselves may differ: tiles are handed out in the order invocations reach the
    // atomic counter. Only the canonical structure is promised.
    RecordProperty("pools_identical", a.pool == b.pool ? "yes" : "no");
}

TEST(OctreeBuild, LeavesAreTheVoxelsAndNoNodeIsEmpty) {
    const Scene box = makeCornellBox();
    const CpuVoxelization voxels = voxelizeOnCpu(box, VoxelGridMap::around(box.bounds(), 32));
    const FragmentList list = fragmentsOf(voxels);
    const GpuOctree gpu = buildOnGpu(list, 32);
    const int levels = static_cast<int>(gpu.cells.size());
    ASSERT_EQ(levels, 6);
    // The leaf level is exactly the dense voxel set of step 2.
    std::vector<glm::uvec3> dense;
    for (const CpuVoxel& v : voxels.voxels)
        dense.push_back(glm::uvec3(v.voxel));
    sortCellsCanonically(dense);
    EXPECT_TRUE(gpu.cells.back() == dense) << gpu.cells.back().size() << " vs " << dense.size();
    // Every fragment's cell is subdivided, and every subdivided cell has a fragment below it or
    // is in the brick-support margin: each level's cells equal the CPU reference's (the
    // fragments' voxels >> (L - 1 - l) and the margin, core/reference/cpu_octree.hpp), and include
    // the fragments' own cells.
    const CpuOctree reference(list.positions, 32);
    for (int l = 0; l < levels; ++l) {
        std::vector<glm::uvec3> own;
        for (const glm::uvec3& p : list.positions)
            own.push_back(p >> static_cast<unsigned>(levels - 1 - l));
        sortCellsCanonically(own);
        const auto& cells = gpu.cells[static_cast<std::size_t>(l)];
        EXPECT_TRUE(std::includes(cells.begin(), cells.end(), own.begin(), own.end(),
                                  [](const glm::uvec3& a, const glm::uvec3& b) {
                                      return std::tie(a.z, a.y, a.x) < std::tie(b.z, b.y, b.x);
                                  }))
            << "level " << l;
        EXPECT_TRUE(cells == reference.occupiedCells(l)) << "level " << l;
        // Tiles exist only under occupied cells (canonicalCells also checked each tile holds an
        // occupied node).
        if (l > 0) {
            EXPECT_EQ(gpu.nodesPerLevel[static_cast<std::size_t>(l)],
                      8u * gpu.cells[static_cast<std::size_t>(l) - 1].size());
        }
    }
}

TEST(OctreeBuild, PoolOverflowGrowsAndRebuilds) {
    const FragmentList list = cornellFragments(32);
    OctreeBuildOptions options;
    options.initialTileCapacity = 2;
    expectMatchesCpu(list, 32, options, 1);
    // The grown pool is kept: a second run on the same stage needs no rebuild.
    OctreeBuildStage stage(options);
    const GlBuffer fragments = list.upload();
    stage.run(fragments, list.count(), list.wordsPerFragment, 32);
    EXPECT_EQ(stage.rebuilds(), 1);
    EXPECT_GE(stage.tileCapacity(), stage.tileCount());
    stage.run(fragments, list.count(), list.wordsPerFragment, 32);
    EXPECT_EQ(stage.rebuilds(), 0);
    EXPECT_EQ(stage.nodesPerLevel(), CpuOctree(list.positions, 32).nodesPerLevel());
}

TEST(OctreeBuild, TooSmallBudgetIsAClearError) {
    const FragmentList list = cornellFragments(32);
    OctreeBuildOptions options;
    options.initialTileCapacity = 2;
    options.memoryBudgetBytes = 64 * 32;  // 64 tiles: far fewer than the box needs
    OctreeBuildStage stage(options);
    const GlBuffer fragments = list.upload();
    try {
        stage.run(fragments, list.count(), list.wordsPerFragment, 32);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("budget of 2048 bytes"), std::string::npos) << e.message();
    }
    options.initialTileCapacity = 65;
    OctreeBuildStage tooLarge(options);
    EXPECT_THROW(tooLarge.run(fragments, list.count(), list.wordsPerFragment, 32), Error);
    EXPECT_THROW(stage.run(fragments, list.count(), list.wordsPerFragment, 48), Error);
}

TEST(OctreeBuild, FragmentsBeyondOneRowOfWorkGroups) {
    // With at most 4 work groups per row (of 64), 20,000 fragments need a second dimension of
    // the dispatch grid (the same path as beyond llvmpipe's 65,535 groups, at a test's cost);
    // the last fragments alone touch one voxel, so a lost row would lose it.
    FragmentList list;
    list.wordsPerFragment = 1;
    std::mt19937 rng(5);
    std::uniform_int_distribution<unsigned> coord(0, 14);
    const std::size_t count = 20000;
    for (std::size_t i = 0; i < count; ++i)
        list.positions.push_back({coord(rng), coord(rng), coord(rng)});
    for (std::size_t i = count - 100; i < count; ++i)
        list.positions[i] = {15, 15, 15};
    OctreeBuildOptions options;
    options.maxGroupsX = 4;
    expectMatchesCpu(list, 16, options);
}

}  // namespace
}  // namespace svogi
