#include "core/grid/voxel_grid_map.hpp"

#include "core/error.hpp"

#include <cmath>

namespace svogi {

VoxelGridMap VoxelGridMap::around(const Bounds3f& bounds, int resolution, int paddingVoxels) {
    SVOGI_CHECK(!bounds.isEmpty(), "cannot place a voxel grid around empty bounds");
    const glm::vec3 lo = bounds.min, hi = bounds.max;
    SVOGI_CHECK(std::isfinite(lo.x) && std::isfinite(lo.y) && std::isfinite(lo.z) &&
                    std::isfinite(hi.x) && std::isfinite(hi.y) && std::isfinite(hi.z),
                "cannot place a voxel grid around non-finite bounds");
    SVOGI_CHECK(paddingVoxels >= 0, "voxel padding {} is negative", paddingVoxels);
    SVOGI_CHECK(resolution > 2 * paddingVoxels,
                "grid resolution {} leaves no voxel inside a padding of {} on each side",
                resolution, paddingVoxels);
    // In double: float bounds of large scenes lose the last voxel's worth of precision
    // when subtracted, and the map must agree with itself at every face.
    const glm::dvec3 dlo(lo), dhi(hi);
    const glm::dvec3 size = dhi - dlo;
    const double longest = std::max(size.x, std::max(size.y, size.z));
    SVOGI_CHECK(longest > 0.0, "scene bounds have zero size: all vertices at one point");
    const double h = longest / static_cast<double>(resolution - 2 * paddingVoxels);
    const glm::dvec3 center = 0.5 * (dlo + dhi);
    return VoxelGridMap(center - 0.5 * h * static_cast<double>(resolution), h, resolution);
}

VoxelGridMap::VoxelGridMap(const glm::dvec3& origin, double voxelSize, int resolution)
    : m_origin(origin), m_voxelSize(voxelSize), m_resolution(resolution) {
    SVOGI_CHECK(voxelSize > 0.0 && std::isfinite(voxelSize), "voxel size {} is not positive",
                voxelSize);
    SVOGI_CHECK(resolution >= 1, "grid resolution {} is not positive", resolution);
}

uint64_t VoxelGridMap::voxelCount() const {
    const auto n = static_cast<uint64_t>(m_resolution);
    return n * n * n;
}

glm::dvec3 VoxelGridMap::toGrid(const glm::dvec3& worldPoint) const {
    return (worldPoint - m_origin) / m_voxelSize;
}

glm::dvec3 VoxelGridMap::toWorld(const glm::dvec3& gridPoint) const {
    return m_origin + gridPoint * m_voxelSize;
}

glm::ivec3 VoxelGridMap::voxelOf(const glm::dvec3& worldPoint) const {
    const glm::dvec3 g = glm::floor(toGrid(worldPoint));
    // Clamp before the cast: far-away points must not overflow int (undefined behaviour).
    const glm::dvec3 c = glm::clamp(g, glm::dvec3(-2147483647.0), glm::dvec3(2147483647.0));
    return glm::ivec3(c);
}

bool VoxelGridMap::contains(const glm::ivec3& v) const {
    return v.x >= 0 && v.y >= 0 && v.z >= 0 && v.x < m_resolution && v.y < m_resolution &&
           v.z < m_resolution;
}

glm::dvec3 VoxelGridMap::voxelMin(const glm::ivec3& v) const {
    return toWorld(glm::dvec3(v));
}

glm::dvec3 VoxelGridMap::voxelMax(const glm::ivec3& v) const {
    return toWorld(glm::dvec3(v) + 1.0);
}

glm::dvec3 VoxelGridMap::voxelCenter(const glm::ivec3& v) const {
    return toWorld(glm::dvec3(v) + 0.5);
}

uint64_t VoxelGridMap::linearIndex(const glm::ivec3& v) const {
    SVOGI_CHECK(contains(v), "voxel ({}, {}, {}) is outside the {}^3 grid", v.x, v.y, v.z,
                m_resolution);
    const auto n = static_cast<uint64_t>(m_resolution);
    return static_cast<uint64_t>(v.x) +
           n * (static_cast<uint64_t>(v.y) + n * static_cast<uint64_t>(v.z));
}

glm::ivec3 VoxelGridMap::voxelFromLinearIndex(uint64_t index) const {
    const auto n = static_cast<uint64_t>(m_resolution);
    SVOGI_CHECK(index < n * n * n, "linear voxel index {} is outside the {}^3 grid", index,
                m_resolution);
    return glm::ivec3(static_cast<int>(index % n), static_cast<int>((index / n) % n),
                      static_cast<int>(index / (n * n)));
}

}  // namespace svogi
