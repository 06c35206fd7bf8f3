#pragma once
// The map between world space and the voxel grid (docs/architecture.md, Conventions): the grid is a
// cube of N^3 voxels around the scene's bounds; voxel (i, j, k) covers the half-open box
// [origin + h*(i,j,k), origin + h*(i+1,j+1,k+1)). The GPU voxelizer and every CPU
// reference use this one map, so that their voxel sets can be compared cell by cell.

#include "core/scene/bounds.hpp"

#include <glm/glm.hpp>

#include <cstdint>

namespace svogi {

class VoxelGridMap {
  public:
    /// A cube of `resolution`^3 voxels centred on the bounds, with `paddingVoxels` empty
    /// voxels between the bounds' longest axis and the cube's faces. Throws svogi::Error for
    /// empty or non-finite bounds, a resolution < 1 + 2 * padding, or a zero-size scene.
    static VoxelGridMap around(const Bounds3f& bounds, int resolution, int paddingVoxels = 1);

    /// An explicit grid: origin of voxel (0,0,0), edge length h of one voxel, N.
    VoxelGridMap(const glm::dvec3& origin, double voxelSize, int resolution);

    const glm::dvec3& origin() const { return m_origin; }
    double voxelSize() const { return m_voxelSize; }
    int resolution() const { return m_resolution; }
    /// Edge length of the whole cube, N * h.
    double extent() const { return m_voxelSize * m_resolution; }
    uint64_t voxelCount() const;

    /// Continuous grid coordinates: (p - origin) / h. Voxel (i,j,k) spans [i, i+1) etc.
    glm::dvec3 toGrid(const glm::dvec3& worldPoint) const;
    glm::dvec3 toWorld(const glm::dvec3& gridPoint) const;
    /// The voxel that contains the point: floor((p - origin) / h). A point exactly on a
    /// voxel face belongs to the voxel above it (half-open boxes). May lie outside the grid.
    glm::ivec3 voxelOf(const glm::dvec3& worldPoint) const;
    bool contains(const glm::ivec3& voxel) const;
    /// World-space box of a voxel, [min, max).
    glm::dvec3 voxelMin(const glm::ivec3& voxel) const;
    glm::dvec3 voxelMax(const glm::ivec3& voxel) const;
    glm::dvec3 voxelCenter(const glm::ivec3& voxel) const;
    /// Row-major linear index i + N*(j + N*k), for voxels inside the grid.
    uint64_t linearIndex(const glm::ivec3& voxel) const;
    glm::ivec3 voxelFromLinearIndex(uint64_t index) const;

  private:
    glm::dvec3 m_origin;
    double m_voxelSize;
    int m_resolution;
};

}  // namespace svogi
