#include "core/reference/voxel_fragments.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <bit>
#include <tuple>

#include "shaders/shared/octree_types.h"

namespace svogi {

namespace {

// The record's fields as one tuple of words: word order is the comparison order.
auto recordKey(const VoxelFragment& f) {
    return std::make_tuple(f.voxel.x, f.voxel.y, f.voxel.z, f.albedo.r, f.albedo.g, f.albedo.b,
                           f.albedo.a, f.normalQ.x, f.normalQ.y, f.normalQ.z, f.emissionQ.x,
                           f.emissionQ.y, f.emissionQ.z);
}

constexpr std::uint32_t kNormalMax = 2 * kVoxelNormalScale;

}  // namespace

bool voxelFragmentLess(const VoxelFragment& a, const VoxelFragment& b) {
    return recordKey(a) < recordKey(b);
}

void sortVoxelFragments(std::vector<VoxelFragment>& fragments) {
    std::sort(fragments.begin(), fragments.end(), voxelFragmentLess);
}

std::uint32_t voxelFragmentWords(bool withEmission) {
    return SVOGI_FRAGMENT_WORDS + (withEmission ? SVOGI_FRAGMENT_EMISSION_WORDS : 0u);
}

std::uint32_t packVoxelPosition(const glm::uvec3& voxel) {
    SVOGI_CHECK(glm::all(glm::lessThanEqual(voxel, glm::uvec3(SVOGI_FRAGMENT_COORD_MASK))),
                "voxel fragment: voxel ({}, {}, {}) is beyond the record's {} bits per axis",
                voxel.x, voxel.y, voxel.z, SVOGI_FRAGMENT_COORD_BITS);
    return voxel.x | voxel.y << SVOGI_FRAGMENT_COORD_BITS |
           voxel.z << (2 * SVOGI_FRAGMENT_COORD_BITS);
}

glm::uvec3 unpackVoxelPosition(std::uint32_t word) {
    return {word & SVOGI_FRAGMENT_COORD_MASK,
            (word >> SVOGI_FRAGMENT_COORD_BITS) & SVOGI_FRAGMENT_COORD_MASK,
            (word >> (2 * SVOGI_FRAGMENT_COORD_BITS)) & SVOGI_FRAGMENT_COORD_MASK};
}

void packVoxelFragment(const VoxelFragment& f, bool withEmission, std::span<std::uint32_t> out) {
    SVOGI_CHECK_EQ(out.size(), std::size_t{voxelFragmentWords(withEmission)});
    SVOGI_CHECK(glm::all(glm::lessThanEqual(f.normalQ, glm::uvec3(kNormalMax))),
                "voxel fragment: normal ({}, {}, {}) is beyond {}", f.normalQ.x, f.normalQ.y,
                f.normalQ.z, kNormalMax);
    SVOGI_CHECK(glm::all(glm::lessThan(f.voxel, glm::uvec3(SVOGI_FRAGMENT_MAX_RESOLUTION))),
                "voxel fragment: voxel ({}, {}, {}) is beyond the record's {} voxels per axis",
                f.voxel.x, f.voxel.y, f.voxel.z, SVOGI_FRAGMENT_MAX_RESOLUTION);
    // The 11th bit of each axis goes into the spare bits (shared/octree_types.h).
    const glm::uvec3 high = f.voxel >> SVOGI_FRAGMENT_COORD_BITS;
    out[0] = packVoxelPosition(f.voxel & SVOGI_FRAGMENT_COORD_MASK) |
             high.x << SVOGI_FRAGMENT_HIGH_BIT | high.y << (SVOGI_FRAGMENT_HIGH_BIT + 1);
    out[1] = std::uint32_t{f.albedo.r} | std::uint32_t{f.albedo.g} << 8 |
             std::uint32_t{f.albedo.b} << 16 | std::uint32_t{f.albedo.a} << 24;
    out[2] =
        f.normalQ.x | f.normalQ.y << 10 | f.normalQ.z << 20 | high.z << SVOGI_FRAGMENT_HIGH_BIT;
    if (withEmission) {
        SVOGI_CHECK(glm::all(glm::lessThanEqual(f.emissionQ, glm::uvec3(kFragmentMaxEmission))),
                    "voxel fragment: emission ({}, {}, {}) units is not below 2^31", f.emissionQ.x,
                    f.emissionQ.y, f.emissionQ.z);
        for (int c = 0; c < 3; ++c)
            out[SVOGI_FRAGMENT_WORDS + static_cast<std::size_t>(c)] = f.emissionQ[c];
    }
}

VoxelFragment unpackVoxelFragment(std::span<const std::uint32_t> words, bool withEmission) {
    SVOGI_CHECK_EQ(words.size(), std::size_t{voxelFragmentWords(withEmission)});
    VoxelFragment f;
    const glm::uvec3 high =
        glm::uvec3(words[0] >> SVOGI_FRAGMENT_HIGH_BIT, words[0] >> (SVOGI_FRAGMENT_HIGH_BIT + 1),
                   words[2] >> SVOGI_FRAGMENT_HIGH_BIT) &
        1u;
    f.voxel = unpackVoxelPosition(words[0]) | high << SVOGI_FRAGMENT_COORD_BITS;
    for (int c = 0; c < 4; ++c)
        f.albedo[c] = static_cast<std::uint8_t>(words[1] >> (8 * c));
    f.normalQ = {words[2] & 1023u, (words[2] >> 10) & 1023u, (words[2] >> 20) & 1023u};
    if (withEmission)
        for (int c = 0; c < 3; ++c)
            f.emissionQ[c] = words[SVOGI_FRAGMENT_WORDS + static_cast<std::size_t>(c)];
    return f;
}

std::vector<std::uint32_t> packVoxelFragments(std::span<const VoxelFragment> fragments,
                                              bool withEmission) {
    const std::size_t stride = voxelFragmentWords(withEmission);
    std::vector<std::uint32_t> words(fragments.size() * stride);
    for (std::size_t i = 0; i < fragments.size(); ++i)
        packVoxelFragment(fragments[i], withEmission,
                          std::span<std::uint32_t>(words).subspan(i * stride, stride));
    return words;
}

std::vector<VoxelFragment> unpackVoxelFragments(std::span<const std::uint32_t> words,
                                                bool withEmission) {
    const std::size_t stride = voxelFragmentWords(withEmission);
    SVOGI_CHECK(words.size() % stride == 0,
                "voxel fragments: {} words is not a whole number of {}-word records", words.size(),
                stride);
    std::vector<VoxelFragment> fragments;
    fragments.reserve(words.size() / stride);
    for (std::size_t i = 0; i < words.size(); i += stride)
        fragments.push_back(unpackVoxelFragment(words.subspan(i, stride), withEmission));
    return fragments;
}

std::vector<VoxelFragment> cpuVoxelFragments(const Scene& scene, const VoxelGridMap& grid,
                                             const CpuVoxelizerOptions& options,
                                             CpuVoxelizerStats* stats) {
    const int n = grid.resolution();
    constexpr int kMax = SVOGI_FRAGMENT_MAX_RESOLUTION;
    SVOGI_CHECK(n >= 2 && n <= kMax && std::has_single_bit(static_cast<unsigned>(n)),
                "voxel fragments: resolution {} is not a power of two from 2 to {}", n, kMax);
    std::vector<VoxelFragment> fragments;
    const CpuVoxelizerStats s = forEachCpuFragment(scene, grid, options, [&](const CpuFragment& c) {
        VoxelFragment f;
        f.voxel = glm::uvec3(c.voxel);
        f.albedo = glm::u8vec4(c.albedo);
        f.normalQ = glm::uvec3(c.normal);
        // The dense sums take round(e / unit) <= 2^31; the record keeps it below 2^31.
        f.emissionQ = glm::uvec3(glm::min(c.emission, glm::u64vec3(kFragmentMaxEmission)));
        fragments.push_back(f);
    });
    if (stats != nullptr)
        *stats = s;
    return fragments;
}

std::vector<CpuVoxel> voxelsOfFragments(std::span<const VoxelFragment> fragments,
                                        const VoxelGridMap& grid, double emissionUnit) {
    std::vector<VoxelFragment> sorted(fragments.begin(), fragments.end());
    // Sorting by linear index groups each voxel's fragments; integer sums make the order
    // within a voxel irrelevant.
    std::sort(sorted.begin(), sorted.end(), [&](const VoxelFragment& a, const VoxelFragment& b) {
        return std::tuple(a.voxel.z, a.voxel.y, a.voxel.x) <
               std::tuple(b.voxel.z, b.voxel.y, b.voxel.x);
    });
    std::vector<CpuVoxel> voxels;
    for (const VoxelFragment& f : sorted) {
        const glm::ivec3 voxel(f.voxel);
        SVOGI_CHECK(grid.contains(voxel),
                    "fragment at voxel ({}, {}, {}) lies outside the {}^3 grid", voxel.x, voxel.y,
                    voxel.z, grid.resolution());
        if (voxels.empty() || voxels.back().voxel != voxel)
            voxels.push_back(CpuVoxel{.voxel = voxel});
        CpuVoxel& v = voxels.back();
        ++v.count;
        v.albedoSum += glm::u64vec4(f.albedo);
        v.normalSum += glm::u64vec3(f.normalQ);
        v.emissionSum += glm::u64vec3(f.emissionQ);
    }
    for (CpuVoxel& v : voxels)
        resolveCpuVoxelMeans(v, emissionUnit);
    return voxels;
}

}  // namespace svogi
