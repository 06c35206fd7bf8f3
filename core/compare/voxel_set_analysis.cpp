#include "core/compare/voxel_set_analysis.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <iterator>
#include <limits>

namespace svogi {

namespace {

constexpr int kMaxResolution = 1024;

// One bit per voxel of an N^3 grid, by linear index: 128 MiB at N = 1024, where a byte mask
// would take 1 GiB.
class VoxelBitMask {
  public:
    explicit VoxelBitMask(std::uint64_t voxels) : m_words((voxels + 63) / 64, 0) {}
    bool test(std::uint64_t index) const { return (m_words[index >> 6] >> (index & 63)) & 1u; }
    void set(std::uint64_t index) { m_words[index >> 6] |= std::uint64_t{1} << (index & 63); }

  private:
    std::vector<std::uint64_t> m_words;
};

struct Coord {
    int i, j, k;
};

Coord coordOf(std::uint64_t index, int n) {
    const auto un = static_cast<std::uint64_t>(n);
    return {static_cast<int>(index % un), static_cast<int>((index / un) % un),
            static_cast<int>(index / (un * un))};
}

std::uint64_t indexOf(int i, int j, int k, int n) {
    const auto un = static_cast<std::uint64_t>(n);
    return static_cast<std::uint64_t>(i) +
           un * (static_cast<std::uint64_t>(j) + un * static_cast<std::uint64_t>(k));
}

void checkResolution(int resolution, const char* what) {
    SVOGI_CHECK(resolution >= 1 && resolution <= kMaxResolution,
                "{}: grid resolution {} is outside [1, {}]", what, resolution, kMaxResolution);
}

// The contract promises sorted, unique, in-grid indices; a violation would silently give
// wrong set differences, so it is an error rather than an assumption.
void checkVoxelSet(std::span<const std::uint64_t> set, int resolution, const char* what,
                   const char* name) {
    const std::uint64_t count = static_cast<std::uint64_t>(resolution) *
                                static_cast<std::uint64_t>(resolution) *
                                static_cast<std::uint64_t>(resolution);
    for (std::size_t s = 0; s < set.size(); ++s) {
        SVOGI_CHECK(set[s] < count, "{}: voxel index {} of '{}' is outside the {}^3 grid", what,
                    set[s], name, resolution);
        SVOGI_CHECK(s == 0 || set[s - 1] < set[s],
                    "{}: '{}' is not sorted ascending without duplicates (index {} after {})", what,
                    name, set[s], set[s - 1]);
    }
}

VoxelBitMask maskOf(std::span<const std::uint64_t> set, std::uint64_t voxels) {
    VoxelBitMask mask(voxels);
    for (const std::uint64_t index : set)
        mask.set(index);
    return mask;
}

// Calls visit(i, j, k) for every cell of the grid [0, n)^3 at Chebyshev distance exactly r
// from c (r >= 1): the two full faces |dk| = r, and the square rings |dk| < r.
template <typename Visit>
void forEachShellCell(const Coord& c, int r, int n, Visit&& visit) {
    const int k0 = std::max(c.k - r, 0), k1 = std::min(c.k + r, n - 1);
    const int j0 = std::max(c.j - r, 0), j1 = std::min(c.j + r, n - 1);
    const int i0 = std::max(c.i - r, 0), i1 = std::min(c.i + r, n - 1);
    for (int k = k0; k <= k1; ++k) {
        const bool kFace = k == c.k - r || k == c.k + r;
        for (int j = j0; j <= j1; ++j) {
            if (kFace || j == c.j - r || j == c.j + r) {
                for (int i = i0; i <= i1; ++i)
                    visit(i, j, k);
            } else {
                if (c.i - r >= 0)
                    visit(c.i - r, j, k);
                if (c.i + r < n)
                    visit(c.i + r, j, k);
            }
        }
    }
}

std::int64_t squared(std::int64_t x) {
    return x * x;
}

std::int64_t distanceSquared(const Coord& a, int i, int j, int k) {
    return squared(i - a.i) + squared(j - a.j) + squared(k - a.k);
}

// Nearest-voxel search in a voxel set: fine shells of Chebyshev radius 1..kBrick around the
// query (cheap when the nearest voxel is close, the common case), then shells of 8^3 bricks
// with an occupancy flag per brick (so a query far from the set, e.g. a stray voxel, costs
// bricks rather than voxels).
class NearestVoxelSearch {
  public:
    static constexpr int kBrick = 8;

