#include "validation/cgal_reference.hpp"

#include "core/error.hpp"
#include "core/grid/voxel_box.hpp"
#include "validation/position_weld.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>

namespace svogi {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

Point toPoint(const glm::dvec3& p) {
    return Point(p.x, p.y, p.z);
}

CGAL::Bbox_3 toBbox(const glm::dvec3& lo, const glm::dvec3& hi) {
    return CGAL::Bbox_3(lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
}

// What CGAL's solid-set structures take, estimated from their layouts with a margin (not
// profiled): the soup (Point_3 and a 3-index polygon), orient_polygon_soup's edge maps, the
// Surface_mesh (3 halfedges, a face, a vertex and their properties), the self-intersection
// test's face boxes (a re-oriented soup) and Side_of_triangle_mesh's AABB tree.
constexpr uint64_t kSolidBytesPerTriangle = 700;
constexpr uint64_t kSolidBytesPerVertex = 150;

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A dense N^3 byte mask, checked against the budget first.
std::vector<uint8_t> voxelMask(const VoxelGridMap& map, const CpuWorkLimits& limits,
                               const char* what) {
    limits.requireMemory(fmt::format("{}: the {}^3 voxel mask", what, map.resolution()),
                         denseGridBytes(map.resolution(), 1.0), "one byte per voxel of the grid");
    return std::vector<uint8_t>(map.voxelCount(), 0);
}

// Marks voxels in a dense N^3 byte mask and returns them in linear-index order, which is the
// sorted order of voxelIndexLess, without a sort. The list is counted and checked against the
// budget before it is allocated.
std::vector<glm::ivec3> maskToVoxels(const std::vector<uint8_t>& mask, const VoxelGridMap& map,
                                     const CpuWorkLimits& limits, const char* what) {
    const auto count = static_cast<uint64_t>(
        std::count_if(mask.begin(), mask.end(), [](uint8_t m) { return m != 0; }));
    // The list, then the linear indices the caller sorts it into.
    limits.requireMemory(fmt::format("{}: the list of {} voxels", what, count),
                         count * (sizeof(glm::ivec3) + sizeof(uint64_t)),
                         "20 bytes per voxel of the set");
    std::vector<glm::ivec3> voxels;
    voxels.reserve(count);
    for (uint64_t index = 0; index < mask.size(); ++index)
        if (mask[index])
            voxels.push_back(map.voxelFromLinearIndex(index));
    return voxels;
}

// The solid set's soup of one mesh, each index mapped through `vertexOf` (the weld; null:
// as indexed). A triangle that repeats a vertex once mapped is left out (see the header).
std::vector<std::array<size_t, 3>> soupPolygons(const Mesh& mesh,
                                                const std::vector<uint32_t>* vertexOf) {
    std::vector<std::array<size_t, 3>> polygons;
    polygons.reserve(mesh.triangleCount());
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        std::array<size_t, 3> idx{};
        for (int c = 0; c < 3; ++c) {
            const uint32_t index = mesh.indices[3 * t + static_cast<size_t>(c)];
            idx[static_cast<size_t>(c)] = vertexOf ? (*vertexOf)[index] : index;
        }
        if (idx[0] != idx[1] && idx[1] != idx[2] && idx[2] != idx[0])
            polygons.push_back(idx);
    }
    return polygons;
}

// A soup made into a closed, consistently oriented surface mesh, or why it cannot be.
struct ClosedSurface {
    SurfaceMesh surface;
    bool reoriented = false;
    bool noTriangles = false;  ///< every triangle repeated a vertex
    std::string refusal;       ///< empty when `surface` is closed and manifold
};

ClosedSurface closedSurfaceOf(std::span<const glm::vec3> positions,
                              std::vector<std::array<size_t, 3>> polygons,
                              const std::string& where) {
    namespace PMP = CGAL::Polygon_mesh_processing;
    ClosedSurface out;
    if (polygons.empty()) {
        out.noTriangles = true;
        out.refusal = fmt::format(
            "{}: open mesh: no solid reference (every triangle repeats a vertex position)", where);
        return out;
    }
    std::vector<Point> points;
    points.reserve(positions.size());
    for (const glm::vec3& p : positions)
        points.push_back(toPoint(glm::dvec3(p)));
    // A soup whose faces are inconsistently oriented (CGAL's *-shuffled meshes) still has a
    // well-defined inside when it is closed and manifold: orient it, then orient the whole
    // to bound a volume. orient_polygon_soup returns false when it had to duplicate points
    // to make the soup manifold; that soup has no inside, and is refused as before. No
    // other repair: the triangles stay the ones the GPU is given.
    const std::string nonManifold = fmt::format(
        "{}: open mesh: no solid reference (the triangles are not a manifold polygon mesh, even "
        "once oriented)",
        where);
    bool manifold = true;
    if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
        manifold = PMP::orient_polygon_soup(points, polygons);
        if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
            out.refusal = nonManifold;
            return out;
        }
        out.reoriented = true;
    }
    // Border edges are the first reason to give, before a non-manifold vertex or edge: a mesh
    // with holes is open whether or not its holes also touch at a corner (as they do in
    // elephant-with-holes.off once welded).
    PMP::polygon_soup_to_polygon_mesh(points, polygons, out.surface);
    if (!CGAL::is_closed(out.surface)) {
        out.refusal = fmt::format("{}: open mesh: no solid reference (it has border edges)", where);
        return out;
    }
    if (!manifold) {
        out.refusal = nonManifold;
        return out;
    }
    if (out.reoriented) {
        // orient_to_bound_a_volume requires a surface free of self-intersections, a
        // precondition CGAL does not check in a release build: two coincident faces (a triangle
        // written twice, which orient_polygon_soup turns into a closed zero-volume pillow) made
        // it crash (the CLI fuzz, seed 11). A self-intersecting surface has no inside to orient
        // towards, so it gets no solid reference.
        if (PMP::does_self_intersect(out.surface)) {
            out.refusal = fmt::format(
                "{}: no solid reference (once oriented, its triangles intersect each other, so "
                "which side is inside is not defined)",
                where);
            return out;
        }
        PMP::orient_to_bound_a_volume(out.surface);
    }
    return out;
}

}  // namespace

