#pragma once
// Comparison of a voxel set against a reference set (both as linear voxel indices,
// VoxelGridMap::linearIndex): counts, the voxels only one side has, and the usual overlap
// scores. Used to judge the GPU voxelizer's modes against
// core/reference/conservative_voxelizer.hpp.

#include "core/grid/voxel_grid_map.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace svogi {

struct VoxelSetMetrics {
    std::uint64_t testCount = 0;        ///< |T|
    std::uint64_t referenceCount = 0;   ///< |R|
    std::uint64_t common = 0;           ///< |T and R|
    std::vector<std::uint64_t> extra;   ///< T minus R, ascending
    std::vector<std::uint64_t> missed;  ///< R minus T, ascending
    double precision = 1.0;             ///< |T and R| / |T| (1 when T is empty)
    double recall = 1.0;                ///< |T and R| / |R| (1 when R is empty)
    double iou = 1.0;                   ///< |T and R| / |T or R| (1 when both are empty)
    double dice = 1.0;                  ///< 2 |T and R| / (|T| + |R|) (1 when both are empty)

    /// "test N, reference N, extra N, missed N, precision P, recall R, IoU I, Dice D".
    std::string summary() const;
};

/// The voxels as linear indices of `grid` (VoxelGridMap::linearIndex), sorted ascending: the
/// form every comparison here takes (the CGAL references list voxels as coordinates).
std::vector<std::uint64_t> sortedLinearIndices(const VoxelGridMap& grid,
                                               std::span<const glm::ivec3> voxels);

/// Compares `test` with `reference`; both are sorted and made unique first (copies).
VoxelSetMetrics compareVoxelSets(std::vector<std::uint64_t> test,
                                 std::vector<std::uint64_t> reference);

}  // namespace svogi
