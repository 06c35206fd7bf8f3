// core/compare/voxel_set_analysis.hpp: the directed Hausdorff distance against hand cases and a
// brute-force double loop; the flood from outside against hand-built shells (closed, holed,
// 6-tight but 26-leaky) and against a brute-force relaxation to a fixpoint.
#include "core/compare/voxel_set_analysis.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace svogi {
namespace {

using VoxelSet = std::vector<std::uint64_t>;

std::uint64_t at(int i, int j, int k, int n) {
    return static_cast<std::uint64_t>(i) +
           static_cast<std::uint64_t>(n) *
               (static_cast<std::uint64_t>(j) +
                static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(k));
}

struct Ijk {
    int i, j, k;
};

Ijk ijkOf(std::uint64_t index, int n) {
    const auto un = static_cast<std::uint64_t>(n);
    return {static_cast<int>(index % un), static_cast<int>(index / un % un),
            static_cast<int>(index / (un * un))};
}

VoxelSet randomSet(int n, double density, std::mt19937& rng) {
    std::bernoulli_distribution take(density);
    VoxelSet set;
    for (std::uint64_t v = 0; v < static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(n) *
                                      static_cast<std::uint64_t>(n);
         ++v)
        if (take(rng))
            set.push_back(v);
    return set;
}

VoxelSet randomSetOfSize(int n, std::size_t count, std::mt19937& rng) {
    std::uniform_int_distribution<std::uint64_t> pick(0, static_cast<std::uint64_t>(n) *
                                                                 static_cast<std::uint64_t>(n) *
                                                                 static_cast<std::uint64_t>(n) -
                                                             1);
    std::set<std::uint64_t> set;
    while (set.size() < count)
        set.insert(pick(rng));
    return VoxelSet(set.begin(), set.end());
}

double bruteForceHausdorff(const VoxelSet& from, const VoxelSet& to, int n) {
    if (from.empty())
        return 0.0;
    if (to.empty())
        return std::numeric_limits<double>::infinity();
    double worst = 0.0;
    for (const std::uint64_t a : from) {
        const Ijk p = ijkOf(a, n);
        double best = std::numeric_limits<double>::infinity();
        for (const std::uint64_t b : to) {
            const Ijk q = ijkOf(b, n);
            const double di = p.i - q.i, dj = p.j - q.j, dk = p.k - q.k;
            best = std::min(best, std::sqrt(di * di + dj * dj + dk * dk));
        }
        worst = std::max(worst, best);
    }
    return worst;
}

TEST(VoxelSetAnalysis, HausdorffOfHandCases) {
    const int n = 16;
    EXPECT_DOUBLE_EQ(directedHausdorffVoxels({{at(2, 2, 2, n)}}, {{at(5, 6, 2, n)}}, n), 5.0);
    EXPECT_DOUBLE_EQ(directedHausdorffVoxels({{at(5, 6, 2, n)}}, {{at(2, 2, 2, n)}}, n), 5.0);
    // A subset is at distance 0 from its superset, not the other way round.
    const VoxelSet small{at(1, 1, 1, n), at(2, 1, 1, n)};
    const VoxelSet large{at(1, 1, 1, n), at(2, 1, 1, n), at(9, 1, 1, n)};
    EXPECT_EQ(directedHausdorffVoxels(small, large, n), 0.0);
    EXPECT_DOUBLE_EQ(directedHausdorffVoxels(large, small, n), 7.0);
    EXPECT_EQ(directedHausdorffVoxels(large, large, n), 0.0);
    EXPECT_EQ(directedHausdorffVoxels({}, large, n), 0.0);
    EXPECT_EQ(directedHausdorffVoxels({}, {}, n), 0.0);
    EXPECT_EQ(directedHausdorffVoxels(small, {}, n), std::numeric_limits<double>::infinity());
    // Opposite corners of a grid that is no multiple of the search's 8-voxel bricks.
    const int big = 203;
    EXPECT_DOUBLE_EQ(
        directedHausdorffVoxels({{at(0, 0, 0, big)}}, {{at(big - 1, big - 1, big - 1, big)}}, big),
        std::sqrt(3.0) * (big - 1));
    EXPECT_DOUBLE_EQ(directedHausdorffVoxels({{at(0, 0, 0, big), at(3, 0, 0, big)}},
                                             {{at(0, 100, 0, big), at(40, 0, 60, big)}}, big),
                     std::sqrt(40.0 * 40.0 + 60.0 * 60.0));
}

TEST(VoxelSetAnalysis, HausdorffMatchesBruteForceOnRandomSets) {
    const int n = 16;
    for (unsigned seed = 1; seed <= 6; ++seed) {
        std::mt19937 rng(seed);
        // Dense against dense (nearest voxel close), dense against a few voxels (far, through
        // the brick search), and sparse against sparse.
        const VoxelSet dense = randomSet(n, 0.2, rng);
        const VoxelSet other = randomSet(n, 0.05, rng);
        const VoxelSet few = randomSetOfSize(n, 1 + seed % 4, rng);
        const VoxelSet sparse = randomSetOfSize(n, 40, rng);
        const std::pair<const VoxelSet*, const VoxelSet*> cases[] = {
            {&dense, &other}, {&other, &dense}, {&dense, &few},   {&few, &dense},
            {&sparse, &few},  {&few, &sparse},  {&sparse, &other}};
        for (const auto& [from, to] : cases)
            EXPECT_DOUBLE_EQ(directedHausdorffVoxels(*from, *to, n),
                             bruteForceHausdorff(*from, *to, n))
                << "seed " << seed << ", |from| " << from->size() << ", |to| " << to->size();
    }
}

TEST(VoxelSetAnalysis, BadSetsAreErrors) {
    EXPECT_THROW(directedHausdorffVoxels({{4096}}, {{1}}, 16), Error);
    EXPECT_THROW(directedHausdorffVoxels({{1}}, {{3, 2}}, 16), Error);
    EXPECT_THROW(directedHausdorffVoxels({{1}}, {{2, 2}}, 16), Error);
    EXPECT_THROW(directedHausdorffVoxels({{1}}, {{1}}, 0), Error);
    EXPECT_THROW(floodFromOutside({{4096}}, 16, VoxelConnectivity::Six), Error);
    EXPECT_THROW(leakTest({{1}}, {{9, 8}}, 16, VoxelConnectivity::Six), Error);
    EXPECT_THROW(floodFromOutside({}, 16, static_cast<VoxelConnectivity>(7)), Error);
}

// The voxels of a cube [lo, hi]^3 with max-norm distance exactly r from its centre: a closed
// hollow box one voxel thick.
VoxelSet boxShell(int lo, int hi, int n) {
    VoxelSet set;
    for (int k = lo; k <= hi; ++k)
        for (int j = lo; j <= hi; ++j)
            for (int i = lo; i <= hi; ++i)
                if (i == lo || i == hi || j == lo || j == hi || k == lo || k == hi)
                    set.push_back(at(i, j, k, n));
    return set;
}

VoxelSet box(int lo, int hi, int n) {
    VoxelSet set;
    for (int k = lo; k <= hi; ++k)
        for (int j = lo; j <= hi; ++j)
            for (int i = lo; i <= hi; ++i)
                set.push_back(at(i, j, k, n));
    return set;
}

VoxelSet without(VoxelSet set, std::uint64_t voxel) {
    set.erase(std::remove(set.begin(), set.end(), voxel), set.end());
    return set;
}

VoxelSet with(VoxelSet set, std::uint64_t voxel) {
    set.insert(std::lower_bound(set.begin(), set.end(), voxel), voxel);
    return set;
}

TEST(VoxelSetAnalysis, ClosedShellHoldsWater) {
    const int n = 16;
    const VoxelSet walls = boxShell(2, 13, n);
    const VoxelSet inside = box(3, 12, n);
    for (const VoxelConnectivity c : {VoxelConnectivity::Six, VoxelConnectivity::TwentySix}) {
        const LeakTestResult result = leakTest(walls, inside, n, c);
        EXPECT_EQ(result.connectivity, c);
        EXPECT_EQ(result.insideVoxels, 1000u);
        EXPECT_EQ(result.reached, 0u);
        EXPECT_FALSE(result.leaks());
        // Everything but the shell and its inside is reached.
        EXPECT_EQ(floodFromOutside(walls, n, c).size(), 16u * 16 * 16 - 12 * 12 * 12);
    }
}

TEST(VoxelSetAnalysis, HoleInTheShellLeaks) {
    const int n = 16;
    const VoxelSet walls = without(boxShell(2, 13, n), at(7, 7, 2, n));
    const VoxelSet inside = box(3, 12, n);
    for (const VoxelConnectivity c : {VoxelConnectivity::Six, VoxelConnectivity::TwentySix}) {
        const LeakTestResult result = leakTest(walls, inside, n, c);
        EXPECT_EQ(result.insideVoxels, 1000u);
        EXPECT_EQ(result.reached, 1000u);
        EXPECT_TRUE(result.leaks());
    }
    // Walls listed in `inside` are not inside voxels.
    EXPECT_EQ(leakTest(walls, box(2, 13, n), n, VoxelConnectivity::Six).insideVoxels, 1001u);
}

TEST(VoxelSetAnalysis, DiagonalGapsLeakOnlyAtTwentySix) {
    const int n = 16;
    // The hole plugged from below: the hole voxel's face neighbours are all walls, but its
    // corner neighbours below the shell are outside.
    {
        const VoxelSet walls = with(without(boxShell(2, 13, n), at(7, 7, 2, n)), at(7, 7, 1, n));
        const VoxelSet inside = box(3, 12, n);
        EXPECT_FALSE(leakTest(walls, inside, n, VoxelConnectivity::Six).leaks());
        EXPECT_EQ(leakTest(walls, inside, n, VoxelConnectivity::TwentySix).reached, 1000u);
    }
    // A staircase wall: the region i, j, k in [3, 12] with i + j <= 20, walled by its closed
    // box shell except where only a diagonal touches the region (i + j >= 22). The stairs stop
    // a face-connected flood; a corner-connected one passes between the steps.
    {
        VoxelSet inside, walls;
        for (int k = 2; k <= 13; ++k)
            for (int j = 2; j <= 13; ++j)
                for (int i = 2; i <= 13; ++i) {
                    const bool inRegion =
                        k >= 3 && k <= 12 && j >= 3 && j <= 12 && i >= 3 && i <= 12 && i + j <= 20;
                    bool nearRegion = false;
                    for (int dk = -1; dk <= 1; ++dk)
                        for (int dj = -1; dj <= 1; ++dj)
                            for (int di = -1; di <= 1; ++di) {
                                const int a = i + di, b = j + dj, c = k + dk;
                                nearRegion |= c >= 3 && c <= 12 && b >= 3 && b <= 12 && a >= 3 &&
                                              a <= 12 && a + b <= 20;
                            }
                    if (inRegion)
                        inside.push_back(at(i, j, k, n));
                    else if (nearRegion && i + j <= 21)
                        walls.push_back(at(i, j, k, n));
                }
        const LeakTestResult six = leakTest(walls, inside, n, VoxelConnectivity::Six);
        EXPECT_EQ(six.insideVoxels, inside.size());
        EXPECT_FALSE(six.leaks());
        const LeakTestResult all = leakTest(walls, inside, n, VoxelConnectivity::TwentySix);
        EXPECT_EQ(all.reached, inside.size());
    }
}

// The reference flood: mark outer-layer empty voxels, then sweep the whole grid, marking
// every empty voxel next to a marked one, until a sweep marks nothing.
VoxelSet bruteForceFlood(const VoxelSet& walls, int n, VoxelConnectivity connectivity) {
    const std::size_t count =
        static_cast<std::size_t>(n) * static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
    std::vector<char> wall(count, 0), reached(count, 0);
    for (const std::uint64_t v : walls)
        wall[v] = 1;
    for (std::uint64_t v = 0; v < count; ++v) {
        const Ijk p = ijkOf(v, n);
        if (!wall[v] &&
            (p.i == 0 || p.j == 0 || p.k == 0 || p.i == n - 1 || p.j == n - 1 || p.k == n - 1))
            reached[v] = 1;
    }
    for (bool changed = true; changed;) {
        changed = false;
        for (std::uint64_t v = 0; v < count; ++v) {
            if (wall[v] || reached[v])
                continue;
            const Ijk p = ijkOf(v, n);
            for (int dk = -1; dk <= 1 && !reached[v]; ++dk)
                for (int dj = -1; dj <= 1 && !reached[v]; ++dj)
                    for (int di = -1; di <= 1 && !reached[v]; ++di) {
                        const int steps = std::abs(di) + std::abs(dj) + std::abs(dk);
                        if (steps == 0 || (steps > 1 && connectivity == VoxelConnectivity::Six))
                            continue;
                        const int i = p.i + di, j = p.j + dj, k = p.k + dk;
                        if (i < 0 || j < 0 || k < 0 || i >= n || j >= n || k >= n)
                            continue;
                        if (reached[at(i, j, k, n)]) {
                            reached[v] = 1;
                            changed = true;
                        }
                    }
        }
    }
    VoxelSet result;
    for (std::uint64_t v = 0; v < count; ++v)
        if (reached[v])
            result.push_back(v);
    return result;
}

// A second reference for grids too large for the sweeps: a breadth-first search voxel by
// voxel from every empty outer voxel.
VoxelSet breadthFirstFlood(const VoxelSet& walls, int n, VoxelConnectivity connectivity) {
    const std::size_t count =
        static_cast<std::size_t>(n) * static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
    std::vector<char> blocked(count, 0), reached(count, 0);
    for (const std::uint64_t v : walls)
        blocked[v] = 1;
    std::vector<std::uint64_t> queue;
    for (std::uint64_t v = 0; v < count; ++v) {
        const Ijk p = ijkOf(v, n);
        if (!blocked[v] &&
            (p.i == 0 || p.j == 0 || p.k == 0 || p.i == n - 1 || p.j == n - 1 || p.k == n - 1)) {
            blocked[v] = reached[v] = 1;
            queue.push_back(v);
        }
    }
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const Ijk p = ijkOf(queue[head], n);
        for (int dk = -1; dk <= 1; ++dk)
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di) {
                    const int steps = std::abs(di) + std::abs(dj) + std::abs(dk);
                    if (steps == 0 || (steps > 1 && connectivity == VoxelConnectivity::Six))
                        continue;
                    const int i = p.i + di, j = p.j + dj, k = p.k + dk;
                    if (i < 0 || j < 0 || k < 0 || i >= n || j >= n || k >= n)
                        continue;
                    const std::uint64_t v = at(i, j, k, n);
                    if (!blocked[v]) {
                        blocked[v] = reached[v] = 1;
                        queue.push_back(v);
                    }
                }
    }
    VoxelSet result;
    for (std::uint64_t v = 0; v < count; ++v)
        if (reached[v])
            result.push_back(v);
    return result;
}

