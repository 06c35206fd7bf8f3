#pragma once
// The voxel set a GPU voxelizer produced, read back as sorted linear indices
// (VoxelGridMap::linearIndex), for comparison with the CPU references: shared by the GPU tests
// and the validation GPU tests. Header-only, so both test binaries can use it.

#include "core/grid/voxel_grid_map.hpp"
#include "core/reference/voxel_fragments.hpp"
#include "gpu/octree/voxel_fragment_list.hpp"
#include "gpu/voxelize/dense_volume.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace svogi::test {

/// Occupied voxels of a dense volume (normal.w = 1 where a fragment landed).
inline std::vector<std::uint64_t> occupiedVoxels(const DenseVolume& volume) {
    return volume.occupiedVoxels();
}

/// The distinct voxels of the fragment list's last run.
inline std::vector<std::uint64_t> fragmentVoxels(const VoxelFragmentListStage& stage,
                                                 const VoxelGridMap& grid) {
    const std::vector<std::uint32_t> words = stage.fragments().downloadValues<std::uint32_t>(
        0, std::size_t{stage.fragmentCount()} * stage.wordsPerFragment());
    std::vector<std::uint64_t> set;
    for (const VoxelFragment& f : unpackVoxelFragments(words, stage.hasEmission()))
        set.push_back(grid.linearIndex(glm::ivec3(f.voxel)));
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
    return set;
}

}  // namespace svogi::test
