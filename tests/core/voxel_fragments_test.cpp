// The voxel fragment record (shaders/shared/octree_types.h) on the CPU: pack/unpack round trips
// bit for bit, out-of-range values are refused, and the reference list is the CPU voxelizer's
// rule fragment by fragment: its per-voxel sums are voxelizeOnCpu's sums.
#include "core/reference/voxel_fragments.hpp"
#include "tests/test_scenes.hpp"

#include "core/error.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "core/scene/cornell_box.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

namespace svogi {
namespace {

TEST(VoxelFragments, PackUnpackRoundTripsEveryField) {
    std::mt19937 random(3);
    const auto below = [&](std::uint32_t n) { return static_cast<std::uint32_t>(random() % n); };
    for (const bool withEmission : {false, true}) {
        std::vector<VoxelFragment> fragments;
        // The extremes of every field, then random values.
        fragments.push_back({glm::uvec3(2047u), glm::u8vec4(255), glm::uvec3(1022u),
                             withEmission ? glm::uvec3(kFragmentMaxEmission) : glm::uvec3(0u)});
        fragments.push_back({glm::uvec3(1023u), glm::u8vec4(255), glm::uvec3(1022u),
                             withEmission ? glm::uvec3(kFragmentMaxEmission) : glm::uvec3(0u)});
        fragments.push_back({glm::uvec3(0u), glm::u8vec4(0), glm::uvec3(0u), glm::uvec3(0u)});
        for (int i = 0; i < 1000; ++i) {
            VoxelFragment f;
            f.voxel = {below(2048), below(2048), below(2048)};
            f.albedo = glm::u8vec4(below(256), below(256), below(256), below(256));
            f.normalQ = {below(1023), below(1023), below(1023)};
            if (withEmission)
                f.emissionQ = {below(1u << 31), below(1u << 31), below(1u << 31)};
            fragments.push_back(f);
        }
        const std::vector<std::uint32_t> words = packVoxelFragments(fragments, withEmission);
        ASSERT_EQ(words.size(), fragments.size() * (withEmission ? 6u : 3u));
        EXPECT_EQ(unpackVoxelFragments(words, withEmission), fragments);
    }
}

TEST(VoxelFragments, RecordLayoutIsTheContractsBitForBit) {
    const VoxelFragment f{{1u, 2u, 3u}, {4, 5, 6, 7}, {8u, 9u, 10u}, {11u, 12u, 13u}};
    std::vector<std::uint32_t> words(6);
    packVoxelFragment(f, true, words);
    EXPECT_EQ(words[0], 1u | 2u << 10 | 3u << 20);
    EXPECT_EQ(words[1], 4u | 5u << 8 | 6u << 16 | 7u << 24);
    EXPECT_EQ(words[2], 8u | 9u << 10 | 10u << 20);
    EXPECT_EQ(words[3], 11u);
    EXPECT_EQ(words[4], 12u);
    EXPECT_EQ(words[5], 13u);
    EXPECT_EQ(unpackVoxelPosition(packVoxelPosition({1023u, 0u, 511u})),
              glm::uvec3(1023u, 0u, 511u));
    // The 11th bit of x and y in bits 30 and 31 of word 0, of z in bit 30 of word 2; below 1024
    // the words are the 10-bit layout's.
    const VoxelFragment high{{1024u + 1u, 1024u + 2u, 1024u + 3u}, {4, 5, 6, 7}, {8u, 9u, 10u}, {}};
    packVoxelFragment(high, false, std::span(words).first(3));
    EXPECT_EQ(words[0], 1u | 2u << 10 | 3u << 20 | 1u << 30 | 1u << 31);
    EXPECT_EQ(words[2], 8u | 9u << 10 | 10u << 20 | 1u << 30);
    const VoxelFragment onlyZ{{5u, 6u, 2047u}, {}, {1022u, 1022u, 1022u}, {}};
    packVoxelFragment(onlyZ, false, std::span(words).first(3));
    EXPECT_EQ(words[0], 5u | 6u << 10 | 1023u << 20);
    EXPECT_EQ(words[2], 1022u | 1022u << 10 | 1022u << 20 | 1u << 30);
    EXPECT_EQ(unpackVoxelFragment(std::span(words).first(3), false), onlyZ);
}

TEST(VoxelFragments, ValuesTheRecordCannotHoldThrow) {
    std::vector<std::uint32_t> words(6);
    EXPECT_THROW(packVoxelPosition({1024u, 0u, 0u}), Error);
    EXPECT_THROW(packVoxelFragment({{0u, 2048u, 0u}, {}, {}, {}}, true, words), Error);
    EXPECT_THROW(packVoxelFragment({{0u, 0u, 0u}, {}, {1023u, 0u, 0u}, {}}, true, words), Error);
    EXPECT_THROW(packVoxelFragment({{0u, 0u, 0u}, {}, {}, {1u << 31, 0u, 0u}}, true, words), Error);
    EXPECT_THROW(unpackVoxelFragments(std::vector<std::uint32_t>(7), true), Error);
}

TEST(VoxelFragments, ReferenceListSumsToTheCpuVoxelizersSums) {
    const Scene box = test::cornellBoxWithVoxelEmission();
    const VoxelGridMap grid = VoxelGridMap::around(box.bounds(), 32);
    CpuVoxelizerStats stats;
    const std::vector<VoxelFragment> fragments = cpuVoxelFragments(box, grid, {}, &stats);
    const CpuVoxelization cpu = voxelizeOnCpu(box, grid);
    ASSERT_EQ(fragments.size(), stats.fragments);
    ASSERT_GT(cpu.emissionUnit, 0.0);
    struct Sums {
        std::uint32_t count = 0;
        glm::u64vec4 albedo{0};
        glm::u64vec3 normal{0}, emission{0};
    };
    std::map<std::uint64_t, Sums> sums;
    for (const VoxelFragment& f : fragments) {
        Sums& s = sums[grid.linearIndex(glm::ivec3(f.voxel))];
        ++s.count;
        s.albedo += glm::u64vec4(f.albedo);
        s.normal += glm::u64vec3(f.normalQ);
        s.emission += glm::u64vec3(f.emissionQ);
    }
    ASSERT_EQ(sums.size(), cpu.voxels.size());
    std::size_t emissive = 0;
    for (const CpuVoxel& v : cpu.voxels) {
        const Sums& s = sums.at(grid.linearIndex(v.voxel));
        EXPECT_EQ(s.count, v.count);
        EXPECT_EQ(s.albedo, v.albedoSum);
        EXPECT_EQ(s.normal, v.normalSum);
        EXPECT_EQ(s.emission, v.emissionSum);
        emissive += v.emissionSum.x > 0 ? 1 : 0;
    }
    EXPECT_GT(emissive, 0u);
}

TEST(VoxelFragments, ResolutionMustBeAPowerOfTwoUpTo2048) {
    const Scene box = makeCornellBox();
    EXPECT_THROW(cpuVoxelFragments(box, VoxelGridMap::around(box.bounds(), 48)), Error);
    EXPECT_THROW(cpuVoxelFragments(box, VoxelGridMap::around(box.bounds(), 4096)), Error);
}

}  // namespace
}  // namespace svogi
