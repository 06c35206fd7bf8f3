// The GPU voxelizer's surface modes against CGAL itself (validation/cgal_reference.hpp), not
// only against the CPU SAT of core/reference/conservative_voxelizer.hpp: on the libcgal-demo meshes
// at N = 32 and 64, conservative mode (both outputs: the dense volume and the octree's fragment
// list) equals CGAL's exact set C except inside the 1e-4-voxel tie band; thin mode lies inside
// C and the 6-separating set. And the sets hold water as their names promise: a 26-connected
// flood from outside does not reach the inside of a closed mesh through C or through the GPU's
// conservative set, and a 6-connected one does not get through the 6-separating set.
#include "core/compare/voxel_set_analysis.hpp"
#include "core/compare/voxel_set_metrics.hpp"
#include "core/io/scene_loader.hpp"
#include "core/reference/conservative_voxelizer.hpp"
#include "gpu/octree/voxel_fragment_list.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "tests/gpu/gl_test_environment.hpp"
#include "tests/gpu/voxel_set_download.hpp"
#include "tests/test_meshes.hpp"
#include "validation/cgal_reference.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>
#include <tuple>
#include <vector>

namespace svogi {
namespace {

using Indices = std::vector<std::uint64_t>;

// a minus b, both sorted.
Indices minus(const Indices& a, const Indices& b) {
    Indices out;
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}

class SurfaceModesAgainstCgal : public ::testing::TestWithParam<std::tuple<const char*, int>> {
  protected:
    void SetUp() override {
        test::glContext();
        const std::filesystem::path path = std::filesystem::path(SVOGI_SOURCE_DIR) / "data" /
                                           "meshes" /
                                           (std::string(std::get<0>(GetParam())) + ".off");
        SVOGI_SKIP_IF_MISSING_DATA(path);
        m_scene = loadScene(path);
        m_grid = VoxelGridMap::around(m_scene.bounds(), std::get<1>(GetParam()));
        m_c = sortedLinearIndices(m_grid, cgalConservativeVoxels(m_scene, m_grid));
        m_solid = sortedLinearIndices(m_grid, cgalSolidVoxels(m_scene, m_grid));
        m_what = fmt::format("{} at {}", std::get<0>(GetParam()), std::get<1>(GetParam()));
    }

    Indices denseVoxels(VoxelizeMode mode) const {
        const GpuScene gpuScene(m_scene);
        VoxelizeStage stage(
            VoxelizeOptions{.memoryBudgetBytes = std::size_t{1} << 30, .mode = mode});
        DenseVolume volume =
            DenseVolume::allocate(m_grid, gpuScene.hasEmissiveMaterial(), std::size_t{1} << 30);
        stage.run(gpuScene, volume);
        return test::occupiedVoxels(volume);
    }

    Indices fragmentListVoxels(VoxelizeMode mode) const {
        const GpuScene gpuScene(m_scene);
        VoxelFragmentListOptions options;
        options.mode = mode;
        VoxelFragmentListStage stage(options);
        stage.run(gpuScene, m_grid);
        return test::fragmentVoxels(stage, m_grid);
    }

    Scene m_scene;
    VoxelGridMap m_grid{glm::dvec3(0.0), 1.0, 1};
    Indices m_c;
    Indices m_solid;
    std::string m_what;
};

TEST_P(SurfaceModesAgainstCgal, ConservativeEqualsCgalOutsideTheTieBand) {
    const Indices band = conservativeTieBand(m_scene, m_grid);
    for (const auto& [output, gpu] :
         {std::pair{"dense", denseVoxels(VoxelizeMode::Conservative)},
          std::pair{"fragments", fragmentListVoxels(VoxelizeMode::Conservative)}}) {
        const Indices extra = minus(gpu, m_c), missed = minus(m_c, gpu);
        std::printf("[cgal] %s, %s: |C| %zu, GPU %zu, extra %zu, missed %zu, tie band %zu\n",
                    m_what.c_str(), output, m_c.size(), gpu.size(), extra.size(), missed.size(),
                    band.size());
        EXPECT_TRUE(minus(extra, band).empty()) << m_what << " " << output << ": extra voxels "
                                                << "outside the tie band";
        EXPECT_TRUE(minus(missed, band).empty()) << m_what << " " << output << ": missed voxels "
                                                 << "outside the tie band";
        // Ties are rare: a handful of voxels where a vertex touches a voxel face.
        EXPECT_LE(extra.size() + missed.size(), 8u) << m_what << " " << output;
        const LeakTestResult leak =
            leakTest(gpu, m_solid, m_grid.resolution(), VoxelConnectivity::TwentySix);
        EXPECT_GT(leak.insideVoxels, 0u) << m_what;
        EXPECT_FALSE(leak.leaks()) << m_what << " " << output << ": " << leak.reached
                                   << " inside voxels reached by a 26-connected flood";
    }
    EXPECT_FALSE(leakTest(m_c, m_solid, m_grid.resolution(), VoxelConnectivity::TwentySix).leaks())
        << m_what << ": C itself leaks";
}

TEST_P(SurfaceModesAgainstCgal, ThinLiesInsideCAndTheSixSeparatingSet) {
    const Indices six = sixSeparatingVoxelSet(m_scene, m_grid);
    const Indices thin = fragmentListVoxels(VoxelizeMode::Thin);
    const VoxelSetMetrics vsC = compareVoxelSets(thin, m_c);
    const VoxelSetMetrics vs6 = compareVoxelSets(thin, six);
    std::printf("[cgal] %s, thin: recall against C %.4f, against the 6-separating set %.4f\n",
                m_what.c_str(), vsC.recall, vs6.recall);
    // No extra voxel, except within the rasterizer's snapping distance of the rule (at 32 and
    // 64 there are none; at 128 and 256 a few, see docs/validation.md).
    EXPECT_TRUE(minus(vsC.extra, conservativeTieBand(m_scene, m_grid, kThinSnapTolerance)).empty())
        << m_what;
    EXPECT_TRUE(
        minus(vs6.extra, sixSeparatingVoxelSet(m_scene, m_grid, true, kThinSnapTolerance)).empty())
        << m_what;
    EXPECT_LE(vsC.extra.size() + vs6.extra.size(), 4u) << m_what;
    // The 6-separating set lies inside C, and no 6-connected path of empty voxels crosses it.
    EXPECT_TRUE(minus(six, m_c).empty()) << m_what;
    const LeakTestResult leak = leakTest(six, m_solid, m_grid.resolution(), VoxelConnectivity::Six);
    EXPECT_FALSE(leak.leaks()) << m_what << ": a 6-connected flood reaches " << leak.reached
                               << " inside voxels through the 6-separating set";
}

INSTANTIATE_TEST_SUITE_P(Meshes, SurfaceModesAgainstCgal, test::testMeshParameters(),
                         test::testMeshParameterName);

}  // namespace
}  // namespace svogi