    NearestVoxelSearch(std::span<const std::uint64_t> set, int n)
        : m_n(n),
          m_bricksPerAxis((n + kBrick - 1) / kBrick),
          m_mask(maskOf(set, static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(n) *
                                 static_cast<std::uint64_t>(n))),
          m_brickOccupied(static_cast<std::size_t>(m_bricksPerAxis) *
                              static_cast<std::size_t>(m_bricksPerAxis) *
                              static_cast<std::size_t>(m_bricksPerAxis),
                          0) {
        for (const std::uint64_t index : set) {
            const Coord c = coordOf(index, n);
            m_brickOccupied[brickIndex(c.i / kBrick, c.j / kBrick, c.k / kBrick)] = 1;
        }
    }

    bool contains(std::uint64_t index) const { return m_mask.test(index); }

    // The squared distance from `a` (not in the set) to the nearest voxel of the (non-empty)
    // set; or any value <= `enough` once one at most that far is found, since the caller (a
    // maximum over queries) does not need more.
    std::int64_t nearestSquared(const Coord& a, std::int64_t enough) const {
        std::int64_t best = std::numeric_limits<std::int64_t>::max();
        for (int r = 1; r <= kBrick; ++r) {
            if (squared(r) >= best || best <= enough)
                return best;
            forEachShellCell(a, r, m_n, [&](int i, int j, int k) {
                if (m_mask.test(indexOf(i, j, k, m_n)))
                    best = std::min(best, distanceSquared(a, i, j, k));
            });
        }
        if (squared(kBrick + 1) >= best || best <= enough)
            return best;
        const Coord brick{a.i / kBrick, a.j / kBrick, a.k / kBrick};
        scanBrick(a, brick.i, brick.j, brick.k, best);
        for (int r = 1; r <= m_bricksPerAxis; ++r) {
            // A brick r bricks away along some axis starts at least (r - 1) * kBrick + 1
            // voxels away along that axis, wherever `a` sits in its own brick.
            if (squared((r - 1) * kBrick + 1) >= best || best <= enough)
                return best;
            forEachShellCell(brick, r, m_bricksPerAxis, [&](int bi, int bj, int bk) {
                if (m_brickOccupied[brickIndex(bi, bj, bk)])
                    scanBrick(a, bi, bj, bk, best);
            });
        }
        return best;
    }

  private:
    std::size_t brickIndex(int bi, int bj, int bk) const {
        const auto b = static_cast<std::size_t>(m_bricksPerAxis);
        return static_cast<std::size_t>(bi) +
               b * (static_cast<std::size_t>(bj) + b * static_cast<std::size_t>(bk));
    }

    void scanBrick(const Coord& a, int bi, int bj, int bk, std::int64_t& best) const {
        const int i0 = bi * kBrick, j0 = bj * kBrick, k0 = bk * kBrick;
        const int i1 = std::min(i0 + kBrick, m_n), j1 = std::min(j0 + kBrick, m_n),
                  k1 = std::min(k0 + kBrick, m_n);
        // The brick's nearest point to `a` bounds every voxel in it from below.
        const std::int64_t bound = squared(std::clamp(a.i, i0, i1 - 1) - a.i) +
                                   squared(std::clamp(a.j, j0, j1 - 1) - a.j) +
                                   squared(std::clamp(a.k, k0, k1 - 1) - a.k);
        if (bound >= best)
            return;
        for (int k = k0; k < k1; ++k)
            for (int j = j0; j < j1; ++j)
                for (int i = i0; i < i1; ++i)
                    if (m_mask.test(indexOf(i, j, k, m_n)))
                        best = std::min(best, distanceSquared(a, i, j, k));
    }

