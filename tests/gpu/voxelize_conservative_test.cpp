// The conservative voxelization mode (gpu/voxelize/voxelize.hpp, VoxelizeMode::Conservative)
// against the exact set C of core/reference/conservative_voxelizer.hpp: equal on the mesh corpus up
// to voxels within the 1e-4-voxel tie bracket; the thin mode inside C and the 6-separating set,
// with its recall reported; awkward input (zero-area triangles, faces on voxel planes, triangles
// leaving the grid); and the fragment list (octree path) giving the dense volume's voxel set.
#include "core/compare/voxel_set_metrics.hpp"
#include "core/error.hpp"
#include "core/io/scene_loader.hpp"
#include "core/reference/conservative_voxelizer.hpp"
#include "core/reference/voxel_fragments.hpp"
#include "gpu/octree/voxel_fragment_list.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "tests/gpu/gl_test_environment.hpp"
#include "tests/gpu/voxel_set_download.hpp"
#include "tests/test_meshes.hpp"
#include "tests/test_scenes.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace svogi {
namespace {

constexpr std::size_t kBudget = std::size_t{1} << 30;

std::filesystem::path meshPath(const std::string& name) {
    return test::testMeshPath(name);
}

Scene gridScene(const VoxelGridMap& grid, const std::vector<glm::dvec3>& points) {
    return test::gridTriangleScene(grid, points);
}

std::vector<std::uint64_t> indices(const VoxelGridMap& grid, std::vector<glm::ivec3> voxels) {
    std::vector<std::uint64_t> out;
    for (const glm::ivec3& v : voxels)
        out.push_back(grid.linearIndex(v));
    std::sort(out.begin(), out.end());
    return out;
}

// 32^3 for every mesh, and 64^3 for the bunny and the fandisk as well: the armadillo and the
// knot at 64^3 took about half of these two tests' time in the sanitized CI build, and 64^3 is
// still checked here on two meshes (and against CGAL by tests/validation_gpu).
std::vector<int> resolutionsFor(const std::string& mesh) {
    if (mesh == "bunny00" || mesh == "fandisk")
        return {32, 64};
    return {32};
}

class VoxelizeConservative : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        test::glContext();
        s_thin = std::make_unique<VoxelizeStage>();
        s_conservative =
            std::make_unique<VoxelizeStage>(VoxelizeOptions{.mode = VoxelizeMode::Conservative});
    }
    static void TearDownTestSuite() {
        s_thin.reset();
        s_conservative.reset();
    }
    static std::vector<std::uint64_t> voxelize(const Scene& scene, const VoxelGridMap& grid,
                                               VoxelizeMode mode) {
        const GpuScene gpuScene(scene);
        DenseVolume volume = DenseVolume::allocate(grid, gpuScene.hasEmissiveMaterial(), kBudget);
        (mode == VoxelizeMode::Thin ? s_thin : s_conservative)->run(gpuScene, volume);
        return test::occupiedVoxels(volume);
    }
    static std::unique_ptr<VoxelizeStage> s_thin;
    static std::unique_ptr<VoxelizeStage> s_conservative;
};
std::unique_ptr<VoxelizeStage> VoxelizeConservative::s_thin;
std::unique_ptr<VoxelizeStage> VoxelizeConservative::s_conservative;

// GPU conservative == C, except voxels within the tie bracket (counted, and the only extras).
void expectExactlyC(const std::vector<std::uint64_t>& gpu, const ConservativeVoxelization& cpu,
                    const std::string& what) {
    const VoxelSetMetrics m = compareVoxelSets(gpu, cpu.voxels);
    std::size_t inBracket = 0;
    for (const std::uint64_t v : m.extra)
        inBracket += std::binary_search(cpu.bracket.begin(), cpu.bracket.end(), v) ? 1 : 0;
    std::printf(
        "[conservative] %s: |C| %zu, GPU %llu, missed %zu, extra %zu (in the 1e-4 "
        "bracket: %zu of %zu bracket voxels)\n",
        what.c_str(), cpu.voxels.size(), static_cast<unsigned long long>(m.testCount),
        m.missed.size(), m.extra.size(), inBracket, cpu.bracket.size());
    EXPECT_EQ(m.missed.size(), 0u) << what;
    EXPECT_EQ(inBracket, m.extra.size()) << what << ": extras outside the tie bracket";
}

TEST_F(VoxelizeConservative, MeshesGiveTheExactConservativeSet) {
    for (const char* name : {"bunny00", "fandisk", "knot1", "armadillo"}) {
        SVOGI_SKIP_IF_MISSING_DATA(meshPath(name));
        const Scene scene = loadScene(meshPath(name));
        for (const int n : resolutionsFor(name)) {
            const auto start = std::chrono::steady_clock::now();
            const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), n);
            const ConservativeVoxelization cpu = conservativeVoxelSet(scene, grid);
            const std::vector<std::uint64_t> gpu =
                voxelize(scene, grid, VoxelizeMode::Conservative);
            const std::string what = fmt::format("{} at {}", name, n);
            expectExactlyC(gpu, cpu, what);
            std::printf(
                "[conservative] %s: %.2f s\n", what.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
    }
}

