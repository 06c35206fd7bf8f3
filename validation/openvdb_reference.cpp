#include "validation/openvdb_reference.hpp"

#include "validation/cgal_reference.hpp"
#include "validation/vdb_export.hpp"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <fmt/format.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/util/NullInterrupter.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

namespace svogi {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Tree = CGAL::AABB_tree<
    CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>>>;
using Segment = Kernel::Segment_3;
using SegmentIterator = std::vector<Segment>::const_iterator;
using SegmentTree = CGAL::AABB_tree<
    CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, SegmentIterator>>>;

constexpr const char* kWhat = "OpenVDB distance bracket";

// Bytes per active voxel of meshToUnsignedDistanceField: the float distance and the int32
// closest-triangle index grids, their leaf and node overhead, and the per-thread partial grids
// it merges (loosely, with margin).
constexpr double kFieldBytesPerVoxel = 48.0;
// Bytes per triangle of the refinement's AABB tree (Triangle_3, primitive, node).
constexpr std::uint64_t kTreeBytesPerTriangle = 200;

// Stops meshToUnsignedDistanceField at the time limit (it polls wasInterrupted from its
// worker threads; the answer is only read).
class DeadlineInterrupter : public openvdb::util::NullInterrupter {
  public:
    explicit DeadlineInterrupter(const CpuWorkLimits& limits) : m_limits(limits) {}
    bool wasInterrupted(int = -1) override { return m_limits.timeExceeded(); }