bool voxelIndexLess(const glm::ivec3& a, const glm::ivec3& b) {
    return std::array{a.z, a.y, a.x} < std::array{b.z, b.y, b.x};
}

bool triangleMeetsClosedBox(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                            const glm::dvec3& lo, const glm::dvec3& hi) {
    const CGAL::Bbox_3 box = toBbox(lo, hi);
    const Point pa = toPoint(a), pb = toPoint(b), pc = toPoint(c);
    // CGAL's triangle-box test goes through the supporting plane, which a collinear triangle
    // does not have; such a triangle is the union of its edges.
    if (!CGAL::collinear(pa, pb, pc))
        return CGAL::do_intersect(Kernel::Triangle_3(pa, pb, pc), box);
    const std::array<std::pair<Point, Point>, 3> edges{{{pa, pb}, {pb, pc}, {pc, pa}}};
    for (const auto& [p, q] : edges) {
        if (p == q) {
            if (lo.x <= p.x() && p.x() <= hi.x && lo.y <= p.y() && p.y() <= hi.y && lo.z <= p.z() &&
                p.z() <= hi.z)
                return true;
        } else if (CGAL::do_intersect(Kernel::Segment_3(p, q), box)) {
            return true;
        }
    }
    return false;
}

std::vector<glm::ivec3> cgalConservativeVoxels(const Scene& scene, const VoxelGridMap& map,
                                               double* seconds,
                                               const std::function<void(double)>& progress,
                                               const CpuWorkLimits& limits) {
    constexpr const char* kWhat = "CGAL conservative set";
    const auto start = std::chrono::steady_clock::now();
    const int n = map.resolution();
    std::vector<uint8_t> mask = voxelMask(map, limits, kWhat);
    WorkTicker ticker(limits, kWhat);
    const double triangles = static_cast<double>(std::max<size_t>(scene.triangleCount(), 1));
    size_t done = 0;
    for (const Mesh& mesh : scene.meshes) {
        for (size_t t = 0; t < mesh.triangleCount(); ++t, ++done) {
            if (progress)  // ProgressReporter prints at most every 2 s; a triangle can be slow
                progress(static_cast<double>(done) / triangles);
            const glm::dvec3 a(mesh.positions[mesh.indices[3 * t + 0]]);
            const glm::dvec3 b(mesh.positions[mesh.indices[3 * t + 1]]);
            const glm::dvec3 c(mesh.positions[mesh.indices[3 * t + 2]]);
            const glm::dvec3 lo = glm::min(a, glm::min(b, c));
            const glm::dvec3 hi = glm::max(a, glm::max(b, c));
            const CGAL::Bbox_3 triBox = toBbox(lo, hi);
            // toGrid rounds, so widen the candidate range by one voxel on each side; the
            // exact bounding-box overlap below removes the extra voxels cheaply.
            const glm::ivec3 first = glm::clamp(glm::ivec3(glm::floor(map.toGrid(lo))) - 1,
                                                glm::ivec3(0), glm::ivec3(n - 1));
            const glm::ivec3 last = glm::clamp(glm::ivec3(glm::floor(map.toGrid(hi))) + 1,
                                               glm::ivec3(0), glm::ivec3(n - 1));
            // Only the voxels near the triangle's plane (in grid units; the slab's one-voxel
            // margin covers toGrid's rounding) can meet it.
            const std::array<glm::dvec3, 3> grid = {map.toGrid(a), map.toGrid(b), map.toGrid(c)};
            forEachVoxelNearTrianglePlane(grid, first, last, 0.0, [&](const glm::ivec3& v) {
                const uint64_t index = map.linearIndex(v);
                if (mask[index])
                    return;
                ticker.tick();
                const glm::dvec3 vlo = map.voxelMin(v), vhi = map.voxelMax(v);
                if (CGAL::do_overlap(triBox, toBbox(vlo, vhi)) &&
                    triangleMeetsClosedBox(a, b, c, vlo, vhi))
                    mask[index] = 1;
            });
        }
    }
    std::vector<glm::ivec3> voxels = maskToVoxels(mask, map, limits, kWhat);
    if (seconds)
        *seconds = secondsSince(start);
    return voxels;
}

