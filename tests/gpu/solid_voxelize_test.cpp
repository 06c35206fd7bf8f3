// The solid voxelizer (gpu/voxelize/solid_voxelize.hpp) against analytic inside sets: an
// axis-aligned box (exact, N from 8 to 64), the tie rule for centres on a face, a convex icosphere
// (exact but for centres within 1e-4 voxel of a face plane), the union of two overlapping meshes
// (not their XOR), a fold over a silhouette edge that snapping moves across a centre, invariance
// under shuffled triangles and reversed windings, and settings over the limits.
#include "gpu/voxelize/solid_voxelize.hpp"

#include "core/error.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace svogi {
namespace {

using VoxelIndices = std::vector<std::uint64_t>;

// A grid over the unit cube: world = grid / N, exact in float for the dyadic coordinates below.
VoxelGridMap unitGrid(int n) {
    return VoxelGridMap(glm::dvec3(0.0), 1.0 / n, n);
}

// An axis-aligned box [lo, hi] (grid units) as a closed mesh of 12 triangles, wound outward.
Mesh boxMesh(const VoxelGridMap& grid, const glm::dvec3& lo, const glm::dvec3& hi,
             const std::string& name) {
    Mesh m;
    m.name = name;
    for (int c = 0; c < 8; ++c)
        m.positions.push_back(glm::vec3(grid.toWorld(
            {(c & 1) != 0 ? hi.x : lo.x, (c & 2) != 0 ? hi.y : lo.y, (c & 4) != 0 ? hi.z : lo.z})));
    // Two triangles per face, counter-clockwise seen from outside.
    const std::uint32_t faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& f : faces)
        m.indices.insert(m.indices.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
    return m;
}

// An icosphere (icosahedron subdivided `levels` times, vertices on the sphere): a closed
// convex polyhedron with flat faces.
Mesh icosphere(const VoxelGridMap& grid, const glm::dvec3& centre, double radius, int levels) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                      {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                      {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (glm::dvec3& p : points)
        p = glm::normalize(p);
    std::vector<std::uint32_t> tris = {0, 11, 5, 0, 5,  1,  0,  1,  7,  0,  7, 10, 0, 10, 11,
                                       1, 5,  9, 5, 11, 4,  11, 10, 2,  10, 7, 6,  7, 1,  8,
                                       3, 9,  4, 3, 4,  2,  3,  2,  6,  3,  6, 8,  3, 8,  9,
                                       4, 9,  5, 2, 4,  11, 6,  2,  10, 8,  6, 7,  9, 8,  1};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto it = midpoints.find(key);
            if (it != midpoints.end())
                return it->second;
            points.push_back(glm::normalize(points[a] + points[b]));
            const auto index = static_cast<std::uint32_t>(points.size() - 1);
            midpoints.emplace(key, index);
            return index;
        };
        std::vector<std::uint32_t> next;
        for (std::size_t i = 0; i < tris.size(); i += 3) {
            const std::uint32_t a = tris[i], b = tris[i + 1], c = tris[i + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        tris = std::move(next);
    }
    Mesh m;
    m.name = "icosphere";
    for (const glm::dvec3& p : points)
        m.positions.push_back(glm::vec3(grid.toWorld(centre + radius * p)));
    m.indices = std::move(tris);
    return m;
}

Scene sceneOf(std::vector<Mesh> meshes) {
    Scene scene;
    scene.name = "solid";
    Material material;
    material.name = "white";
    scene.materials.push_back(material);
    scene.meshes = std::move(meshes);
    return scene;
}

// Each voxel centre tested by `inside` (grid units): the sorted linear indices where it holds.
VoxelIndices analytic(const VoxelGridMap& grid,
                      const std::function<bool(const glm::dvec3&)>& inside) {
    VoxelIndices out;
    const int n = grid.resolution();
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                if (inside(glm::dvec3(i, j, k) + 0.5))
                    out.push_back(grid.linearIndex({i, j, k}));
    return out;
}

// Inside a box [lo, hi] by the stage's tie rule: half-open along z, [lo.z, hi.z).
bool inBox(const glm::dvec3& c, const glm::dvec3& lo, const glm::dvec3& hi) {
    return c.x > lo.x && c.x < hi.x && c.y > lo.y && c.y < hi.y && c.z >= lo.z && c.z < hi.z;
}

class SolidVoxelize : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        test::glContext();
        s_stage = std::make_unique<SolidVoxelizeStage>();
    }
    static void TearDownTestSuite() { s_stage.reset(); }

