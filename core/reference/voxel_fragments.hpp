#pragma once
// The voxel fragment list on the CPU: the record layout of shaders/shared/octree_types.h
// (pack/unpack, bit for bit what the GPU's fragment-list output writes) and the reference
// list, the fragments of the voxelizer's rule (core/reference/cpu_voxelizer.hpp) quantised as the
// GPU quantises them. A fragment list's per-voxel sums are then exactly the dense voxelizer's sums,
// which is what lets an octree leaf equal the dense voxel.
//
// Record (uint32 words, array of structs; 3 words, or 6 for a scene with emission):
//   0: x | y << 10 | z << 20 (the low 10 bits), and the 11th bit of x and y in bits 30, 31;
//   1: r | g << 8 | b << 16 | a << 24 (round(v * 255));
//   2: normal x | y << 10 | z << 20 (round((n + 1) * 511), 0..1022), the 11th bit of z in 30;
//   3..5 (emission only): r, g, b as round(e / emission unit), clamped below 2^31 (the layout
//   keeps bit 31 free; the unit maps the largest emission to at most 2^31 units, so only a
//   scene whose largest emission is a power of two reaches the clamp, by one unit).

#include "core/grid/voxel_grid_map.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "core/scene/scene.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

#include <compare>
#include <cstdint>
#include <span>
#include <vector>

namespace svogi {

/// The largest emission value a record holds: 2^31 - 1 units.
inline constexpr std::uint32_t kFragmentMaxEmission = 0x7FFFFFFFu;

/// One voxel fragment, unpacked (every value as the record quantises it).
struct VoxelFragment {
    glm::uvec3 voxel{0u};      ///< 0..2047 per axis
    glm::u8vec4 albedo{0};     ///< albedo rgb and opacity in units of 1/255
    glm::uvec3 normalQ{0u};    ///< round((n + 1) * 511), 0..1022
    glm::uvec3 emissionQ{0u};  ///< units of the scene's emission unit, < 2^31; 0 without emission

    bool operator==(const VoxelFragment&) const = default;
};

/// Orders by voxel (x, then y, then z), then by the remaining words: the canonical order in
/// which two lists of the same fragments compare equal.
bool voxelFragmentLess(const VoxelFragment& a, const VoxelFragment& b);
/// Sorts into the canonical order.
void sortVoxelFragments(std::vector<VoxelFragment>& fragments);

/// Words per record: SVOGI_FRAGMENT_WORDS, plus SVOGI_FRAGMENT_EMISSION_WORDS with emission.
std::uint32_t voxelFragmentWords(bool withEmission);

/// A position of 10 bits per axis in one word, x | y << 10 | z << 20: word 0 of a record below
/// 1024, and the octree's tile cells. Throws svogi::Error for a coordinate over 1023.
std::uint32_t packVoxelPosition(const glm::uvec3& voxel);
glm::uvec3 unpackVoxelPosition(std::uint32_t word);

/// Writes one record into `out` (voxelFragmentWords(withEmission) words). Throws svogi::Error
/// for a value the record cannot hold (coordinate > 2047, normal > 1022, emission >= 2^31).
void packVoxelFragment(const VoxelFragment& fragment, bool withEmission,
                       std::span<std::uint32_t> out);
/// Reads one record (voxelFragmentWords(withEmission) words).
VoxelFragment unpackVoxelFragment(std::span<const std::uint32_t> words, bool withEmission);

/// A whole list, packed back to back.
std::vector<std::uint32_t> packVoxelFragments(std::span<const VoxelFragment> fragments,
                                              bool withEmission);
/// A whole list; words.size() must be a multiple of the record size (else svogi::Error).
std::vector<VoxelFragment> unpackVoxelFragments(std::span<const std::uint32_t> words,
                                                bool withEmission);

/// The reference fragment list of the scene over `grid` (N a power of two <= 2048, else
/// svogi::Error), in scene order; with stats, the rule's statistics (CpuVoxelizerStats).
std::vector<VoxelFragment> cpuVoxelFragments(const Scene& scene, const VoxelGridMap& grid,
                                             const CpuVoxelizerOptions& options = {},
                                             CpuVoxelizerStats* stats = nullptr);

/// The voxels of a fragment list: per voxel, the fixed-point sums of its fragments and the means
/// they resolve to (resolveCpuVoxelMeans: what the dense resolve and the octree's leaves
/// compute), ordered by linear index. Throws svogi::Error for a fragment outside `grid`.
std::vector<CpuVoxel> voxelsOfFragments(std::span<const VoxelFragment> fragments,
                                        const VoxelGridMap& grid, double emissionUnit);

}  // namespace svogi
