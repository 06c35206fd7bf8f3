// The voxel fragment list (gpu/octree/voxel_fragment_list.hpp) against the CPU reference
// (core/reference/voxel_fragments.hpp) and the dense voxelizer: the same multiset of records, the
// same per-voxel fixed-point sums as the dense accumulator, an overflowing first list grown and
// drawn again, limits that cannot be met reported with their numbers, and bad resolutions.
#include "gpu/octree/voxel_fragment_list.hpp"
#include "tests/test_scenes.hpp"

#include "core/error.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "core/reference/voxel_fragments.hpp"
#include "core/scene/cornell_box.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace svogi {
namespace {

int subpixelBits() {
    GLint bits = 0;
    glGetIntegerv(GL_SUBPIXEL_BITS, &bits);
    return bits;
}

std::vector<VoxelFragment> downloadFragments(const VoxelFragmentListStage& stage) {
    const std::vector<std::uint32_t> words = stage.fragments().downloadValues<std::uint32_t>(
        0, std::size_t{stage.fragmentCount()} * stage.wordsPerFragment());
    return unpackVoxelFragments(words, stage.hasEmission());
}

std::vector<VoxelFragment> cpuFragments(const Scene& scene, const VoxelGridMap& grid) {
    return cpuVoxelFragments(scene, grid, {.subpixelBits = subpixelBits()});
}

// "" when the sorted lists are equal, else their sizes and the first difference.
std::string listDifference(std::vector<VoxelFragment> gpu, std::vector<VoxelFragment> cpu) {
    sortVoxelFragments(gpu);
    sortVoxelFragments(cpu);
    if (gpu == cpu)
        return "";
    const auto d = std::mismatch(gpu.begin(), gpu.end(), cpu.begin(), cpu.end());
    const auto show = [](const std::vector<VoxelFragment>& list, auto it) {
        if (it == list.end())
            return std::string("(end)");
        return fmt::format(
            "voxel ({}, {}, {}) albedo ({}, {}, {}, {}) normal ({}, {}, {}) "
            "emission ({}, {}, {})",
            it->voxel.x, it->voxel.y, it->voxel.z, it->albedo.r, it->albedo.g, it->albedo.b,
            it->albedo.a, it->normalQ.x, it->normalQ.y, it->normalQ.z, it->emissionQ.x,
            it->emissionQ.y, it->emissionQ.z);
    };
    return fmt::format("GPU {} fragments, CPU {}; first difference at {}: GPU {}, CPU {}",
                       gpu.size(), cpu.size(), d.first - gpu.begin(), show(gpu, d.first),
                       show(cpu, d.second));
}

class VoxelFragmentList : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        test::glContext();
        s_stage = std::make_unique<VoxelFragmentListStage>();
    }
    static void TearDownTestSuite() { s_stage.reset(); }
    static std::unique_ptr<VoxelFragmentListStage> s_stage;
};
std::unique_ptr<VoxelFragmentListStage> VoxelFragmentList::s_stage;

TEST_F(VoxelFragmentList, CornellBoxGivesTheCpuFragmentsExactly) {
    const Scene box = test::cornellBoxWithVoxelEmission();
    const GpuScene gpuScene(box);
    for (const int n : {32, 64}) {
        SCOPED_TRACE(fmt::format("N = {}", n));
        const VoxelGridMap grid = VoxelGridMap::around(box.bounds(), n);
        GpuTimer timer;
        s_stage->run(gpuScene, grid, &timer);
        ASSERT_TRUE(s_stage->hasEmission());
        EXPECT_EQ(s_stage->wordsPerFragment(), 6u);
        EXPECT_EQ(s_stage->emissionUnit(), voxelEmissionUnit(maxMaterialEmission(box)));
        EXPECT_GE(s_stage->capacity(), s_stage->fragmentCount());
        EXPECT_GE(s_stage->bytes(), std::size_t{s_stage->capacity()} * 24);
        const std::vector<VoxelFragment> cpu = cpuFragments(box, grid);
        EXPECT_GT(cpu.size(), std::size_t(5 * n * n));
        ASSERT_EQ(s_stage->fragmentCount(), cpu.size());
        EXPECT_EQ(listDifference(downloadFragments(*s_stage), cpu), "");
    }
}

