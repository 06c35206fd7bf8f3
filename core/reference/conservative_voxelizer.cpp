#include "core/reference/conservative_voxelizer.hpp"

#include "core/error.hpp"
#include "core/grid/voxel_box.hpp"
#include "core/reference/cpu_voxelizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace svogi {

namespace {

double l1(const glm::dvec3& a) {
    return std::abs(a.x) + std::abs(a.y) + std::abs(a.z);
}

// The triangle's vertices in grid coordinates, as the GPU sees them when `useFloat`.
std::array<glm::dvec3, 3> gridTriangle(const Mesh& mesh, std::size_t t, const VoxelGridMap& grid,
                                       const FloatGridTransform& transform, bool useFloat) {
    std::array<glm::dvec3, 3> p;
    for (std::size_t k = 0; k < 3; ++k) {
        const glm::vec3& world = mesh.positions[mesh.indices[3 * t + k]];
        p[k] = useFloat ? floatGridCoordinates(transform, world) : grid.toGrid(glm::dvec3(world));
    }
    return p;
}

// Voxels v with [v, v + 1] meeting [lo - grow, hi + grow] on every axis, clamped to the grid;
// empty (lo > hi on some axis) when the range misses it.
void voxelRange(const std::array<glm::dvec3, 3>& p, double grow, int n, glm::ivec3& lo,
                glm::ivec3& hi) {
    const glm::dvec3 mn = glm::min(p[0], glm::min(p[1], p[2])) - grow;
    const glm::dvec3 mx = glm::max(p[0], glm::max(p[1], p[2])) + grow;
    for (int i = 0; i < 3; ++i) {
        lo[i] = static_cast<int>(std::max(std::ceil(mn[i]) - 1.0, 0.0));
        hi[i] = static_cast<int>(std::min(std::floor(mx[i]), static_cast<double>(n - 1)));
    }
}

// A per-voxel bit mask of the grid, checked against the budget first.
std::vector<bool> voxelBits(const VoxelGridMap& grid, const CpuWorkLimits& limits,
                            const char* what) {
    limits.requireMemory(fmt::format("{}: the {}^3 voxel mask", what, grid.resolution()),
                         denseGridBytes(grid.resolution(), 1.0 / 8.0), "one bit per voxel");
    return std::vector<bool>(grid.voxelCount(), false);
}

// The indices of the set entries of a per-voxel mask, ascending; counted and checked against
// the budget before the list is allocated.
std::vector<std::uint64_t> setIndices(const std::vector<bool>& in, const CpuWorkLimits& limits,
                                      const char* what) {
    const auto count = static_cast<std::uint64_t>(std::count(in.begin(), in.end(), true));
    limits.requireMemory(fmt::format("{}: the list of {} voxels", what, count),
                         count * sizeof(std::uint64_t), "8 bytes per voxel of the set");
    std::vector<std::uint64_t> out;
    out.reserve(count);
    for (std::uint64_t i = 0; i < in.size(); ++i)
        if (in[i])
            out.push_back(i);
    return out;
}

}  // namespace

double triangleBoxSeparation(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                             const glm::dvec3& boxMin, const glm::dvec3& boxMax) {
    // Relative to the box centre, so the box is symmetric: radius on axis u is h . |u|.
    const glm::dvec3 centre = (boxMin + boxMax) * 0.5, h = (boxMax - boxMin) * 0.5;
    const std::array<glm::dvec3, 3> v = {a - centre, b - centre, c - centre};
    const std::array<glm::dvec3, 3> e = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
    std::array<glm::dvec3, 13> axes;
    axes[0] = {1, 0, 0};
    axes[1] = {0, 1, 0};
    axes[2] = {0, 0, 1};
    axes[3] = glm::cross(e[0], e[1]);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            axes[static_cast<std::size_t>(4 + 3 * i + j)] =
                glm::cross(e[static_cast<size_t>(i)], axes[static_cast<size_t>(j)]);
    double separation = -std::numeric_limits<double>::infinity();
    for (const glm::dvec3& axis : axes) {
        const double norm = l1(axis);
        if (norm == 0.0)
            continue;  // a zero axis (parallel edges, zero area) separates nothing
        const double p0 = glm::dot(axis, v[0]), p1 = glm::dot(axis, v[1]),
                     p2 = glm::dot(axis, v[2]);
        const double lo = std::min({p0, p1, p2}), hi = std::max({p0, p1, p2});
        const double r = glm::dot(h, glm::abs(axis));
        separation = std::max(separation, std::max(lo - r, -r - hi) / norm);
    }
    return separation;
}

bool triangleOverlapsBox(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                         const glm::dvec3& boxMin, const glm::dvec3& boxMax, double tolerance) {
    return triangleBoxSeparation(a, b, c, boxMin, boxMax) <= tolerance;
}