    static VoxelIndices solid(const Scene& scene, const VoxelGridMap& grid) {
        const GpuScene gpuScene(scene);
        s_stage->run(gpuScene, grid);
        return s_stage->downloadVoxels();
    }

    static std::unique_ptr<SolidVoxelizeStage> s_stage;
};
std::unique_ptr<SolidVoxelizeStage> SolidVoxelize::s_stage;

TEST_F(SolidVoxelize, AxisAlignedBoxGivesExactlyItsCentres) {
    for (int n : {8, 16, 32, 64}) {
        SCOPED_TRACE(fmt::format("N = {}", n));
        const VoxelGridMap grid = unitGrid(n);
        const double s = n / 64.0;  // the same box in every grid, scaled
        // Faces at no centre (x.5) and not on voxel faces either; the box touches the grid's
        // top and reaches below it, so that clipped columns are covered too.
        const glm::dvec3 lo = glm::dvec3(3.3, 5.2, -4.1) * s, hi = glm::dvec3(41.7, 60.9, 77.6) * s;
        const VoxelIndices expected =
            analytic(grid, [&](const glm::dvec3& c) { return inBox(c, lo, hi); });
        ASSERT_FALSE(expected.empty());
        const VoxelIndices got = solid(sceneOf({boxMesh(grid, lo, hi, "box")}), grid);
        EXPECT_EQ(got, expected);
        std::printf("[solid box] N = %d: %zu voxels (analytic %zu)\n", n, got.size(),
                    expected.size());
    }
}

TEST_F(SolidVoxelize, CentresOnAHorizontalFaceFollowTheTieRule) {
    // z faces exactly at centre heights: the lower face's centres are inside, the upper
    // face's outside (k + 0.5 >= depth flips), so layers 2..9 of the box [2.5, 10.5] in z.
    const VoxelGridMap grid = unitGrid(16);
    const glm::dvec3 lo(3.25, 4.75, 2.5), hi(11.75, 13.25, 10.5);
    const VoxelIndices expected =
        analytic(grid, [&](const glm::dvec3& c) { return inBox(c, lo, hi); });
    EXPECT_EQ(expected.size(), 8u * 9u * 8u);
    EXPECT_EQ(solid(sceneOf({boxMesh(grid, lo, hi, "box")}), grid), expected);
}

// The icosphere's faces as planes in the GPU's float grid coordinates (exact, via
// floatGridCoordinates), outward.
struct Plane {
    glm::dvec3 normal;  // unit
    double offset;      // normal . p for p on the plane
};

std::vector<Plane> facePlanes(const Mesh& mesh, const VoxelGridMap& grid) {
    const FloatGridTransform transform = floatGridTransform(grid);
    std::vector<Plane> planes;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::dvec3 a = floatGridCoordinates(transform, mesh.positions[mesh.indices[3 * t]]);
        const glm::dvec3 b =
            floatGridCoordinates(transform, mesh.positions[mesh.indices[3 * t + 1]]);
        const glm::dvec3 c =
            floatGridCoordinates(transform, mesh.positions[mesh.indices[3 * t + 2]]);
        const glm::dvec3 normal = glm::normalize(glm::cross(b - a, c - a));
        planes.push_back({normal, glm::dot(normal, a)});
    }
    return planes;
}

