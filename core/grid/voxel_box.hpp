#pragma once
// A box of voxels [lo, hi) in a grid's voxel coordinates: the part of a volume that a moved
// light's re-injection and re-filtering cover (docs/stage_plan.md).

#include "core/grid/voxel_grid_map.hpp"
#include "core/scene/bounds.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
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

/// Calls visit(voxel) for the voxels of the inclusive range [lo, hi] that lie near the plane of
/// the triangle p (grid units): per column along the normal's dominant axis, those whose box
/// grown by `grow` meets the slab of the plane, widened by one voxel on each side for rounding,
/// so about 5 voxels per column instead of the range's whole depth. Every voxel of the range
/// whose grown box meets the triangle is visited (a superset: the caller's exact test decides).
/// A triangle whose normal double arithmetic does not give reliably (the sine of its angle at
/// p[0] below 1e-6, zero area included) visits the whole range. Why: the references' loops
/// over each triangle's voxel box cost its volume, which for a triangle across an N^3 grid is
/// N^3 tests instead of about 5 N^2.
template <typename Visit>
void forEachVoxelNearTrianglePlane(const std::array<glm::dvec3, 3>& p, const glm::ivec3& lo,
                                   const glm::ivec3& hi, double grow, Visit&& visit) {
    if (hi.x < lo.x || hi.y < lo.y || hi.z < lo.z)
        return;
    const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const glm::dvec3 n = glm::cross(e1, e2);
    const glm::dvec3 an = glm::abs(n);
    const int d = an.x >= an.y && an.x >= an.z ? 0 : (an.y >= an.z ? 1 : 2);
    if (!(glm::length(n) > 1e-6 * glm::length(e1) * glm::length(e2)) || !std::isfinite(n[d])) {
        for (int z = lo.z; z <= hi.z; ++z)
            for (int y = lo.y; y <= hi.y; ++y)
                for (int x = lo.x; x <= hi.x; ++x)
                    visit(glm::ivec3(x, y, z));
        return;
    }
    const int u = (d + 1) % 3, w = (d + 2) % 3;
    // A box (half-size 1/2 + grow) meets the plane when |n . (centre - p0)| <= its support.
    const double support = (0.5 + std::max(grow, 0.0)) * (an.x + an.y + an.z);
    glm::ivec3 v;
    for (int a = lo[u]; a <= hi[u]; ++a)
        for (int b = lo[w]; b <= hi[w]; ++b) {
            const double s = n[u] * (a + 0.5 - p[0][u]) + n[w] * (b + 0.5 - p[0][w]);
            double k0 = p[0][d] - 0.5 + (-support - s) / n[d];
            double k1 = p[0][d] - 0.5 + (support - s) / n[d];
            if (k0 > k1)
                std::swap(k0, k1);
            k0 = std::clamp(std::floor(k0) - 1.0, static_cast<double>(lo[d]),
                            static_cast<double>(hi[d]) + 1.0);
            k1 = std::clamp(std::ceil(k1) + 1.0, static_cast<double>(lo[d]) - 1.0,
                            static_cast<double>(hi[d]));
            v[u] = a;
            v[w] = b;
            for (int k = static_cast<int>(k0); k <= static_cast<int>(k1); ++k) {
                v[d] = k;
                visit(v);
            }
        }
}

}  // namespace svogi
