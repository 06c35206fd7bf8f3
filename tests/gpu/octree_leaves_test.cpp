// Stage octree_leaves: the leaves of the Cornell box's octree (built on the GPU from the GPU's
// fragment list) equal the dense voxelizer's texels of the same cells, and a shuffled fragment
// list gives bit-identical leaf attributes (compared by cell: node order follows scheduling).
#include "gpu/octree/octree_leaves.hpp"
#include "core/error.hpp"
#include "core/grid/voxel_grid_map.hpp"
#include "core/reference/cpu_octree_bricks.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "core/reference/packed_attributes.hpp"
#include "core/reference/volume_filter.hpp"
#include "core/reference/voxel_fragments.hpp"
#include "core/scene/cornell_box.hpp"
#include "gl_test_environment.hpp"
#include "gpu/octree/octree_build.hpp"
#include "gpu/octree/voxel_fragment_list.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "shaders/shared/octree_types.h"
#include "tests/test_scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <numeric>
#include <random>
#include <tuple>
#include <vector>

using namespace svogi;

namespace {

struct Leaf {
    std::uint32_t albedo = 0;
    glm::vec4 normal{0.0f};
    glm::vec4 emission{0.0f};
};

using CellKey = std::tuple<unsigned, unsigned, unsigned>;

/// The leaves of one build, by cell.
std::map<CellKey, Leaf> leavesByCell(const OctreeBuildStage& build,
                                     const OctreeLeavesStage& leaves) {
    const std::vector<std::uint32_t> pool =
        build.nodePool().downloadValues<std::uint32_t>(0, build.tileCount() * 8u);
    const std::vector<OctreeNodeCell> cells = octreeNodeCells(pool, build.levelCount());
    const auto albedo = leaves.albedo().downloadValues<std::uint32_t>(0, leaves.leafCount());
    std::vector<glm::vec4> normal, emission(leaves.leafCount(), glm::vec4(0.0f));
    for (std::uint32_t word : leaves.normal().downloadValues<std::uint32_t>(0, leaves.leafCount()))
        normal.push_back(unpackLeafNormal(word));
    if (leaves.hasEmission()) {
        const auto words =
            leaves.emission().downloadValues<std::uint32_t>(0, 2 * std::size_t(leaves.leafCount()));
        for (std::uint32_t i = 0; i < leaves.leafCount(); ++i)
            emission[i] = glm::vec4(unpackLeafEmission(words[2 * i], words[2 * i + 1]), 0.0f);
    }
    std::map<CellKey, Leaf> result;
    for (std::uint32_t i = 0; i < leaves.leafCount(); ++i) {
        const OctreeNodeCell& nc = cells[leaves.firstLeafNode() + i];
        EXPECT_EQ(nc.level, build.levelCount() - 1) << "leaf slot " << i;
        result[{nc.cell.x, nc.cell.y, nc.cell.z}] = {albedo[i], normal[i], emission[i]};
    }
    return result;
}

struct Built {
    OctreeBuildStage build;
    OctreeLeavesStage leaves;
};

void buildLeaves(Built& b, const GlBuffer& fragments, std::uint32_t count, std::uint32_t words,
                 int resolution, double emissionUnit) {
    b.build.run(fragments, count, words, resolution);
    b.leaves.run(fragments, count, words, b.build, emissionUnit);
}

/// The Cornell box with voxel emission, voxelized into a fragment list at `resolution`.
struct CornellFragments {
    explicit CornellFragments(int resolution)
        : scene(test::cornellBoxWithVoxelEmission()),
          grid(VoxelGridMap::around(scene.bounds(), resolution)),
          gpuScene(scene) {
        fragments.run(gpuScene, grid);
    }
    Scene scene;
    VoxelGridMap grid;
    GpuScene gpuScene;
    VoxelFragmentListStage fragments;
};

void expectLeavesMatchDense(int resolution) {
    CornellFragments cornell(resolution);
    const VoxelGridMap& grid = cornell.grid;
    const GpuScene& gpuScene = cornell.gpuScene;
    const VoxelFragmentListStage& fragments = cornell.fragments;
    ASSERT_TRUE(fragments.hasEmission());
    Built b;
    buildLeaves(b, fragments.fragments(), fragments.fragmentCount(), fragments.wordsPerFragment(),
                resolution, fragments.emissionUnit());
    const std::map<CellKey, Leaf> leaves = leavesByCell(b.build, b.leaves);

    DenseVolume volume = DenseVolume::allocate(grid, true, std::size_t(1) << 30);
    VoxelizeStage voxelize;
    voxelize.run(gpuScene, volume);
    const auto albedo = volume.albedo.downloadValues<std::uint32_t>(GL_RGBA, GL_UNSIGNED_BYTE);
    const auto normal = volume.normal.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
    const auto emission = volume.emission.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);