bool inSixSeparatingSet(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                        const glm::ivec3& voxel, double tolerance) {
    // The tolerance moves every test's boundary outwards by that distance (voxels), as if the
    // triangle were grown by it: each offset is scaled by the length of its (unnormalised) axis.
    const glm::dvec3 lo = glm::dvec3(voxel) - tolerance, hi = glm::dvec3(voxel) + 1.0 + tolerance;
    const glm::dvec3 centre = glm::dvec3(voxel) + 0.5;
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double nMax = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
    if (nMax == 0.0)
        return false;
    // (0) The closed box against the triangle's bounding box: the paper's loop runs over the
    // voxels of that box, and nothing below replaces it (the edge tests are one-sided).
    const glm::dvec3 tMin = glm::min(a, glm::min(b, c)), tMax = glm::max(a, glm::max(b, c));
    for (int i = 0; i < 3; ++i)
        if (tMin[i] > hi[i] || tMax[i] < lo[i])
            return false;
    // (a) The plane against the inner diamond: its support along n is (1/2) |n|_inf.
    if (std::abs(glm::dot(n, centre - a)) > 0.5 * nMax + tolerance * glm::length(n))
        return false;
    // (b) Per projection, the diamond must reach the inner side of each edge's line.
    const std::array<glm::dvec3, 3> p = {a - centre, b - centre, c - centre};
    for (int drop = 0; drop < 3; ++drop) {
        const int u = (drop + 1) % 3, w = (drop + 2) % 3;
        // With (u, w, drop) right-handed, the projection is counter-clockwise when n[drop] > 0,
        // so the inner normal of edge e is the left one, (-e_w, e_u); flipped when n[drop] < 0.
        // When n[drop] = 0 the projection is a segment and the three normals (two opposite
        // ones, or zero) ask that the diamond meet its line.
        const double orientation = n[drop] < 0.0 ? -1.0 : 1.0;
        for (std::size_t k = 0; k < 3; ++k) {
            const glm::dvec2 from(p[k][u], p[k][w]), to(p[(k + 1) % 3][u], p[(k + 1) % 3][w]);
            const glm::dvec2 normal = orientation * glm::dvec2(from.y - to.y, to.x - from.x);
            // Edge function at the diamond's point furthest along the normal (the centre is the
            // origin here): -normal . from + (1/2) max(|normal_u|, |normal_w|).
            const double reach = 0.5 * std::max(std::abs(normal.x), std::abs(normal.y)) +
                                 tolerance * glm::length(normal);
            if (reach - glm::dot(normal, from) < 0.0)
                return false;
        }
    }
    return true;
}

std::vector<std::uint64_t> conservativeTieBand(const Scene& scene, const VoxelGridMap& grid,
                                               double bracket, const CpuWorkLimits& limits) {
    constexpr const char* kWhat = "conservative tie band";
    SVOGI_CHECK(std::isfinite(bracket) && bracket >= 0.0,
                "conservative tie band: bracket {} voxels is not a finite number >= 0", bracket);
    const int n = grid.resolution();
    const FloatGridTransform transform = floatGridTransform(grid);
    std::vector<bool> in = voxelBits(grid, limits, kWhat);
    WorkTicker ticker(limits, kWhat);
    for (const Mesh& mesh : scene.meshes) {
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            const std::array<glm::dvec3, 3> pf = gridTriangle(mesh, t, grid, transform, true);
            const std::array<glm::dvec3, 3> pd = gridTriangle(mesh, t, grid, transform, false);
            // A voxel outside the bounding box grown by `bracket` has a box-axis gap above the
            // bracket, so the union of the two grown boxes holds every candidate.
            glm::ivec3 loF, hiF, loD, hiD;
            voxelRange(pf, bracket, n, loF, hiF);
            voxelRange(pd, bracket, n, loD, hiD);
            const glm::ivec3 lo = glm::min(loF, loD), hi = glm::max(hiF, hiD);
            // pf and pd differ by float rounding, far inside the slab's one-voxel margin.
            forEachVoxelNearTrianglePlane(pf, lo, hi, bracket, [&](const glm::ivec3& v) {
                const std::uint64_t i = grid.linearIndex(v);
                if (in[i])
                    return;
                ticker.tick();
                const glm::dvec3 boxMin(v), boxMax = boxMin + 1.0;
                const double sf = triangleBoxSeparation(pf[0], pf[1], pf[2], boxMin, boxMax);
                const double sd = triangleBoxSeparation(pd[0], pd[1], pd[2], boxMin, boxMax);
                if (std::min(std::abs(sf), std::abs(sd)) <= bracket)
                    in[i] = true;
            });
        }
    }
    return setIndices(in, limits, kWhat);
}

