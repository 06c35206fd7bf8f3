#include "validation/surface_attribute_reference.hpp"

#include "core/error.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "core/scene/material_point.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace svogi {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Triangles = std::vector<Triangle>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

struct TriangleRef {
    std::uint32_t mesh;
    std::uint32_t triangle;
};

Point toPoint(const glm::dvec3& p) {
    return Point(p.x, p.y, p.z);
}

glm::dvec3 toGlm(const Point& p) {
    return glm::dvec3(p.x(), p.y(), p.z());
}

// Barycentric coordinates of p (on or next to the triangle abc, which has non-zero area),
// clamped to the triangle: the closest point CGAL constructs is inexact by a few ulps.
glm::dvec3 barycentric(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                       const glm::dvec3& c) {
    const glm::dvec3 e0 = b - a, e1 = c - a, ep = p - a;
    const double d00 = glm::dot(e0, e0), d01 = glm::dot(e0, e1), d11 = glm::dot(e1, e1);
    const double dp0 = glm::dot(ep, e0), dp1 = glm::dot(ep, e1);
    const double denominator = d00 * d11 - d01 * d01;
    if (!(denominator > 0.0))
        return glm::dvec3(1.0 / 3.0);
    const double v = (d11 * dp0 - d01 * dp1) / denominator;
    const double w = (d00 * dp1 - d01 * dp0) / denominator;
    glm::dvec3 weights = glm::clamp(glm::dvec3(1.0 - v - w, v, w), 0.0, 1.0);
    const double sum = weights.x + weights.y + weights.z;
    return sum > 0.0 ? weights / sum : glm::dvec3(1.0 / 3.0);
}

}  // namespace

std::vector<SurfaceAttributes> closestSurfaceAttributes(const Scene& scene,
                                                        const VoxelGridMap& grid,
                                                        std::span<const std::uint64_t> voxels,
                                                        const std::function<void(double)>& progress,
                                                        const CpuWorkLimits& limits) {
    constexpr const char* kWhat = "surface attribute reference";
    // Triangle_3, its reference, the primitive and the tree's node and search structure, and
    // the result per voxel.
    constexpr std::uint64_t kBytesPerTriangle = 250;
    limits.requireMemory(
        fmt::format("{}: the AABB tree of {} triangles and the attributes of {} voxels", kWhat,
                    scene.triangleCount(), voxels.size()),
        scene.triangleCount() * kBytesPerTriangle + voxels.size() * sizeof(SurfaceAttributes),
        fmt::format("about {} bytes per triangle and {} per voxel", kBytesPerTriangle,
                    sizeof(SurfaceAttributes)));
    scene.validate();
    const std::uint64_t voxelCount = grid.voxelCount();
    for (const std::uint64_t index : voxels)
        SVOGI_CHECK(index < voxelCount,
                    "surface attribute reference: voxel index {} is outside the {}^3 grid", index,
                    grid.resolution());

    Triangles triangles;
    std::vector<TriangleRef> refs;
    triangles.reserve(scene.triangleCount());
    refs.reserve(scene.triangleCount());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        // Index triples in sorted order mark the triangles that repeat an earlier one.
        std::vector<std::array<std::uint32_t, 4>> triples(mesh.triangleCount());
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
            triples[t] = {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2],
                          static_cast<std::uint32_t>(t)};
        std::sort(triples.begin(), triples.end());
        std::vector<bool> repeated(mesh.triangleCount(), false);
        for (std::size_t i = 1; i < triples.size(); ++i)
            if (std::equal(triples[i].begin(), triples[i].begin() + 3, triples[i - 1].begin()))
                repeated[triples[i][3]] = true;
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            if (repeated[t])
                continue;
            const Point a = toPoint(glm::dvec3(mesh.positions[mesh.indices[3 * t + 0]]));
            const Point b = toPoint(glm::dvec3(mesh.positions[mesh.indices[3 * t + 1]]));
            const Point c = toPoint(glm::dvec3(mesh.positions[mesh.indices[3 * t + 2]]));
            // A zero-area triangle has no normal and no interior a fragment could come from.
            if (CGAL::collinear(a, b, c))
                continue;
            triangles.emplace_back(a, b, c);
            refs.push_back({static_cast<std::uint32_t>(m), static_cast<std::uint32_t>(t)});
        }
    }
    SVOGI_CHECK(!triangles.empty(),
                "surface attribute reference: scene '{}' has no triangle of non-zero area ({} "
                "triangles, all degenerate)",
                scene.source.empty() ? scene.name : scene.source.string(), scene.triangleCount());

    // Meshes without vertex normals get zero ones, so that the face normal stands in (not the
    // area-weighted vertex normals).
    std::vector<Mesh> withZeroNormals(scene.meshes.size());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m)
        if (scene.meshes[m].normals.empty()) {
            withZeroNormals[m] = scene.meshes[m];
            withZeroNormals[m].normals.assign(scene.meshes[m].positions.size(), glm::vec3(0.0f));
        }

    Tree tree(triangles.cbegin(), triangles.cend());
    tree.accelerate_distance_queries();

    std::vector<SurfaceAttributes> result(voxels.size());
    const std::size_t progressStep = std::max<std::size_t>(1, voxels.size() / 100);
    WorkTicker ticker(limits, kWhat, 64);
    for (std::size_t q = 0; q < voxels.size(); ++q) {
        ticker.tick();
        if (progress && q % progressStep == 0)
            progress(static_cast<double>(q) / static_cast<double>(voxels.size()));
        const glm::dvec3 centre = grid.voxelCenter(grid.voxelFromLinearIndex(voxels[q]));
        const auto [closest, primitive] = tree.closest_point_and_primitive(toPoint(centre));
        const auto triangleIndex = static_cast<std::size_t>(primitive - triangles.cbegin());
        const TriangleRef ref = refs[triangleIndex];
        const Mesh& mesh = scene.meshes[ref.mesh];
        const std::uint32_t* idx = &mesh.indices[3 * static_cast<std::size_t>(ref.triangle)];
        const glm::dvec3 a(mesh.positions[idx[0]]), b(mesh.positions[idx[1]]),
            c(mesh.positions[idx[2]]);
        const glm::dvec3 p = toGlm(closest);
        const glm::dvec3 weights = barycentric(p, a, b, c);

        // As the CPU voxelizer (and the GPU) do (core/scene/material_point.hpp): interpolated
        // vertex normal, the face normal by winding where the interpolation vanishes or there
        // are no vertex normals, the normal map; albedo with COLOR_0 and the texture's sampler.
        const Mesh* attributes = mesh.normals.empty() ? &withZeroNormals[ref.mesh] : &mesh;
        const MaterialPoint point =
            materialPoint(scene, scene.materials[mesh.material], *attributes,
                          {idx[0], idx[1], idx[2]}, weights, glm::cross(b - a, c - a));
        const glm::dvec3 albedo(point.baseColor);
        const glm::dvec3 normal = point.normal;

        SurfaceAttributes& out = result[q];
        out.albedo = glm::vec3(albedo);
        out.normal = glm::vec3(normal);
        out.distanceVoxels = glm::length(centre - p) / grid.voxelSize();
        out.mesh = ref.mesh;
        out.triangle = ref.triangle;
    }
    if (progress)
        progress(1.0);
    return result;
}

}  // namespace svogi
