// The GPU solid voxelizer (gpu/voxelize/solid_voxelize.hpp) against the CGAL solid reference
// (validation/cgal_reference.hpp, cgalSolidVoxels: centres strictly inside) on the test meshes
// at N = 32 and 64. The two may differ only where a voxel centre is within kTolerance voxel of
// the surface: the rasterizer snaps vertices to its sub-pixel grid (up to 1/512 pixel on
// llvmpipe), the depth is evaluated in float, and a centre on a lower face is inside for the
// GPU's tie rule but not for CGAL's. The distance of each differing centre to the nearest
// triangle is found by brute force (there are few). A mesh that is not closed has no solid
// reference: CGAL throws, and the mesh is reported and skipped.
#include "gpu/voxelize/solid_voxelize.hpp"

#include "core/error.hpp"
#include "core/io/scene_loader.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "tests/gpu/gl_test_environment.hpp"
#include "tests/test_meshes.hpp"
#include "validation/cgal_reference.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

namespace svogi {
namespace {

// Voxels, Euclidean, between a differing centre and the surface.
constexpr double kTolerance = 0.01;

// The point of triangle (a, b, c) nearest p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::dvec3 closestPointOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                  const glm::dvec3& c) {
    const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0)
        return a;
    const glm::dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3)
        return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
        return a + ab * (d1 / (d1 - d3));
    const glm::dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6)
        return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
        return a + ac * (d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const double sum = va + vb + vc;
    if (!(sum > 0.0))  // degenerate triangle: its edges hold the nearest point
        return glm::distance(p, a) < glm::distance(p, b) ? a : b;
    return a + ab * (vb / sum) + ac * (vc / sum);
}

// Distance in voxels from the voxel's centre to the nearest triangle of the scene.
double distanceToSurface(const Scene& scene, const VoxelGridMap& grid, const glm::ivec3& voxel) {
    const glm::dvec3 centre = glm::dvec3(voxel) + 0.5;
    double best = std::numeric_limits<double>::infinity();
    for (const Mesh& mesh : scene.meshes)
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            const glm::dvec3 a = grid.toGrid(glm::dvec3(mesh.positions[mesh.indices[3 * t]]));
            const glm::dvec3 b = grid.toGrid(glm::dvec3(mesh.positions[mesh.indices[3 * t + 1]]));
            const glm::dvec3 c = grid.toGrid(glm::dvec3(mesh.positions[mesh.indices[3 * t + 2]]));
            best = std::min(best, glm::distance(centre, closestPointOnTriangle(centre, a, b, c)));
        }
    return best;
}

class SolidVoxelizeCgal : public ::testing::TestWithParam<std::tuple<const char*, int>> {};

TEST_P(SolidVoxelizeCgal, DiffersOnlyAtTheSurface) {
    const auto [name, n] = GetParam();
    const std::filesystem::path path = test::testMeshPath(name);
    SVOGI_SKIP_IF_MISSING_DATA(path);
    test::glContext();
    const Scene scene = loadScene(path);
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), n);

    std::vector<glm::ivec3> reference;
    double cgalSeconds = 0.0;
    try {
        reference = cgalSolidVoxels(scene, grid, &cgalSeconds);
    } catch (const Error& e) {
        std::printf("[solid cgal] %s N = %d: skipped, no solid reference: %s\n", name, n, e.what());
        GTEST_SKIP() << name << ": " << e.what();
    }

    const GpuScene gpuScene(scene);
    SolidVoxelizeStage stage;
    stage.run(gpuScene, grid);
    std::vector<glm::ivec3> gpu;
    for (std::uint64_t index : stage.downloadVoxels())
        gpu.push_back(grid.voxelFromLinearIndex(index));

    std::vector<glm::ivec3> onlyGpu, onlyCgal;
    std::set_difference(gpu.begin(), gpu.end(), reference.begin(), reference.end(),
                        std::back_inserter(onlyGpu), voxelIndexLess);
    std::set_difference(reference.begin(), reference.end(), gpu.begin(), gpu.end(),
                        std::back_inserter(onlyCgal), voxelIndexLess);
    double farthest = 0.0;
    std::size_t beyond = 0;
    for (const auto* list : {&onlyGpu, &onlyCgal})
        for (const glm::ivec3& v : *list) {
            const double d = distanceToSurface(scene, grid, v);
            farthest = std::max(farthest, d);
            if (d > kTolerance) {
                ++beyond;
                ADD_FAILURE() << fmt::format(
                    "voxel ({}, {}, {}) is {} by {} only, its centre {} "
                    "voxel from the surface",
                    v.x, v.y, v.z, list == &onlyGpu ? "inside" : "outside",
                    list == &onlyGpu ? "the GPU" : "CGAL", d);
            }
        }
    std::printf(
        "[solid cgal] %s N = %d: %zu triangles, CGAL %zu voxels (%.2f s), GPU %zu, "
        "GPU only %zu, CGAL only %zu, farthest differing centre %.2e voxel from the "
        "surface, %zu beyond %.2g\n",
        name, n, scene.triangleCount(), reference.size(), cgalSeconds, gpu.size(), onlyGpu.size(),
        onlyCgal.size(), farthest, beyond, kTolerance);
    std::fflush(stdout);
    EXPECT_FALSE(gpu.empty());
    EXPECT_EQ(beyond, 0u);
}

// Names such as armadillo_64. (Not `info`: the macro's own parameter has that name.)
INSTANTIATE_TEST_SUITE_P(Meshes, SolidVoxelizeCgal, test::testMeshParameters(),
                         test::testMeshParameterName);

}  // namespace
}  // namespace svogi
