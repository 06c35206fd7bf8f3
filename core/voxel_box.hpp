#pragma once
// A box of voxels [lo, hi) in a grid's voxel coordinates: the part of a volume that a moved
// light's re-injection and re-filtering cover (docs/stage_plan.md).

#include "core/bounds.hpp"
#include "core/voxel_grid_map.hpp"

#include <glm/glm.hpp>

#include <cstdint>

namespace svogi {

struct VoxelBox {
    glm::ivec3 lo{0};  ///< first voxel
    glm::ivec3 hi{0};  ///< one past the last voxel

    /// The whole grid of `resolution` voxels per side.
    static VoxelBox whole(int resolution) { return {glm::ivec3(0), glm::ivec3(resolution)}; }

    bool isEmpty() const { return hi.x <= lo.x || hi.y <= lo.y || hi.z <= lo.z; }
    glm::ivec3 size() const { return isEmpty() ? glm::ivec3(0) : hi - lo; }
    std::uint64_t voxelCount() const;
    bool contains(const glm::ivec3& voxel) const;
    /// The voxels of the next coarser level (half the resolution) whose 2x2x2 children
    /// include a voxel of this box: [lo / 2, (hi - 1) / 2 + 1).
    VoxelBox parent() const;
    bool operator==(const VoxelBox&) const = default;
};

/// The voxels of `grid` whose cells meet `bounds`, grown by marginVoxels on every side (for
/// float rounding in the shaders), clipped to the grid; empty when they miss it.
VoxelBox voxelBoxOf(const VoxelGridMap& grid, const Bounds3f& bounds, int marginVoxels = 1);

}  // namespace svogi