    int m_n;
    int m_bricksPerAxis;
    VoxelBitMask m_mask;
    std::vector<std::uint8_t> m_brickOccupied;
};

// The flood works on rows along i, 64 voxels a word, instead of voxel by voxel: a row's
// reached voxels are its free voxels next to reached voxels of the neighbouring rows (the same
// i for 6, i - 1 .. i + 1 for 26), grown along the row through runs of free voxels with shifts
// and masks. A row whose reach grows queues its neighbouring rows again, until nothing
// changes: the fixpoint is the flood. Memory: two bit masks (free and reached) of N^3 bits
// each, rows padded to whole words (256 MiB at N = 1024, 32 MiB at 512), and a queue of N^2
// row numbers.
class RowFlood {
  public:
    RowFlood(std::span<const std::uint64_t> walls, int n, VoxelConnectivity connectivity)
        : m_n(n),
          m_words((n + 63) / 64),
          m_diagonal(connectivity == VoxelConnectivity::TwentySix),
          m_free(static_cast<std::size_t>(n) * static_cast<std::size_t>(n) *
                 static_cast<std::size_t>(m_words)),
          m_reached(m_free.size(), 0) {
        // All bits below N set in each row, then the walls cleared.
        for (std::size_t row = 0; row < rows(); ++row)
            for (int w = 0; w < m_words; ++w) {
                const int bits = std::min(64, n - 64 * w);
                m_free[row * static_cast<std::size_t>(m_words) + static_cast<std::size_t>(w)] =
                    bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
            }
        const auto un = static_cast<std::uint64_t>(n);
        for (const std::uint64_t index : walls) {
            const std::uint64_t i = index % un, row = index / un;
            m_free[row * static_cast<std::uint64_t>(m_words) + i / 64] &=
                ~(std::uint64_t{1} << (i % 64));
        }
        run();
    }

    bool reached(std::uint64_t index) const {
        const auto un = static_cast<std::uint64_t>(m_n);
        const std::uint64_t i = index % un, row = index / un;
        return (m_reached[row * static_cast<std::uint64_t>(m_words) + i / 64] >> (i % 64)) & 1u;
    }

    /// The reached voxels in linear-index order.
    std::vector<std::uint64_t> reachedVoxels() const {
        std::vector<std::uint64_t> voxels;
        const auto un = static_cast<std::uint64_t>(m_n);
        for (std::size_t row = 0; row < rows(); ++row)
            for (int w = 0; w < m_words; ++w)
                for (std::uint64_t bits = m_reached[row * static_cast<std::size_t>(m_words) +
                                                    static_cast<std::size_t>(w)];
                     bits != 0; bits &= bits - 1)
                    voxels.push_back(row * un + 64 * static_cast<std::uint64_t>(w) +
                                     static_cast<std::uint64_t>(std::countr_zero(bits)));
        return voxels;
    }

  private:
    std::size_t rows() const {
        return static_cast<std::size_t>(m_n) * static_cast<std::size_t>(m_n);
    }
    std::uint64_t* reachedRow(std::size_t row) {
        return &m_reached[row * static_cast<std::size_t>(m_words)];
    }
    const std::uint64_t* freeRow(std::size_t row) const {
        return &m_free[row * static_cast<std::size_t>(m_words)];
    }

    // Grows `x` (a subset of `f`) through the runs of `f` towards higher bits, within a word:
    // the doubling steps of an occluded fill.
    static std::uint64_t fillUp(std::uint64_t x, std::uint64_t f) {
        for (int shift = 1; shift < 64; shift *= 2) {
            x |= f & (x << shift);
            f &= f << shift;
        }
        return x;
    }
    static std::uint64_t fillDown(std::uint64_t x, std::uint64_t f) {
        for (int shift = 1; shift < 64; shift *= 2) {
            x |= f & (x >> shift);
            f &= f >> shift;
        }
        return x;
    }