TEST_F(SolidVoxelize, ConvexPolyhedronMatchesItsHalfSpaces) {
    for (int n : {16, 64}) {
        SCOPED_TRACE(fmt::format("N = {}", n));
        const VoxelGridMap grid = unitGrid(n);
        const Mesh sphere =
            icosphere(grid, glm::dvec3(0.5231, 0.4817, 0.5093) * double(n), 0.37 * n, 2);
        const std::vector<Plane> planes = facePlanes(sphere, grid);
        // Centres within kNear voxel of a face plane (and not outside any other) are left out.
        constexpr double kNear = 1e-4;
        std::size_t near = 0, mismatches = 0, inside = 0;
        const VoxelIndices got = solid(sceneOf({sphere}), grid);
        std::vector<bool> isSet(grid.voxelCount(), false);
        for (std::uint64_t v : got)
            isSet[v] = true;
        for (std::uint64_t v = 0; v < grid.voxelCount(); ++v) {
            const glm::dvec3 c = glm::dvec3(grid.voxelFromLinearIndex(v)) + 0.5;
            double worst = -1e300;  // the largest signed distance: > 0 outside
            for (const Plane& p : planes)
                worst = std::max(worst, glm::dot(p.normal, c) - p.offset);
            if (std::abs(worst) < kNear) {
                ++near;
                continue;
            }
            const bool expected = worst < 0.0;
            inside += expected ? 1 : 0;
            if (expected != isSet[v])
                ++mismatches;
        }
        std::printf(
            "[solid icosphere] N = %d: %zu faces, %zu voxels, %zu inside, %zu within "
            "%.0e voxel of a face, %zu mismatches\n",
            n, planes.size(), got.size(), inside, near, kNear, mismatches);
        EXPECT_GT(inside, std::size_t(n) * n * n / 10);
        EXPECT_EQ(mismatches, 0u);
        EXPECT_LE(near, 4u);
    }
}

// Distance from p to the triangle abc (all in grid units).
double triangleDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                        const glm::dvec3& c) {
    const glm::dvec3 normal = glm::cross(b - a, c - a);
    const glm::dvec3 corners[3] = {a, b, c};
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
        const glm::dvec3 u = corners[k], v = corners[(k + 1) % 3];
        inside = inside && glm::dot(glm::cross(v - u, p - u), normal) >= 0.0;
    }
    if (inside)
        return std::abs(glm::dot(p - a, normal)) / glm::length(normal);
    double best = 1e300;
    for (int k = 0; k < 3; ++k) {
        const glm::dvec3 u = corners[k], d = corners[(k + 1) % 3] - u;
        const double t = std::clamp(glm::dot(p - u, d) / glm::dot(d, d), 0.0, 1.0);
        best = std::min(best, glm::length(p - (u + t * d)));
    }
    return best;
}

TEST_F(SolidVoxelize, FoldSnappedOverACentreCancels) {
    // A thin tetrahedron whose projection lies right of its silhouette edge PQ; the centre
    // (0.5, 0.5) lies left of PQ by 0.17/256 pixel, but vertex snapping to 1/256 pixel (P.x to
    // 128/256, Q.x to 127/256) moves PQ across it, so both faces on PQ, the near-vertical PQR1
    // and the gentle PQR2, cover it. Their planes extrapolated to the centre give depths about
    // 0.7 voxel apart (1.0 and 1.7 above PQ's depth 4 there), which flipped voxel (0, 0, 4),
    // 0.2 voxel from the surface; both must take the depth of their closest point (on PQ) and
    // cancel. Coordinates are dyadic: exact in float.
    const VoxelGridMap grid = unitGrid(8);
    const glm::dvec3 p(128.4375 / 256.0, 0.0, 3.0), q(127.375 / 256.0, 2.0, 7.0),
        r1(128.9375 / 256.0, 1.0, 1.0), r2(1.5, 1.0, 4.0);
    Mesh tetrahedron;
    tetrahedron.name = "fold";
    for (const glm::dvec3& v : {p, q, r1, r2})
        tetrahedron.positions.push_back(glm::vec3(grid.toWorld(v)));
    tetrahedron.indices = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    const std::array<std::array<glm::dvec3, 3>, 4> faces = {
        {{p, q, r1}, {p, r2, q}, {p, r1, r2}, {q, r2, r1}}};
    // Inside: on the inner side of all four face planes (signed by the fourth vertex).
    const std::array<glm::dvec3, 4> opposite = {r2, r1, q, p};
    const VoxelIndices expected = analytic(grid, [&](const glm::dvec3& c) {
        for (std::size_t f = 0; f < faces.size(); ++f) {
            const auto& [a, b, d] = faces[f];
            const glm::dvec3 normal = glm::cross(b - a, d - a);
            if (glm::dot(c - a, normal) * glm::dot(opposite[f] - a, normal) <= 0.0)
                return false;
        }
        return true;
    });
    const VoxelIndices got = solid(sceneOf({tetrahedron}), grid);
    EXPECT_FALSE(std::binary_search(got.begin(), got.end(), grid.linearIndex({0, 0, 4})));
    // Any other difference is a centre within the snapping distance of the surface.
    VoxelIndices differing;
    std::set_symmetric_difference(got.begin(), got.end(), expected.begin(), expected.end(),
                                  std::back_inserter(differing));
    for (std::uint64_t v : differing) {
        const glm::dvec3 c = glm::dvec3(grid.voxelFromLinearIndex(v)) + 0.5;
        double distance = 1e300;
        for (const auto& [a, b, d] : faces)
            distance = std::min(distance, triangleDistance(c, a, b, d));
        EXPECT_LE(distance, 0.01) << "voxel " << v;
    }
    std::printf("[solid fold] %zu voxels (analytic %zu), %zu differing\n", got.size(),
                expected.size(), differing.size());
}