    const auto n = static_cast<unsigned>(resolution);
    std::size_t occupiedDense = 0, occupiedLeaves = 0, mismatches = 0;
    for (unsigned z = 0; z < n; ++z)
        for (unsigned y = 0; y < n; ++y)
            for (unsigned x = 0; x < n; ++x) {
                const std::size_t t = x + n * (y + n * std::size_t(z));
                occupiedDense += normal[t].w > 0.0f ? 1 : 0;
                const auto it = leaves.find({x, y, z});
                if (it == leaves.end()) {
                    // No leaf node: the dense voxel must be empty.
                    EXPECT_EQ(normal[t].w, 0.0f) << x << " " << y << " " << z;
                    continue;
                }
                const Leaf& leaf = it->second;
                occupiedLeaves += leaf.normal.w > 0.0f ? 1 : 0;
                bool ok = leaf.albedo == albedo[t];
                for (int c = 0; c < 4; ++c) {
                    // The dense textures are RGBA16F and llvmpipe's image store rounds toward
                    // zero, not to nearest: within one half spacing (2 x halfRoundingError).
                    // The leaf normal is 10-10-10-2: each component within 1/1022 before
                    // the renormalisation (core/reference/packed_attributes.hpp), 2/1022 after.
                    ok = ok && std::abs(leaf.normal[c] - normal[t][c]) <=
                                   2.0f * halfRoundingError(leaf.normal[c]) + 2.0f / 1022.0f;
                    ok = ok && std::abs(leaf.emission[c] - emission[t][c]) <=
                                   2.0f * halfRoundingError(leaf.emission[c]);
                }
                if (!ok && ++mismatches <= 5)
                    ADD_FAILURE() << "leaf " << x << " " << y << " " << z << ": albedo " << std::hex
                                  << leaf.albedo << " vs " << albedo[t] << std::dec << ", normal "
                                  << leaf.normal.x << " " << leaf.normal.y << " " << leaf.normal.z
                                  << " vs " << normal[t].x << " " << normal[t].y << " "
                                  << normal[t].z << ", emission " << leaf.emission.x << " vs "
                                  << emission[t].x;
            }
    EXPECT_EQ(mismatches, 0u) << "at N = " << resolution;
    EXPECT_GT(occupiedDense, 0u);
    EXPECT_EQ(occupiedLeaves, occupiedDense);
}

}  // namespace

TEST(OctreeLeaves, CornellBoxLeavesEqualTheDenseVoxels) {
    expectLeavesMatchDense(32);
    expectLeavesMatchDense(64);
}