    // Grows a row's seeds (a subset of its free voxels) to the whole runs of free voxels that
    // hold them: up through the words, then down, carrying across word boundaries.
    void fillRow(std::uint64_t* x, const std::uint64_t* f) const {
        for (int w = 0; w < m_words; ++w) {
            if (w > 0 && (x[w - 1] >> 63))
                x[w] |= f[w] & 1u;
            x[w] = fillUp(x[w], f[w]);
        }
        for (int w = m_words - 1; w >= 0; --w) {
            if (w < m_words - 1 && (x[w + 1] & 1u))
                x[w] |= f[w] & (std::uint64_t{1} << 63);
            x[w] = fillDown(x[w], f[w]);
        }
    }

    // Calls visit(row) for the rows next to (j, k): 4 for 6-connectivity, 8 for 26.
    template <typename Visit>
    void forEachNeighbourRow(int j, int k, Visit&& visit) const {
        for (int dk = -1; dk <= 1; ++dk)
            for (int dj = -1; dj <= 1; ++dj) {
                if ((dj == 0 && dk == 0) || (!m_diagonal && dj != 0 && dk != 0))
                    continue;
                const int nj = j + dj, nk = k + dk;
                if (nj < 0 || nk < 0 || nj >= m_n || nk >= m_n)
                    continue;
                visit(static_cast<std::size_t>(nj) +
                      static_cast<std::size_t>(m_n) * static_cast<std::size_t>(nk));
            }
    }

    void run() {
        const int n = m_n;
        const auto words = static_cast<std::size_t>(m_words);
        // Seeds: the whole of the rows on the grid's faces j, k = 0 or N - 1, the ends
        // i = 0 and i = N - 1 of the others.
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j) {
                const std::size_t row = static_cast<std::size_t>(j) +
                                        static_cast<std::size_t>(n) * static_cast<std::size_t>(k);
                std::uint64_t* x = reachedRow(row);
                const std::uint64_t* f = freeRow(row);
                if (j == 0 || k == 0 || j == n - 1 || k == n - 1) {
                    std::copy(f, f + words, x);
                } else {
                    x[0] = f[0] & 1u;
                    x[words - 1] |= f[words - 1] & (std::uint64_t{1} << ((n - 1) % 64));
                    fillRow(x, f);
                }
            }
        std::vector<std::uint32_t> queue(rows());
        std::vector<std::uint8_t> queued(rows(), 1);
        for (std::size_t row = 0; row < rows(); ++row)
            queue[row] = static_cast<std::uint32_t>(row);
        // A ring buffer: a row is in it at most once, so N^2 entries suffice.
        std::size_t head = 0, size = rows();
        std::vector<std::uint64_t> grown(words), dilated(words);
        while (size > 0) {
            const std::size_t row = queue[head];
            head = (head + 1) % rows();
            --size;
            queued[row] = 0;
            const int j = static_cast<int>(row % static_cast<std::size_t>(n));
            const int k = static_cast<int>(row / static_cast<std::size_t>(n));
            const std::uint64_t* f = freeRow(row);
            std::uint64_t* x = reachedRow(row);
            std::copy(x, x + words, grown.begin());
            forEachNeighbourRow(j, k, [&](std::size_t other) {
                const std::uint64_t* y = reachedRow(other);
                if (m_diagonal) {
                    for (std::size_t w = 0; w < words; ++w) {
                        dilated[w] = y[w] | (y[w] << 1) | (y[w] >> 1);
                        if (w > 0)
                            dilated[w] |= y[w - 1] >> 63;
                        if (w + 1 < words)
                            dilated[w] |= y[w + 1] << 63;
                    }
                    for (std::size_t w = 0; w < words; ++w)
                        grown[w] |= dilated[w] & f[w];
                } else {
                    for (std::size_t w = 0; w < words; ++w)
                        grown[w] |= y[w] & f[w];
                }
            });
            if (std::equal(grown.begin(), grown.end(), x))
                continue;
            fillRow(grown.data(), f);
            std::copy(grown.begin(), grown.end(), x);
            forEachNeighbourRow(j, k, [&](std::size_t other) {
                if (queued[other])
                    return;
                queued[other] = 1;
                queue[(head + size) % rows()] = static_cast<std::uint32_t>(other);
                ++size;
            });
        }
    }