TEST_F(VoxelFragmentList, PerVoxelSumsEqualTheDenseAccumulator) {
    const Scene box = test::cornellBoxWithVoxelEmission();
    const GpuScene gpuScene(box);
    VoxelizeStage dense;
    for (const int n : {32, 64}) {
        SCOPED_TRACE(fmt::format("N = {}", n));
        const VoxelGridMap grid = VoxelGridMap::around(box.bounds(), n);
        DenseVolume volume = DenseVolume::allocate(grid, true, std::size_t{1} << 30);
        dense.run(gpuScene, volume);
        s_stage->run(gpuScene, grid);
        ASSERT_EQ(dense.accumulatorWordsPerVoxel(), VoxelizeStage::kWordsPerVoxelWithEmission);
        const std::vector<std::uint32_t> accumulator =
            dense.accumulator().downloadValues<std::uint32_t>();
        // The fragments' sums in the accumulator's layout (64-bit emission as low, high words).
        const std::uint32_t words = VoxelizeStage::kWordsPerVoxelWithEmission;
        std::vector<std::uint64_t> sums(accumulator.size() / words * 11, 0);
        for (const VoxelFragment& f : downloadFragments(*s_stage)) {
            const std::size_t at = grid.linearIndex(glm::ivec3(f.voxel)) * 11;
            sums[at] += 1;
            for (int c = 0; c < 4; ++c)
                sums[at + 1 + static_cast<std::size_t>(c)] += f.albedo[c];
            for (int c = 0; c < 3; ++c) {
                sums[at + 5 + static_cast<std::size_t>(c)] += f.normalQ[c];
                sums[at + 8 + static_cast<std::size_t>(c)] += f.emissionQ[c];
            }
        }
        std::size_t differing = 0, occupied = 0;
        for (std::size_t v = 0; v < accumulator.size() / words; ++v) {
            const std::uint32_t* a = &accumulator[v * words];
            const std::uint64_t* s = &sums[v * 11];
            bool same = true;
            for (std::size_t w = 0; w < 8; ++w)
                same = same && s[w] == a[w];
            for (std::size_t c = 0; c < 3; ++c)
                same = same && s[8 + c] == (std::uint64_t{a[8 + 2 * c]} |
                                            std::uint64_t{a[9 + 2 * c]} << 32);
            differing += same ? 0 : 1;
            occupied += a[0] > 0 ? 1 : 0;
            if (!same && differing <= 5)
                ADD_FAILURE() << "voxel " << v << ": count " << a[0] << " vs " << s[0];
        }
        EXPECT_EQ(differing, 0u);
        EXPECT_GT(occupied, std::size_t(4 * n * n));
    }
}

TEST_F(VoxelFragmentList, OverflowingFirstListGrowsAndDrawsAgain) {
    const Scene box = test::cornellBoxWithVoxelEmission();
    const GpuScene gpuScene(box);
    const VoxelGridMap grid = VoxelGridMap::around(box.bounds(), 32);
    VoxelFragmentListStage stage(VoxelFragmentListOptions{.initialCapacity = 10});
    EXPECT_EQ(stage.options().toJson(),
              (nlohmann::json{{"initial_capacity", 10}, {"memory_budget_bytes", 2ull << 30}}));
    stage.run(gpuScene, grid);
    const std::vector<VoxelFragment> cpu = cpuFragments(box, grid);
    EXPECT_EQ(stage.passes(), 2);
    ASSERT_EQ(stage.fragmentCount(), cpu.size());
    EXPECT_EQ(stage.capacity(), stage.fragmentCount());
    EXPECT_EQ(listDifference(downloadFragments(stage), cpu), "");
    // The grown list serves the next run in one pass.
    stage.run(gpuScene, grid);
    EXPECT_EQ(stage.passes(), 1);
    EXPECT_EQ(stage.fragmentCount(), cpu.size());
    EXPECT_EQ(listDifference(downloadFragments(stage), cpu), "");
}

TEST_F(VoxelFragmentList, ListBeyondTheBudgetThrowsNamingTheNumbers) {
    const Scene box = test::cornellBoxWithVoxelEmission();
    const GpuScene gpuScene(box);
    const VoxelGridMap grid = VoxelGridMap::around(box.bounds(), 32);
    const std::size_t count = cpuFragments(box, grid).size();
    VoxelFragmentListStage stage(VoxelFragmentListOptions{.memoryBudgetBytes = 1024});
    EXPECT_EQ(stage.maxCapacity(true), 1024u / 24u);
    try {
        stage.run(gpuScene, grid);
        ADD_FAILURE() << "no error for a 1 KiB budget";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(fmt::format("{} voxel fragments need {} bytes", count, count * 24)),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find("memory budget of 1024 bytes"), std::string::npos) << message;
    }
    // An explicit first list over the budget is refused too.
    VoxelFragmentListStage asked(
        VoxelFragmentListOptions{.initialCapacity = 1000, .memoryBudgetBytes = 1024});
    EXPECT_THROW(asked.run(gpuScene, grid), Error);
}

TEST_F(VoxelFragmentList, ResolutionMustBeAPowerOfTwoUpTo2048) {
    const Scene box = test::cornellBoxWithVoxelEmission();
    const GpuScene gpuScene(box);
    const auto expectError = [&](int n, const std::string& words) {
        try {
            s_stage->run(gpuScene, VoxelGridMap(glm::dvec3(0.0), 1.0 / n, n));
            ADD_FAILURE() << "no error for N = " << n;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    };
    expectError(48, "resolution 48 is not a power of two");
    GLint viewport[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    // 4096 is past the record's 11 bits, or (on a small device) past its projection.
    expectError(4096, viewport[0] >= 4096 && viewport[1] >= 4096 ? "11 bits per axis" : "largest");
}

}  // namespace
}  // namespace svogi