  private:
    const CpuWorkLimits& m_limits;
};

// An upper estimate of the field's active voxels: per triangle, its area and perimeter in
// voxels swept by the band's width (a slab of the area, a tube of the perimeter, a ball at
// each corner), summed, and at most the grid grown by the band.
double estimatedBandVoxels(const Scene& scene, const VoxelGridMap& map) {
    const double h = map.voxelSize();
    const double w = 2.0 * static_cast<double>(kVdbBandVoxels) + 1.0;
    double sum = 0.0;
    for (const Mesh& mesh : scene.meshes)
        for (size_t t = 0; t < mesh.triangleCount(); ++t) {
            const glm::dvec3 a(mesh.positions[mesh.indices[3 * t + 0]]);
            const glm::dvec3 b(mesh.positions[mesh.indices[3 * t + 1]]);
            const glm::dvec3 c(mesh.positions[mesh.indices[3 * t + 2]]);
            const double area = 0.5 * glm::length(glm::cross(b - a, c - a)) / (h * h);
            const double perimeter =
                (glm::length(b - a) + glm::length(c - b) + glm::length(a - c)) / h;
            sum += area * w + perimeter * w * w + 3.0 * w * w * w;
        }
    const double side = map.resolution() + w + 1.0;
    return std::min(sum, side * side * side);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The exact filter of the outer band: an AABB tree of the scene's triangles answers "does
// this closed voxel box meet any triangle" with CGAL's exact Triangle_3-Bbox_3 test. The tree
// cannot hold collinear triangles (the test needs a supporting plane); such a triangle is the
// union of its edges (triangleMeetsClosedBox), so its edges of non-zero length go into a second
// tree of segments, and a triangle that is one point marks the voxels whose closed box holds
// it. Each voxel then costs tree queries, however many degenerate triangles there are.
std::vector<glm::ivec3> refineBand(const Scene& scene, const VoxelGridMap& map,
                                   const std::vector<glm::ivec3>& band,
                                   const CpuWorkLimits& limits) {
    limits.requireMemory(
        fmt::format("{}: the AABB trees of {} triangles", kWhat, scene.triangleCount()),
        scene.triangleCount() * kTreeBytesPerTriangle,
        fmt::format("about {} bytes per triangle", kTreeBytesPerTriangle));
    WorkTicker ticker(limits, kWhat, 64);
    std::vector<Triangle> triangles;
    std::vector<Segment> segments;
    std::vector<std::uint64_t> pointVoxels;  // voxels holding a one-point triangle, sorted
    for (const Mesh& mesh : scene.meshes)
        for (size_t t = 0; t < mesh.triangleCount(); ++t) {
            const glm::dvec3 a(mesh.positions[mesh.indices[3 * t + 0]]);
            const glm::dvec3 b(mesh.positions[mesh.indices[3 * t + 1]]);
            const glm::dvec3 c(mesh.positions[mesh.indices[3 * t + 2]]);
            const Kernel::Point_3 pa(a.x, a.y, a.z), pb(b.x, b.y, b.z), pc(c.x, c.y, c.z);
            if (!CGAL::collinear(pa, pb, pc)) {
                triangles.emplace_back(pa, pb, pc);
            } else if (pa == pb && pb == pc) {
                const glm::ivec3 cell(glm::floor(map.toGrid(a)));
                for (int dz = -1; dz <= 1; ++dz)
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx) {
                            const glm::ivec3 v = cell + glm::ivec3(dx, dy, dz);
                            if (!map.contains(v))
                                continue;
                            const glm::dvec3 lo = map.voxelMin(v), hi = map.voxelMax(v);
                            if (glm::all(glm::lessThanEqual(lo, a)) &&
                                glm::all(glm::lessThanEqual(a, hi)))
                                pointVoxels.push_back(map.linearIndex(v));
                        }
            } else {
                for (const auto& [p, q] : {std::pair{pa, pb}, {pb, pc}, {pc, pa}})
                    if (p != q)
                        segments.emplace_back(p, q);
            }
        }
    std::sort(pointVoxels.begin(), pointVoxels.end());
    Tree tree(triangles.begin(), triangles.end());
    tree.build();
    SegmentTree segmentTree(segments.begin(), segments.end());
    segmentTree.build();
    std::vector<glm::ivec3> refined;
    for (const glm::ivec3& v : band) {
        ticker.tick();
        const glm::dvec3 lo = map.voxelMin(v), hi = map.voxelMax(v);
        const CGAL::Bbox_3 box(lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
        if ((!triangles.empty() && tree.do_intersect(box)) ||
            (!segments.empty() && segmentTree.do_intersect(box)) ||
            std::binary_search(pointVoxels.begin(), pointVoxels.end(), map.linearIndex(v)))
            refined.push_back(v);
    }
    return refined;
}

}  // namespace

VdbBracket openvdbBracket(const Scene& scene, const VoxelGridMap& map,
                          const CpuWorkLimits& limits) {
    const auto start = std::chrono::steady_clock::now();
    const double bandVoxels = estimatedBandVoxels(scene, map);
    limits.requireMemory(
        fmt::format("{}: the distance field's narrow band (about {:.3g} voxels)", kWhat,
                    bandVoxels),
        static_cast<std::uint64_t>(std::min(bandVoxels * kFieldBytesPerVoxel, 1.8e19)),
        fmt::format("about {:g} bytes per active voxel", kFieldBytesPerVoxel));
    limits.requireMemory(fmt::format("{}: the {}^3 voxel mask", kWhat, map.resolution()),
                         denseGridBytes(map.resolution(), 1.0), "one byte per voxel of the grid");
    openvdb::initialize();  // idempotent; registers the grid types
    const double h = map.voxelSize();

    // Index (i,j,k) of this transform is the world point origin + h*(i,j,k) + h/2, the centre
    // of svogi voxel (i,j,k) (OpenVDB samples at cell centres, svogi indexes cell corners); the
    // exported files (vdb_export.hpp) use the same map.
    const VdbGridTransform grid = vdbGridTransform(map);
    openvdb::math::Transform::Ptr xform =
        openvdb::math::Transform::createLinearTransform(grid.voxelSize);
    xform->postTranslate(
        openvdb::Vec3d(grid.indexZeroWorld.x, grid.indexZeroWorld.y, grid.indexZeroWorld.z));

    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> triangles;
    for (const Mesh& mesh : scene.meshes) {
        const auto base = static_cast<openvdb::Index32>(points.size());
        for (const glm::vec3& p : mesh.positions)
            points.emplace_back(p.x, p.y, p.z);
        for (size_t t = 0; t < mesh.triangleCount(); ++t)
            triangles.emplace_back(base + mesh.indices[3 * t + 0], base + mesh.indices[3 * t + 1],
                                   base + mesh.indices[3 * t + 2]);
    }
    const std::vector<openvdb::Vec4I> quads;
    DeadlineInterrupter interrupter(limits);
    const openvdb::FloatGrid::Ptr field =
        openvdb::tools::meshToUnsignedDistanceField<openvdb::FloatGrid>(
            interrupter, *xform, points, triangles, quads, kVdbBandVoxels);
    limits.checkTime(kWhat);  // an interrupted field is incomplete
    WorkTicker ticker(limits, kWhat, 4096);

    // Sorted through a dense mask, as the CGAL lists are, so that the lists compare directly.
    const double innerRadius = 0.5 * h;
    const double outerRadius = 0.5 * std::sqrt(3.0) * h;
    std::vector<uint8_t> mask(map.voxelCount(), 0);  // 1 = outer, 2 = inner and outer
    for (auto it = field->cbeginValueOn(); it; ++it) {
        openvdb::CoordBBox cells;
        it.getBoundingBox(cells);  // one voxel, or a whole tile of equal values
        const double d = static_cast<double>(*it);
        if (d > outerRadius)
            continue;
        for (auto c = cells.begin(); c; ++c) {
            ticker.tick();
            const glm::ivec3 v((*c).x(), (*c).y(), (*c).z());
            if (!map.contains(v))
                continue;
            mask[map.linearIndex(v)] = d <= innerRadius ? 2 : 1;
        }
    }
    VdbBracket bracket;
    const auto outerCount = static_cast<std::uint64_t>(
        std::count_if(mask.begin(), mask.end(), [](uint8_t m) { return m != 0; }));
    limits.requireMemory(fmt::format("{}: the lists of {} band voxels", kWhat, outerCount),
                         outerCount * 3 * sizeof(glm::ivec3),
                         "the inner, outer and refined lists, 12 bytes per voxel each");
    bracket.outer.reserve(outerCount);
    for (uint64_t index = 0; index < mask.size(); ++index) {
        if (!mask[index])
            continue;
        const glm::ivec3 v = map.voxelFromLinearIndex(index);
        bracket.outer.push_back(v);
        if (mask[index] == 2)
            bracket.inner.push_back(v);
    }
    bracket.fieldSeconds = secondsSince(start);

    const auto refineStart = std::chrono::steady_clock::now();
    bracket.refined = refineBand(scene, map, bracket.outer, limits);
    bracket.refineSeconds = secondsSince(refineStart);
    return bracket;
}

}  // namespace svogi