TEST_F(SolidVoxelize, OverlappingMeshesGiveTheUnionNotTheXor) {
    const VoxelGridMap grid = unitGrid(32);
    const glm::dvec3 lo1(3.3, 4.2, 5.1), hi1(20.7, 21.6, 22.9);
    const glm::dvec3 lo2(11.4, 9.8, 13.3), hi2(28.6, 27.1, 30.2);
    const VoxelIndices unionSet = analytic(
        grid, [&](const glm::dvec3& c) { return inBox(c, lo1, hi1) || inBox(c, lo2, hi2); });
    const VoxelIndices xorSet = analytic(
        grid, [&](const glm::dvec3& c) { return inBox(c, lo1, hi1) != inBox(c, lo2, hi2); });
    ASSERT_NE(unionSet, xorSet);
    const Mesh a = boxMesh(grid, lo1, hi1, "a"), b = boxMesh(grid, lo2, hi2, "b");
    EXPECT_EQ(solid(sceneOf({a, b}), grid), unionSet);
    // Both boxes as one (self-intersecting, so undefined) mesh: the parity of all crossings,
    // which is why meshes are filled one at a time.
    Mesh both = a;
    for (std::uint32_t i : b.indices)
        both.indices.push_back(i + static_cast<std::uint32_t>(a.positions.size()));
    both.positions.insert(both.positions.end(), b.positions.begin(), b.positions.end());
    EXPECT_EQ(solid(sceneOf({both}), grid), xorSet);
    // An empty mesh in between changes nothing.
    Mesh empty;
    empty.name = "empty";
    EXPECT_EQ(solid(sceneOf({a, empty, b}), grid), unionSet);
}

// The mesh with its triangles shuffled, each triangle's vertices rotated, and every second
// triangle's winding reversed (vertices of its own per triangle).
Mesh shuffled(const Mesh& m, std::uint32_t seed) {
    std::mt19937 random(seed);
    std::vector<std::size_t> order(m.triangleCount());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), random);
    Mesh s;
    s.name = m.name;
    for (std::size_t t : order) {
        std::array<std::uint32_t, 3> v = {m.indices[3 * t], m.indices[3 * t + 1],
                                          m.indices[3 * t + 2]};
        std::rotate(v.begin(), v.begin() + random() % 3, v.end());
        if (random() % 2 == 0)
            std::swap(v[1], v[2]);
        for (std::uint32_t index : v) {
            s.indices.push_back(static_cast<std::uint32_t>(s.positions.size()));
            s.positions.push_back(m.positions[index]);
        }
    }
    return s;
}

TEST_F(SolidVoxelize, ShuffledTrianglesAndReversedWindingsGiveTheSameVoxels) {
    const VoxelGridMap grid = unitGrid(32);
    const Mesh sphere = icosphere(grid, glm::dvec3(16.21, 15.87, 16.43), 11.3, 2);
    const VoxelIndices reference = solid(sceneOf({sphere}), grid);
    ASSERT_FALSE(reference.empty());
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        SCOPED_TRACE(fmt::format("seed {}", seed));
        EXPECT_EQ(solid(sceneOf({shuffled(sphere, seed)}), grid), reference);
    }
    // All windings reversed at once.
    Mesh reversed = sphere;
    for (std::size_t i = 0; i < reversed.indices.size(); i += 3)
        std::swap(reversed.indices[i + 1], reversed.indices[i + 2]);
    EXPECT_EQ(solid(sceneOf({reversed}), grid), reference);
}