std::vector<glm::ivec3> cgalSolidVoxels(const Scene& scene, const VoxelGridMap& map,
                                        double* seconds,
                                        const std::function<void(double)>& progress,
                                        SolidSetNotes* notes, const CpuWorkLimits& limits) {
    constexpr const char* kWhat = "CGAL solid set";
    const auto start = std::chrono::steady_clock::now();
    const int n = map.resolution();
    std::vector<uint8_t> mask = voxelMask(map, limits, kWhat);
    WorkTicker ticker(limits, kWhat, 256);
    size_t meshIndex = 0;
    for (const Mesh& mesh : scene.meshes) {
        // The mesh's vertex count bounds both soups' (welded and as indexed).
        limits.requireMemory(
            fmt::format("{}: CGAL's soup, orientation maps, surface mesh and AABB tree of mesh "
                        "'{}' ({} triangles, {} vertices)",
                        kWhat, mesh.name, mesh.triangleCount(), mesh.positions.size()),
            mesh.triangleCount() * kSolidBytesPerTriangle +
                mesh.positions.size() * kSolidBytesPerVertex,
            fmt::format("about {} bytes per triangle and {} per vertex", kSolidBytesPerTriangle,
                        kSolidBytesPerVertex));
        const std::string where = fmt::format("mesh '{}' of {}", mesh.name, scene.source.string());
        ClosedSurface closed;
        bool weldedAny = false;
        {
            const WeldedPositions welded = weldEqualPositions(
                mesh.positions, limits, fmt::format("{}: mesh '{}'", kWhat, mesh.name));
            weldedAny = welded.positions.size() < mesh.positions.size();
            closed = closedSurfaceOf(welded.positions, soupPolygons(mesh, &welded.indexOf), where);
            if (closed.refusal.empty() && weldedAny && notes)
                notes->weldedMeshes.push_back(
                    {mesh.name, mesh.positions.size(), welded.positions.size()});
        }
        if (!closed.refusal.empty() && weldedAny && !closed.noTriangles) {
            // Closed shells that touch at a corner or an edge are closed and manifold as
            // indexed, and non-manifold welded: the soup as indexed keeps the solid set it had
            // before the weld. Otherwise the welded soup's reason is the one to give.
            std::string weldedRefusal = std::move(closed.refusal);
            closed = ClosedSurface{};  // one surface at a time
            closed = closedSurfaceOf(mesh.positions, soupPolygons(mesh, nullptr), where);
            if (!closed.refusal.empty())
                closed.refusal = std::move(weldedRefusal);
        }
        if (!closed.refusal.empty())
            throw Error(closed.refusal);
        if (closed.reoriented && notes)
            notes->reorientedMeshes.push_back(mesh.name);
        const SurfaceMesh& surface = closed.surface;
        const CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel> side(surface);
        // Only voxels whose centre lies in the mesh's bounding box can be inside it.
        const Bounds3f bounds = mesh.bounds();
        const glm::ivec3 first =
            glm::clamp(glm::ivec3(glm::floor(map.toGrid(glm::dvec3(bounds.min)))), glm::ivec3(0),
                       glm::ivec3(n - 1));
        const glm::ivec3 last =
            glm::clamp(glm::ivec3(glm::floor(map.toGrid(glm::dvec3(bounds.max)))), glm::ivec3(0),
                       glm::ivec3(n - 1));
        for (int k = first.z; k <= last.z; ++k) {
            if (progress)
                progress((static_cast<double>(meshIndex) +
                          static_cast<double>(k - first.z) / (last.z - first.z + 1)) /
                         static_cast<double>(scene.meshes.size()));
            for (int j = first.y; j <= last.y; ++j)
                for (int i = first.x; i <= last.x; ++i) {
                    ticker.tick();
                    const glm::ivec3 v(i, j, k);
                    if (side(toPoint(map.voxelCenter(v))) == CGAL::ON_BOUNDED_SIDE)
                        mask[map.linearIndex(v)] = 1;
                }
        }
        ++meshIndex;
    }
    std::vector<glm::ivec3> voxels = maskToVoxels(mask, map, limits, kWhat);
    if (seconds)
        *seconds = secondsSince(start);
    return voxels;
}

}  // namespace svogi