// 2048^3: each fragment, alone in its voxel, lands in the leaf of its cell, whichever of the
// 11th bits (octree_types.h: words 0 and 2) its position sets.
TEST(OctreeLeaves, A2048GridPutsEachFragmentInTheLeafOfItsCell) {
    std::mt19937 rng(11);
    std::uniform_int_distribution<unsigned> coord(0, 2047);
    std::map<CellKey, VoxelFragment> byCell;
    for (unsigned i = 0; byCell.size() < 320; ++i) {
        VoxelFragment f;
        const unsigned high = i % 8;
        f.voxel = {(coord(rng) & 1023u) | (high & 1u ? 1024u : 0u),
                   (coord(rng) & 1023u) | (high & 2u ? 1024u : 0u),
                   (coord(rng) & 1023u) | (high & 4u ? 1024u : 0u)};
        f.albedo = glm::u8vec4(i % 251, (7 * i) % 256, 200, 255);
        f.normalQ = {1022u, 511u, 511u};  // +x
        byCell[{f.voxel.x, f.voxel.y, f.voxel.z}] = f;
    }
    std::vector<VoxelFragment> fragments;
    for (const auto& [cell, f] : byCell)
        fragments.push_back(f);
    const std::vector<std::uint32_t> words = packVoxelFragments(fragments, false);
    const GlBuffer buffer = GlBuffer::fromValues("fragments_2048", std::span(words));
    Built b;
    buildLeaves(b, buffer, static_cast<std::uint32_t>(fragments.size()), SVOGI_FRAGMENT_WORDS, 2048,
                0.0);
    const std::map<CellKey, Leaf> leaves = leavesByCell(b.build, b.leaves);
    std::size_t occupied = 0;
    for (const auto& [cell, leaf] : leaves) {
        if (leaf.normal.w == 0.0f)
            continue;  // an empty sibling of an occupied leaf
        ++occupied;
        const auto it = byCell.find(cell);
        ASSERT_NE(it, byCell.end()) << "an occupied leaf at " << std::get<0>(cell) << " "
                                    << std::get<1>(cell) << " " << std::get<2>(cell);
        const glm::u8vec4 a = it->second.albedo;
        EXPECT_EQ(leaf.albedo, std::uint32_t{a.r} | std::uint32_t{a.g} << 8 |
                                   std::uint32_t{a.b} << 16 | std::uint32_t{a.a} << 24);
        EXPECT_GT(leaf.normal.x, 0.99f);
    }
    EXPECT_EQ(occupied, byCell.size());
}

TEST(OctreeLeaves, ShuffledFragmentsGiveBitIdenticalLeaves) {
    const int resolution = 64;
    const CornellFragments cornell(resolution);
    const VoxelFragmentListStage& fragments = cornell.fragments;
    const std::uint32_t count = fragments.fragmentCount();
    const std::uint32_t words = fragments.wordsPerFragment();
    const auto records =
        fragments.fragments().downloadValues<std::uint32_t>(0, std::size_t(count) * words);

    std::vector<std::uint32_t> order(count);
    std::iota(order.begin(), order.end(), 0u);
    std::mt19937 rng(1234);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<std::uint32_t> shuffled(records.size());
    for (std::uint32_t i = 0; i < count; ++i)
        std::copy_n(records.begin() + std::ptrdiff_t(order[i]) * words, words,
                    shuffled.begin() + std::ptrdiff_t(i) * words);
    const GlBuffer shuffledBuffer =
        GlBuffer::fromValues("shuffled_fragments", std::span<const std::uint32_t>(shuffled));

    Built a, b;
    buildLeaves(a, fragments.fragments(), count, words, resolution, fragments.emissionUnit());
    buildLeaves(b, shuffledBuffer, count, words, resolution, fragments.emissionUnit());
    const auto la = leavesByCell(a.build, a.leaves);
    const auto lb = leavesByCell(b.build, b.leaves);
    ASSERT_EQ(la.size(), lb.size());
    std::size_t differing = 0;
    for (const auto& [cell, leaf] : la) {
        const auto it = lb.find(cell);
        ASSERT_NE(it, lb.end());
        if (std::memcmp(&leaf, &it->second, sizeof(Leaf)) != 0)
            ++differing;
    }
    EXPECT_EQ(differing, 0u);
}