TEST_F(SolidVoxelize, RepeatedRunsAndTimerScope) {
    const VoxelGridMap grid = unitGrid(16);
    const Scene scene = sceneOf({boxMesh(grid, {2.2, 3.3, 4.4}, {12.1, 13.3, 11.7}, "box")});
    const GpuScene gpuScene(scene);
    GpuTimer timer;
    s_stage->run(gpuScene, grid, &timer);
    const VoxelIndices first = s_stage->downloadVoxels();
    s_stage->run(gpuScene, grid, &timer);
    EXPECT_EQ(s_stage->downloadVoxels(), first);  // the buffer is cleared between runs
    EXPECT_EQ(s_stage->resolution(), 16);
    EXPECT_EQ(s_stage->voxels().size(), SolidVoxelizeStage::bitBufferBytes(16));
    timer.collect(true);
    const auto results = timer.results();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].stage, "solid_voxelize");
    // llvmpipe may answer a first query with an impossible time, which the timer drops.
    EXPECT_EQ(results[0].cpuSamples, 2u);
    EXPECT_EQ(results[0].samples + results[0].gpuDiscarded, 2u);
}

TEST(SolidVoxelizeLayout, WordsAndBytes) {
    EXPECT_EQ(SolidVoxelizeStage::wordsPerColumn(2), 1u);
    EXPECT_EQ(SolidVoxelizeStage::wordsPerColumn(16), 1u);
    EXPECT_EQ(SolidVoxelizeStage::wordsPerColumn(32), 1u);
    EXPECT_EQ(SolidVoxelizeStage::wordsPerColumn(64), 2u);
    EXPECT_EQ(SolidVoxelizeStage::bitBufferBytes(8), 8u * 8u * 4u);
    EXPECT_EQ(SolidVoxelizeStage::bitBufferBytes(256), std::size_t{256} * 256 * 256 / 8);
}

TEST_F(SolidVoxelize, SettingsOverTheLimitsThrowNamingThem) {
    const auto expectError = [](const auto& f, const std::vector<std::string>& words) {
        try {
            f();
            ADD_FAILURE() << "no error; expected one about: " << words.front();
        } catch (const Error& e) {
            for (const std::string& w : words)
                EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
        }
    };
    expectError([] { s_stage->checkSettings(48, 1); }, {"resolution 48", "not a power of two"});
    expectError([] { s_stage->checkSettings(1, 1); }, {"resolution 1", "not a power of two"});
    // 128 MiB SSBO blocks on llvmpipe: 2048^3 / 8 bytes = 1 GiB is over it on every device
    // this runs on (checked against the device's own limit, which the message names).
    GLint64 maxBlock = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
    if (static_cast<std::size_t>(maxBlock) < SolidVoxelizeStage::bitBufferBytes(2048))
        expectError([] { s_stage->checkSettings(2048, 1); },
                    {"resolution 2048", "1073741824 bytes", std::to_string(maxBlock),
                     "GL_MAX_SHADER_STORAGE_BLOCK_SIZE"});
    // The budget: one buffer for one mesh, two (result and scratch) for several.
    const SolidVoxelizeStage small(SolidVoxelizeOptions{.memoryBudgetBytes = 40000});
    EXPECT_NO_THROW(small.checkSettings(64, 1));  // 32768 bytes
    expectError([&] { small.checkSettings(64, 2); },
                {"resolution 64", "65536 bytes", "40000 bytes", "memory_budget_bytes"});
    // run() checks before allocating anything.
    const VoxelGridMap grid = unitGrid(64);
    const Scene scene = sceneOf({boxMesh(grid, {2.2, 3.3, 4.4}, {12.1, 13.3, 11.7}, "a"),
                                 boxMesh(grid, {5.2, 6.3, 7.4}, {22.1, 23.3, 21.7}, "b")});
    const GpuScene gpuScene(scene);
    SolidVoxelizeStage fresh(SolidVoxelizeOptions{.memoryBudgetBytes = 40000});
    expectError([&] { fresh.run(gpuScene, grid); }, {"memory budget"});
    EXPECT_EQ(fresh.bytes(), 0u);
    EXPECT_TRUE(fresh.downloadVoxels().empty());
    expectError([&] { fresh.run(gpuScene, VoxelGridMap(glm::dvec3(0.0), 1.0, 48)); },
                {"resolution 48"});
}

}  // namespace
}  // namespace svogi
