#pragma once
// Geometry of voxel sets on an N^3 grid, for judging a voxelizer against a reference beyond the
// overlap counts of core/compare/voxel_set_metrics.hpp: how far the voxels one side has and the
// other lacks lie from the other set (directed Hausdorff distance), and whether a voxelized closed
// surface holds water (a flood from outside the surface reaching its inside).
//
// Sets are linear voxel indices (VoxelGridMap::linearIndex: i + N (j + N k)), sorted ascending
// without duplicates, on a grid of N^3 voxels (1 <= N <= 1024). Distances are between voxel
// centres, in voxels. The memory each function states is checked against the CPU work limits
// (core/reference/cpu_work_limits.hpp) before it is allocated.

#include "core/reference/cpu_work_limits.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace svogi {

/// Directed Hausdorff distance h(from, to) = max over a in `from` of min over b in `to` of
/// |centre(a) - centre(b)|, in voxels, exact (Euclidean). 0 when `from` is empty; +infinity
/// when `from` is not empty and `to` is. Voxels of `from` that are also in `to` contribute 0,
/// so only the difference from \ to is searched. Throws svogi::Error for an index outside the
/// grid or a set that is not sorted without duplicates. Memory: an N^3-bit mask of `to` (16 MiB
/// at N = 512, 128 MiB at 1024) and a byte per 8^3 brick. Time: a search in growing shells
/// around each voxel of from \ to, voxel shells up to 8 voxels out, then brick shells, so a
/// voxel far from `to` costs bricks, not voxels; once one voxel of `to` is found no farther
/// than the largest distance so far, the search for that voxel stops.
double directedHausdorffVoxels(std::span<const std::uint64_t> from,
                               std::span<const std::uint64_t> to, int resolution,
                               const CpuWorkLimits& limits = CpuWorkLimits::defaults());

/// Neighbourhood of a flood: face neighbours (6) or face, edge and corner neighbours (26).
enum class VoxelConnectivity { Six = 6, TwentySix = 26 };

/// The empty voxels (not in `walls`) that a flood through empty voxels reaches from the grid's
/// outer layer (every empty voxel with i, j or k equal to 0 or N - 1 is a seed), with the
/// given neighbourhood; sorted. Iterative (no recursion): rows along i flooded 64 voxels at a
/// time until a fixpoint; two N^3-bit masks of memory (32 MiB at N = 512, 256 MiB at 1024) and
/// N^2 row numbers, plus the result. Throws svogi::Error for an index outside the grid or a
/// set that is not sorted without duplicates.
std::vector<std::uint64_t> floodFromOutside(
    std::span<const std::uint64_t> walls, int resolution, VoxelConnectivity connectivity,
    const CpuWorkLimits& limits = CpuWorkLimits::defaults());

/// A leak test: does a flood from outside reach the inside of a closed surface?
struct LeakTestResult {
    VoxelConnectivity connectivity = VoxelConnectivity::Six;
    std::uint64_t insideVoxels = 0;  ///< voxels of `inside` that are not walls
    std::uint64_t reached = 0;       ///< of which the flood reached
    bool leaks() const { return reached > 0; }
};

/// Floods from outside through the voxels that are not `walls` and counts the voxels of
/// `inside` (e.g. the voxel centres inside a closed mesh, validation/cgal_reference.hpp) that
/// are not walls and that the flood reaches.
LeakTestResult leakTest(std::span<const std::uint64_t> walls, std::span<const std::uint64_t> inside,
                        int resolution, VoxelConnectivity connectivity,
                        const CpuWorkLimits& limits = CpuWorkLimits::defaults());

}  // namespace svogi