// Sums in chunks of leaf slots (OctreeLeavesOptions::sumChunkBytes; at 2048^3 the device's
// largest binding decides them) give the one binding's leaves and saved sums bit for bit, and a
// run from kept sums in chunks resolves the same leaves.
TEST(OctreeLeaves, LeavesSummedInChunksAreTheOneBindingsBitForBit) {
    const int resolution = 32;
    const CornellFragments cornell(resolution);
    const VoxelFragmentListStage& fragments = cornell.fragments;
    const std::uint32_t count = fragments.fragmentCount();
    const std::uint32_t words = fragments.wordsPerFragment();
    OctreeBuildStage build;
    build.run(fragments.fragments(), count, words, resolution);
    const auto run = [&](OctreeLeavesStage& leaves, const OctreeLeavesReuse& reuse) {
        leaves.run(fragments.fragments(), count, words, build, fragments.emissionUnit(), nullptr,
                   reuse);
        return std::make_pair(leaves.albedo().downloadValues<std::uint32_t>(0, leaves.leafCount()),
                              leaves.emission().downloadValues<std::uint32_t>(
                                  0, 2 * std::size_t(leaves.leafCount())));
    };
    OctreeLeavesStage whole, chunked(OctreeLeavesOptions{.sumChunkBytes = 4096});
    GlBuffer wholeSums, chunkedSums;
    const auto a = run(whole, {.saveSums = &wholeSums});
    const auto b = run(chunked, {.saveSums = &chunkedSums});
    EXPECT_EQ(whole.chunks(), 1u);
    // 14 words a slot: 73 slots a chunk.
    EXPECT_EQ(chunked.chunks(), (whole.leafCount() + 72) / 73);
    EXPECT_GT(chunked.chunks(), 10u);
    EXPECT_EQ(a, b);
    EXPECT_EQ(chunked.normal().downloadValues<std::uint32_t>(0, chunked.leafCount()),
              whole.normal().downloadValues<std::uint32_t>(0, whole.leafCount()));
    EXPECT_EQ(chunkedSums.downloadValues<std::uint32_t>(),
              wholeSums.downloadValues<std::uint32_t>());
    // From the kept sums alone (no fragment summed), in chunks.
    OctreeLeavesStage fromKept(OctreeLeavesOptions{.sumChunkBytes = 4096});
    const auto c =
        run(fromKept,
            {.firstFragment = count, .keptSums = &wholeSums, .keptLeaves = whole.leafCount()});
    EXPECT_EQ(a, c);
}

// One fragment record repeated n times, all in one leaf (a synthetic list: no scene holds 4.2
// million triangles in one voxel at a test's size): the leaf is the one-fragment leaf for 256,
// 65,536 and kVoxelMaxFragments fragments (past the 8- and 16-bit ranges, and the most the
// 32-bit normal sums hold, 1022 per fragment), and one fragment more is refused, never wrapped.
TEST(OctreeLeaves, ManyFragmentsInOneLeafAverageExactlyUpToTheSumsLimitAndAreRefusedPastIt) {
    const Scene scene = makeCornellBox();
    const int resolution = 16;
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), resolution);
    const GpuScene gpuScene(scene);
    VoxelFragmentListStage fragments;
    fragments.run(gpuScene, grid);
    const std::uint32_t words = fragments.wordsPerFragment();
    ASSERT_EQ(words, 3u);  // no voxel emission: the Cornell light's quad is its light's surface
    const auto records = fragments.fragments().downloadValues<std::uint32_t>(0, words);

    const auto leavesOf = [&](std::uint32_t n) {
        std::vector<std::uint32_t> repeated(std::size_t(n) * words);
        for (std::size_t i = 0; i < n; ++i)
            std::copy_n(records.begin(), words, repeated.begin() + std::ptrdiff_t(i * words));
        const GlBuffer list =
            GlBuffer::fromValues("repeated_fragment", std::span<const std::uint32_t>(repeated));
        Built b;
        buildLeaves(b, list, n, words, resolution, 0.0);
        return leavesByCell(b.build, b.leaves);
    };
    const auto one = leavesOf(1);
    std::size_t occupied = 0;
    Leaf single{};
    for (const auto& [cell, leaf] : one)
        if (leaf.normal.w > 0.0f) {
            ++occupied;
            single = leaf;
        }
    ASSERT_EQ(occupied, 1u);
    for (const std::uint32_t n : {256u, 65536u, kVoxelMaxFragments}) {
        std::size_t matching = 0, others = 0;
        for (const auto& [cell, leaf] : leavesOf(n)) {
            if (leaf.normal.w == 0.0f)
                continue;
            ++others;
            bool same = leaf.albedo == single.albedo;
            for (int c = 0; c < 3; ++c)
                same = same && std::abs(leaf.normal[c] - single.normal[c]) <= 1.0f / 1022.0f;
            matching += same ? 1 : 0;
        }
        EXPECT_EQ(others, 1u) << n;
        EXPECT_EQ(matching, 1u) << n << " fragments";
    }
    try {
        leavesOf(kVoxelMaxFragments + 1);
        FAIL() << "a leaf past its sums' range was resolved";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("beyond their 32-bit sums"), std::string::npos)
            << e.what();
    }
}
