// forEachVoxelNearTrianglePlane (core/grid/voxel_box.hpp): it visits every voxel of the range whose
// grown box meets the triangle (the exact SAT of core/reference/conservative_voxelizer.hpp says
// which), each once, and for a triangle across the grid far fewer than the range's volume.
#include "core/grid/voxel_box.hpp"
#include "core/reference/conservative_voxelizer.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace svogi {
namespace {

TEST(TrianglePlaneVoxels, VisitsEveryVoxelTheTriangleMeetsAndFewOthers) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(0.0, 32.0);
    const glm::ivec3 lo(0), hi(31);
    for (int trial = 0; trial < 200; ++trial) {
        std::array<glm::dvec3, 3> p;
        for (glm::dvec3& v : p)
            v = {coordinate(random), coordinate(random), coordinate(random)};
        if (trial % 4 == 0)
            p[2] = p[0] + 1e-3 * (p[1] - p[0]) + glm::dvec3(0, 0, 1e-9);  // a sliver
        const double grow = trial % 2 == 0 ? 0.0 : 0.01;
        std::set<std::uint64_t> visited;
        std::size_t visits = 0;
        forEachVoxelNearTrianglePlane(p, lo, hi, grow, [&](const glm::ivec3& v) {
            ++visits;
            visited.insert(static_cast<std::uint64_t>(v.x + 32 * (v.y + 32 * v.z)));
        });
        ASSERT_EQ(visits, visited.size()) << "a voxel visited twice, trial " << trial;
        std::size_t meeting = 0;
        for (int z = 0; z < 32; ++z)
            for (int y = 0; y < 32; ++y)
                for (int x = 0; x < 32; ++x) {
                    const glm::dvec3 v(x, y, z);
                    if (triangleBoxSeparation(p[0], p[1], p[2], v, v + 1.0) > grow)
                        continue;
                    ++meeting;
                    ASSERT_TRUE(visited.count(static_cast<std::uint64_t>(x + 32 * (y + 32 * z))))
                        << "trial " << trial << " misses voxel " << x << " " << y << " " << z;
                }
        EXPECT_GT(meeting, 0u);
    }
    // A triangle across the whole grid: at most 7 voxels per column (|n|_1 / |n_d| + 4), not 32.
    const std::array<glm::dvec3, 3> big = {glm::dvec3(0, 0, 3), glm::dvec3(32, 0, 20),
                                           glm::dvec3(0, 32, 29)};
    std::size_t visits = 0;
    forEachVoxelNearTrianglePlane(big, lo, hi, 0.0, [&](const glm::ivec3&) { ++visits; });
    EXPECT_LE(visits, std::size_t{7} * 32 * 32);
}

}  // namespace
}  // namespace svogi