TEST(VoxelSetAnalysis, FloodMatchesBreadthFirstSearchAcrossWords) {
    // Rows of 130 voxels span three 64-bit words, the last one partly.
    const int n = 130;
    for (const double density : {0.3, 0.6}) {
        std::mt19937 rng(7);
        const VoxelSet walls = randomSet(n, density, rng);
        for (const VoxelConnectivity c : {VoxelConnectivity::Six, VoxelConnectivity::TwentySix})
            EXPECT_EQ(floodFromOutside(walls, n, c), breadthFirstFlood(walls, n, c))
                << "density " << density << ", connectivity " << static_cast<int>(c);
    }
    // A closed shell across the word boundaries at i = 64 and 128, with and without a hole.
    VoxelSet shell;
    for (int k = 60; k <= 129; ++k)
        for (int j = 60; j <= 129; ++j)
            for (int i = 60; i <= 129; ++i)
                if (i == 60 || i == 129 || j == 60 || j == 129 || k == 60 || k == 129)
                    shell.push_back(at(i, j, k, n));
    const VoxelSet inside{at(61, 61, 61, n), at(64, 100, 100, n), at(128, 128, 128, n)};
    EXPECT_FALSE(leakTest(shell, inside, n, VoxelConnectivity::TwentySix).leaks());
    EXPECT_EQ(
        leakTest(without(shell, at(129, 90, 90, n)), inside, n, VoxelConnectivity::Six).reached,
        3u);
}

TEST(VoxelSetAnalysis, FloodMatchesBruteForceOnRandomWalls) {
    const int n = 12;
    for (unsigned seed = 1; seed <= 4; ++seed)
        // Densities around both percolation thresholds, where the reached set is intricate.
        for (const double density : {0.3, 0.55, 0.75}) {
            std::mt19937 rng(seed);
            const VoxelSet walls = randomSet(n, density, rng);
            for (const VoxelConnectivity c : {VoxelConnectivity::Six, VoxelConnectivity::TwentySix})
                EXPECT_EQ(floodFromOutside(walls, n, c), bruteForceFlood(walls, n, c))
                    << "seed " << seed << ", density " << density << ", connectivity "
                    << static_cast<int>(c);
        }
    // Degenerate grids: no walls at all, and a single voxel.
    EXPECT_EQ(floodFromOutside({}, 3, VoxelConnectivity::Six).size(), 27u);
    EXPECT_EQ(floodFromOutside({}, 1, VoxelConnectivity::TwentySix), VoxelSet{0});
    EXPECT_TRUE(floodFromOutside({{0}}, 1, VoxelConnectivity::Six).empty());
}

}  // namespace
}  // namespace svogi