ConservativeVoxelization conservativeVoxelSet(const Scene& scene, const VoxelGridMap& grid,
                                              const ConservativeVoxelizerOptions& options,
                                              const CpuWorkLimits& limits) {
    constexpr const char* kWhat = "conservative voxel set";
    const int n = grid.resolution();
    const FloatGridTransform transform = floatGridTransform(grid);
    // The smallest separation per voxel over all triangles (N^3 doubles: fine for the test
    // grids this reference is meant for).
    limits.requireMemory(fmt::format("{}: the {}^3 separation grid", kWhat, n),
                         denseGridBytes(n, sizeof(double)), "8 bytes per voxel");
    WorkTicker ticker(limits, kWhat);
    std::vector<double> separation(grid.voxelCount(), std::numeric_limits<double>::infinity());
    ConservativeVoxelization out;
    for (const Mesh& mesh : scene.meshes) {
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            const std::array<glm::dvec3, 3> p =
                gridTriangle(mesh, t, grid, transform, options.floatGridCoordinates);
            ++out.triangles;
            if (glm::cross(p[1] - p[0], p[2] - p[0]) == glm::dvec3(0.0))
                ++out.zeroArea;
            glm::ivec3 lo, hi;
            voxelRange(p, std::max(options.tieBracket, 0.0), n, lo, hi);
            for (int z = lo.z; z <= hi.z; ++z)
                for (int y = lo.y; y <= hi.y; ++y)
                    for (int x = lo.x; x <= hi.x; ++x) {
                        const glm::ivec3 v(x, y, z);
                        const double s = triangleBoxSeparation(p[0], p[1], p[2], glm::dvec3(v),
                                                               glm::dvec3(v) + 1.0);
                        ++out.boxTests;
                        ticker.tick();
                        double& best = separation[grid.linearIndex(v)];
                        best = std::min(best, s);
                    }
        }
    }
    for (std::uint64_t i = 0; i < separation.size(); ++i) {
        if (separation[i] <= 0.0)
            out.voxels.push_back(i);
        else if (separation[i] <= options.tieBracket)
            out.bracket.push_back(i);
    }
    return out;
}

std::vector<std::uint64_t> sixSeparatingTieBand(const Scene& scene, const VoxelGridMap& grid,
                                                double bracket, const CpuWorkLimits& limits) {
    SVOGI_CHECK(std::isfinite(bracket) && bracket >= 0.0,
                "6-separating tie band: bracket {} voxels is not a finite number >= 0", bracket);
    constexpr const char* kWhat = "6-separating tie band";
    const int n = grid.resolution();
    const FloatGridTransform transform = floatGridTransform(grid);
    std::vector<bool> in = voxelBits(grid, limits, kWhat);
    WorkTicker ticker(limits, kWhat);
    for (const Mesh& mesh : scene.meshes) {
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            const std::array<glm::dvec3, 3> p = gridTriangle(mesh, t, grid, transform, true);
            glm::ivec3 lo, hi;
            voxelRange(p, bracket, n, lo, hi);
            forEachVoxelNearTrianglePlane(p, lo, hi, bracket, [&](const glm::ivec3& v) {
                const std::uint64_t i = grid.linearIndex(v);
                if (in[i])
                    return;
                ticker.tick();
                if (inSixSeparatingSet(p[0], p[1], p[2], v, bracket) &&
                    !inSixSeparatingSet(p[0], p[1], p[2], v, -bracket))
                    in[i] = true;
            });
        }
    }
    return setIndices(in, limits, kWhat);
}

std::vector<std::uint64_t> sixSeparatingVoxelSet(const Scene& scene, const VoxelGridMap& grid,
                                                 bool floatGridCoordinates, double tolerance,
                                                 const CpuWorkLimits& limits) {
    SVOGI_CHECK(std::isfinite(tolerance) && tolerance >= 0.0,
                "6-separating set: tolerance {} voxels is not a finite number >= 0", tolerance);
    constexpr const char* kWhat = "6-separating set";
    const int n = grid.resolution();
    const FloatGridTransform transform = floatGridTransform(grid);
    std::vector<bool> in = voxelBits(grid, limits, kWhat);
    WorkTicker ticker(limits, kWhat);
    for (const Mesh& mesh : scene.meshes) {
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            const std::array<glm::dvec3, 3> p =
                gridTriangle(mesh, t, grid, transform, floatGridCoordinates);
            glm::ivec3 lo, hi;
            voxelRange(p, tolerance, n, lo, hi);
            forEachVoxelNearTrianglePlane(p, lo, hi, tolerance, [&](const glm::ivec3& v) {
                const std::uint64_t i = grid.linearIndex(v);
                if (in[i])
                    return;
                ticker.tick();
                if (inSixSeparatingSet(p[0], p[1], p[2], v, tolerance))
                    in[i] = true;
            });
        }
    }
    return setIndices(in, limits, kWhat);
}

}  // namespace svogi