TEST_F(VoxelizeConservative, ThinSetLiesInsideTheReferenceSets) {
    for (const char* name : {"bunny00", "fandisk", "knot1", "armadillo"}) {
        SVOGI_SKIP_IF_MISSING_DATA(meshPath(name));
        const Scene scene = loadScene(meshPath(name));
        for (const int n : resolutionsFor(name)) {
            const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), n);
            const std::vector<std::uint64_t> thin = voxelize(scene, grid, VoxelizeMode::Thin);
            const ConservativeVoxelization c = conservativeVoxelSet(scene, grid);
            const VoxelSetMetrics vsC = compareVoxelSets(thin, c.voxels);
            const VoxelSetMetrics vs6 = compareVoxelSets(thin, sixSeparatingVoxelSet(scene, grid));
            const std::string what = fmt::format("{}_{}", name, n);
            std::printf("[thin] %s vs C: %s\n[thin] %s vs 6-separating: %s\n", what.c_str(),
                        vsC.summary().c_str(), what.c_str(), vs6.summary().c_str());
            RecordProperty("thin_recall_C_" + what, fmt::format("{:.4f}", vsC.recall));
            RecordProperty("thin_recall_6sep_" + what, fmt::format("{:.4f}", vs6.recall));
            EXPECT_EQ(vsC.extra.size(), 0u) << what;
            EXPECT_EQ(vs6.extra.size(), 0u) << what;
        }
    }
}

TEST_F(VoxelizeConservative, ZeroAreaTrianglesMarkTheVoxelsTheirPointsTouch) {
    // h = 1/8 over [0, 1]^3: grid coordinates 8 p are exact in float.
    const VoxelGridMap grid(glm::dvec3(0.0), 0.125, 8);
    // A point inside voxel (2, 3, 4): that voxel.
    const Scene point = gridScene(grid, {{2.5, 3.5, 4.5}, {2.5, 3.5, 4.5}, {2.5, 3.5, 4.5}});
    EXPECT_EQ(voxelize(point, grid, VoxelizeMode::Conservative), indices(grid, {{2, 3, 4}}));
    EXPECT_TRUE(voxelize(point, grid, VoxelizeMode::Thin).empty());
    // A point on a grid corner touches the 8 voxels around it.
    const Scene corner = gridScene(grid, {{3, 3, 3}, {3, 3, 3}, {3, 3, 3}});
    std::vector<glm::ivec3> around;
    for (int z = 2; z <= 3; ++z)
        for (int y = 2; y <= 3; ++y)
            for (int x = 2; x <= 3; ++x)
                around.push_back({x, y, z});
    EXPECT_EQ(voxelize(corner, grid, VoxelizeMode::Conservative), indices(grid, around));
    // Collinear points: the voxels the segment passes through.
    const Scene segment = gridScene(grid, {{1.5, 1.5, 1.5}, {3.5, 1.5, 1.5}, {5.5, 1.5, 1.5}});
    EXPECT_EQ(voxelize(segment, grid, VoxelizeMode::Conservative),
              indices(grid, {{1, 1, 1}, {2, 1, 1}, {3, 1, 1}, {4, 1, 1}, {5, 1, 1}}));
    EXPECT_TRUE(voxelize(segment, grid, VoxelizeMode::Thin).empty());
    // A slanted segment: the CPU's C.
    const Scene slanted = gridScene(grid, {{0.7, 1.2, 6.1}, {6.3, 5.9, 2.2}, {3.5, 3.55, 4.15}});
    expectExactlyC(voxelize(slanted, grid, VoxelizeMode::Conservative),
                   conservativeVoxelSet(slanted, grid), "slanted segment");
}

TEST_F(VoxelizeConservative, FaceOnAVoxelPlaneMarksBothSides) {
    const VoxelGridMap grid(glm::dvec3(0.0), 0.125, 8);
    // A square in the plane z = 4 over x, y in [2.25, 5.75]: voxels 2..5 in x and y, on both
    // sides (z = 3 and z = 4) in conservative mode; thin puts it in one layer.
    const Scene face = gridScene(grid, {{2.25, 2.25, 4},
                                        {5.75, 2.25, 4},
                                        {5.75, 5.75, 4},
                                        {2.25, 2.25, 4},
                                        {5.75, 5.75, 4},
                                        {2.25, 5.75, 4}});
    std::vector<glm::ivec3> both, upper;
    for (int z = 3; z <= 4; ++z)
        for (int y = 2; y <= 5; ++y)
            for (int x = 2; x <= 5; ++x) {
                both.push_back({x, y, z});
                if (z == 4)
                    upper.push_back({x, y, z});
            }
    EXPECT_EQ(voxelize(face, grid, VoxelizeMode::Conservative), indices(grid, both));
    EXPECT_EQ(voxelize(face, grid, VoxelizeMode::Thin), indices(grid, upper));
    // An edge of the square on the plane x = 2 too: the layer x = 1 joins along it.
    const Scene edge = gridScene(grid, {{2, 2.5, 4}, {5.5, 2.5, 4}, {2, 5.5, 4}});
    expectExactlyC(voxelize(edge, grid, VoxelizeMode::Conservative),
                   conservativeVoxelSet(edge, grid), "edge on x = 2");
}