    int m_n;
    int m_words;
    bool m_diagonal;
    std::vector<std::uint64_t> m_free;
    std::vector<std::uint64_t> m_reached;
};

void checkConnectivity(VoxelConnectivity connectivity, const char* what) {
    SVOGI_CHECK(
        connectivity == VoxelConnectivity::Six || connectivity == VoxelConnectivity::TwentySix,
        "{}: connectivity {} is neither 6 nor 26", what, static_cast<int>(connectivity));
}

// The flood's two row-padded bit masks and its queue of rows (row numbers and flags).
void requireFloodMemory(int n, const CpuWorkLimits& limits, const char* what) {
    const std::uint64_t rows = static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(n);
    const std::uint64_t words = static_cast<std::uint64_t>((n + 63) / 64);
    limits.requireMemory(fmt::format("{}: the flood's masks of the {}^3 grid", what, n),
                         rows * (2 * words * 8 + 5),
                         "two bit masks with rows padded to 64 voxels and a queue of rows");
}

}  // namespace

double directedHausdorffVoxels(std::span<const std::uint64_t> from,
                               std::span<const std::uint64_t> to, int resolution,
                               const CpuWorkLimits& limits) {
    constexpr const char* kWhat = "directed Hausdorff distance";
    checkResolution(resolution, kWhat);
    limits.requireMemory(fmt::format("{}: the {}^3 voxel mask", kWhat, resolution),
                         denseGridBytes(resolution, 1.0 / 8.0 + 1.0 / 512.0),
                         "one bit per voxel and a byte per 8^3 brick");
    checkVoxelSet(from, resolution, kWhat, "from");
    checkVoxelSet(to, resolution, kWhat, "to");
    if (from.empty())
        return 0.0;
    if (to.empty())
        return std::numeric_limits<double>::infinity();
    const NearestVoxelSearch search(to, resolution);
    std::int64_t maxSquared = 0;
    WorkTicker ticker(limits, kWhat, 256);
    for (const std::uint64_t index : from) {
        if (search.contains(index))
            continue;
        ticker.tick();
        maxSquared =
            std::max(maxSquared, search.nearestSquared(coordOf(index, resolution), maxSquared));
    }
    return std::sqrt(static_cast<double>(maxSquared));
}

std::vector<std::uint64_t> floodFromOutside(std::span<const std::uint64_t> walls, int resolution,
                                            VoxelConnectivity connectivity,
                                            const CpuWorkLimits& limits) {
    constexpr const char* kWhat = "flood from outside";
    checkResolution(resolution, kWhat);
    requireFloodMemory(resolution, limits, kWhat);
    checkConnectivity(connectivity, kWhat);
    checkVoxelSet(walls, resolution, kWhat, "walls");
    return RowFlood(walls, resolution, connectivity).reachedVoxels();
}

LeakTestResult leakTest(std::span<const std::uint64_t> walls, std::span<const std::uint64_t> inside,
                        int resolution, VoxelConnectivity connectivity,
                        const CpuWorkLimits& limits) {
    constexpr const char* kWhat = "leak test";
    checkResolution(resolution, kWhat);
    requireFloodMemory(resolution, limits, kWhat);
    limits.checkTime(kWhat);
    checkConnectivity(connectivity, kWhat);
    checkVoxelSet(walls, resolution, kWhat, "walls");
    checkVoxelSet(inside, resolution, kWhat, "inside");
    const RowFlood flood(walls, resolution, connectivity);
    LeakTestResult result;
    result.connectivity = connectivity;
    auto wall = walls.begin();
    for (const std::uint64_t index : inside) {
        while (wall != walls.end() && *wall < index)
            ++wall;
        if (wall != walls.end() && *wall == index)
            continue;
        ++result.insideVoxels;
        if (flood.reached(index))
            ++result.reached;
    }
    return result;
}

}  // namespace svogi
