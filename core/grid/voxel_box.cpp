#include "core/grid/voxel_box.hpp"

#include <algorithm>
#include <cmath>

namespace svogi {

std::uint64_t VoxelBox::voxelCount() const {
    const glm::ivec3 s = size();
    return static_cast<std::uint64_t>(s.x) * static_cast<std::uint64_t>(s.y) *
           static_cast<std::uint64_t>(s.z);
}

bool VoxelBox::contains(const glm::ivec3& v) const {
    return glm::all(glm::greaterThanEqual(v, lo)) && glm::all(glm::lessThan(v, hi));
}

VoxelBox VoxelBox::parent() const {
    if (isEmpty())
        return {};
    // lo, hi >= 0 in a grid, so >> is floor division.
    return {lo >> 1, ((hi - 1) >> 1) + 1};
}

VoxelBox voxelBoxOf(const VoxelGridMap& grid, const Bounds3f& bounds, int marginVoxels) {
    if (bounds.isEmpty())
        return {};
    const glm::dvec3 lo = grid.toGrid(glm::dvec3(bounds.min));
    const glm::dvec3 hi = grid.toGrid(glm::dvec3(bounds.max));
    const double n = grid.resolution();
    VoxelBox box;
    for (int i = 0; i < 3; ++i) {
        const double first = std::clamp(std::floor(lo[i]) - marginVoxels, 0.0, n);
        const double last = std::clamp(std::floor(hi[i]) + 1.0 + marginVoxels, 0.0, n);
        box.lo[i] = static_cast<int>(first);
        box.hi[i] = static_cast<int>(last);
    }
    return box.isEmpty() ? VoxelBox{} : box;
}

}  // namespace svogi