TEST_F(VoxelizeConservative, TrianglesLeavingTheGridMarkOnlyInGridVoxels) {
    const VoxelGridMap grid(glm::dvec3(0.0), 0.125, 8);
    // A large tilted triangle crossing the grid's faces, and one wholly outside.
    const Scene crossing = gridScene(grid, {{-3.1, 1.3, 2.2}, {11.4, 2.7, 5.9}, {3.3, 12.6, 9.7}});
    const std::vector<std::uint64_t> gpu = voxelize(crossing, grid, VoxelizeMode::Conservative);
    const ConservativeVoxelization cpu = conservativeVoxelSet(crossing, grid);
    EXPECT_GT(cpu.voxels.size(), 20u);
    expectExactlyC(gpu, cpu, "crossing the grid");
    const Scene outside = gridScene(grid, {{-3, -2, 1}, {-1, -2, 3}, {-2, -1.5, 5}});
    EXPECT_TRUE(voxelize(outside, grid, VoxelizeMode::Conservative).empty());
    EXPECT_TRUE(conservativeVoxelSet(outside, grid).voxels.empty());
}

TEST_F(VoxelizeConservative, RandomTrianglesAndSliversGiveTheExactSet) {
    // Small scenes (so that one triangle's voxels are rarely hidden by another's) of random
    // triangles, large and small, steep and flat, and slivers (one vertex within 1e-4 voxel of
    // the opposite edge), which take the bounding-quad path of the geometry shader.
    const VoxelGridMap grid(glm::dvec3(0.0), 1.0 / 16.0, 16);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(0.5, 15.5), unit(0.0, 1.0);
    for (int scene = 0; scene < 6; ++scene) {
        std::vector<glm::dvec3> points;
        for (int t = 0; t < 8; ++t) {
            const glm::dvec3 a(coordinate(random), coordinate(random), coordinate(random));
            const double size = t % 2 == 0 ? 2.0 : 12.0;
            const glm::dvec3 b =
                a + size * glm::dvec3(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5);
            glm::dvec3 c =
                a + size * glm::dvec3(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5);
            if (t % 4 == 3)
                c = glm::mix(a, b, unit(random)) + glm::dvec3(1e-4, -1e-4, 0.0);
            points.insert(points.end(), {a, b, c});
        }
        const Scene s = gridScene(grid, points);
        expectExactlyC(voxelize(s, grid, VoxelizeMode::Conservative), conservativeVoxelSet(s, grid),
                       fmt::format("random scene {}", scene));
    }
}

TEST_F(VoxelizeConservative, FragmentListGivesTheDenseVoxelSet) {
    VoxelFragmentListStage fragments(VoxelFragmentListOptions{.mode = VoxelizeMode::Conservative});
    EXPECT_EQ(fragments.options().toJson().at("mode"), "conservative");
    for (const char* name : {"bunny00", "fandisk"}) {
        SVOGI_SKIP_IF_MISSING_DATA(meshPath(name));
        const Scene scene = loadScene(meshPath(name));
        const int n = 64;
        const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), n);
        fragments.run(GpuScene(scene), grid);
        const std::vector<std::uint64_t> list = test::fragmentVoxels(fragments, grid);
        EXPECT_EQ(list, voxelize(scene, grid, VoxelizeMode::Conservative)) << name;
        EXPECT_GT(list.size(), 1000u) << name;
    }
}

TEST(VoxelizeMode, OptionsJson) {
    const VoxelizeOptions o{.memoryBudgetBytes = 12345, .mode = VoxelizeMode::Conservative};
    EXPECT_EQ(o.toJson(),
              (nlohmann::json{{"memory_budget_bytes", 12345}, {"mode", "conservative"}}));
    EXPECT_EQ(VoxelizeOptions::fromJson(o.toJson()).mode, VoxelizeMode::Conservative);
    EXPECT_EQ(VoxelizeOptions::fromJson({{"mode", "thin"}}).mode, VoxelizeMode::Thin);
    EXPECT_EQ(VoxelizeOptions::fromJson(nlohmann::json::object()).mode, VoxelizeMode::Thin);
    EXPECT_THROW(VoxelizeOptions::fromJson({{"mode", "fat"}}), Error);
    EXPECT_THROW(VoxelizeOptions::fromJson({{"mode", 1}}), Error);
}

}  // namespace
}  // namespace svogi
