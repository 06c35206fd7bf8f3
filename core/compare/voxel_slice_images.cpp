#include "core/compare/voxel_slice_images.hpp"

#include "core/error.hpp"
#include "core/io/image.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <system_error>

namespace svogi {

namespace {

constexpr int kMaxResolution = 1024;
// One slice image's side in pixels at most: a typo in pixelsPerVoxel should not allocate
// gigabytes.
constexpr int kMaxSlicePixels = 8192;
constexpr int kGapPixels = 2;

enum VoxelClass : std::uint8_t { kEmpty = 0, kCommon = 1, kExtra = 2, kMissed = 3 };

// The documented sRGB colours as the linear values whose PNG encoding gives them back.
glm::vec4 linearColour(int r, int g, int b) {
    return glm::vec4(srgbToLinear(static_cast<float>(r) / 255.0f),
                     srgbToLinear(static_cast<float>(g) / 255.0f),
                     srgbToLinear(static_cast<float>(b) / 255.0f), 1.0f);
}

glm::vec4 classColour(std::uint8_t c) {
    switch (c) {
        case kCommon:
            return linearColour(200, 200, 200);
        case kExtra:
            return linearColour(230, 40, 40);
        case kMissed:
            return linearColour(50, 110, 255);
        default:
            return linearColour(0, 0, 0);
    }
}

struct VoxelCoord {
    int i, j, k;
};

VoxelCoord coordOf(std::uint64_t index, int n) {
    const auto un = static_cast<std::uint64_t>(n);
    return {static_cast<int>(index % un), static_cast<int>((index / un) % un),
            static_cast<int>(index / (un * un))};
}

// (slice, column, row-from-bottom) of a voxel for a slice normal along `axis`: x slices are
// over (j, k), y slices over (k, i), z slices over (i, j).
struct SlicePosition {
    int slice, u, v;
};

SlicePosition slicePosition(const VoxelCoord& c, int axis) {
    switch (axis) {
        case 0:
            return {c.i, c.j, c.k};
        case 1:
            return {c.j, c.k, c.i};
        default:
            return {c.k, c.i, c.j};
    }
}

void checkSet(std::span<const std::uint64_t> set, std::uint64_t voxels, int n, const char* name) {
    for (const std::uint64_t index : set)
        SVOGI_CHECK(index < voxels,
                    "voxel slice images: voxel index {} of '{}' is outside the {}^3 grid", index,
                    name, n);
}

// Paints one slice (n x n classes, row v = 0 the bottom) into `image` at (x0, y0), each voxel a
// ppv-pixel square, the largest v in the top row.
void paintSlice(Image& image, int x0, int y0, const std::vector<std::uint8_t>& classes, int n,
                int ppv) {
    for (int v = 0; v < n; ++v)
        for (int u = 0; u < n; ++u) {
            const glm::vec4 colour =
                classColour(classes[static_cast<std::size_t>(v) * static_cast<std::size_t>(n) +
                                    static_cast<std::size_t>(u)]);
            const int px = x0 + u * ppv, py = y0 + (n - 1 - v) * ppv;
            for (int y = 0; y < ppv; ++y)
                for (int x = 0; x < ppv; ++x)
                    image.at(px + x, py + y) = colour;
        }
}

}  // namespace

VoxelSliceImages writeVoxelSliceImages(const std::filesystem::path& directory, int resolution,
                                       std::span<const std::uint64_t> common,
                                       std::span<const std::uint64_t> extra,
                                       std::span<const std::uint64_t> missed,
                                       const VoxelSliceImageOptions& options) {
    const int n = resolution;
    SVOGI_CHECK(n >= 1 && n <= kMaxResolution,
                "voxel slice images: grid resolution {} is outside [1, {}]", n, kMaxResolution);
    SVOGI_CHECK(options.axis >= 0 && options.axis <= 2,
                "voxel slice images: axis {} is not 0 (x), 1 (y) or 2 (z)", options.axis);
    SVOGI_CHECK(options.pixelsPerVoxel >= 0, "voxel slice images: pixelsPerVoxel {} is negative",
                options.pixelsPerVoxel);
    SVOGI_CHECK(options.maxSliceImages >= 0, "voxel slice images: maxSliceImages {} is negative",
                options.maxSliceImages);
    SVOGI_CHECK(options.overviewSlices >= 1,
                "voxel slice images: overviewSlices {} is not at least 1", options.overviewSlices);
    const int ppv = options.pixelsPerVoxel > 0 ? options.pixelsPerVoxel : std::max(1, 512 / n);
    SVOGI_CHECK(static_cast<std::int64_t>(ppv) * n <= kMaxSlicePixels,
                "voxel slice images: {} voxels of {} pixels make a slice wider than {} pixels", n,
                ppv, kMaxSlicePixels);
    const std::uint64_t voxels = static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(n) *
                                 static_cast<std::uint64_t>(n);
    checkSet(common, voxels, n, "common");
    checkSet(extra, voxels, n, "extra");
    checkSet(missed, voxels, n, "missed");

    // Per-slice selection: the slices with the most differences.
    std::vector<std::uint64_t> differences(static_cast<std::size_t>(n), 0);
    for (const auto set : {extra, missed})
        for (const std::uint64_t index : set)
            ++differences[static_cast<std::size_t>(
                slicePosition(coordOf(index, n), options.axis).slice)];
    std::vector<int> ranked;
    for (int s = 0; s < n; ++s)
        if (differences[static_cast<std::size_t>(s)] > 0)
            ranked.push_back(s);
    std::stable_sort(ranked.begin(), ranked.end(), [&](int a, int b) {
        return differences[static_cast<std::size_t>(a)] > differences[static_cast<std::size_t>(b)];
    });
    if (ranked.size() > static_cast<std::size_t>(options.maxSliceImages))
        ranked.resize(static_cast<std::size_t>(options.maxSliceImages));
    std::vector<int> sliceIndices = ranked;
    std::sort(sliceIndices.begin(), sliceIndices.end());

    const int overviewCount = std::min(options.overviewSlices, n);
    std::vector<int> overviewIndices(static_cast<std::size_t>(overviewCount));
    for (int s = 0; s < overviewCount; ++s)
        overviewIndices[static_cast<std::size_t>(s)] =
            static_cast<int>((static_cast<std::int64_t>(2 * s + 1) * n) /
                             (2 * static_cast<std::int64_t>(overviewCount)));

    // One class grid per slice that some image shows, filled in one pass over the sets.
    std::vector<int> slotOfSlice(static_cast<std::size_t>(n), -1);
    int slots = 0;
    for (const auto* indices : {&sliceIndices, &overviewIndices})
        for (const int s : *indices)
            if (slotOfSlice[static_cast<std::size_t>(s)] < 0)
                slotOfSlice[static_cast<std::size_t>(s)] = slots++;
    const std::size_t sliceCells = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
    std::vector<std::vector<std::uint8_t>> grids(static_cast<std::size_t>(slots),
                                                 std::vector<std::uint8_t>(sliceCells, kEmpty));
    // Later sets paint over earlier ones, so a voxel listed twice shows as a difference.
    const std::pair<std::span<const std::uint64_t>, std::uint8_t> sets[] = {
        {common, kCommon}, {extra, kExtra}, {missed, kMissed}};
    for (const auto& [set, voxelClass] : sets)
        for (const std::uint64_t index : set) {
            const SlicePosition p = slicePosition(coordOf(index, n), options.axis);
            const int slot = slotOfSlice[static_cast<std::size_t>(p.slice)];
            if (slot >= 0)
                grids[static_cast<std::size_t>(slot)]
                     [static_cast<std::size_t>(p.v) * static_cast<std::size_t>(n) +
                      static_cast<std::size_t>(p.u)] = voxelClass;
        }

    std::error_code error;
    std::filesystem::create_directories(directory, error);
    SVOGI_CHECK(!error && std::filesystem::is_directory(directory),
                "voxel slice images: cannot create the folder {}: {}", directory.string(),
                error ? error.message() : "it is not a folder");

    VoxelSliceImages written;
    const int tile = n * ppv;
    const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(overviewCount))));
    const int rows = (overviewCount + columns - 1) / columns;
    Image overview(columns * tile + (columns - 1) * kGapPixels,
                   rows * tile + (rows - 1) * kGapPixels, linearColour(40, 40, 40));
    for (int s = 0; s < overviewCount; ++s) {
        const int slice = overviewIndices[static_cast<std::size_t>(s)];
        paintSlice(
            overview, (s % columns) * (tile + kGapPixels), (s / columns) * (tile + kGapPixels),
            grids[static_cast<std::size_t>(slotOfSlice[static_cast<std::size_t>(slice)])], n, ppv);
    }
    written.overview = directory / "overview.png";
    writeImage(written.overview, overview);

    for (const int slice : sliceIndices) {
        Image image(tile, tile, linearColour(0, 0, 0));
        paintSlice(image, 0, 0,
                   grids[static_cast<std::size_t>(slotOfSlice[static_cast<std::size_t>(slice)])], n,
                   ppv);
        const std::filesystem::path path =
            directory / fmt::format("slice_{}_{:04d}.png", options.axis, slice);
        writeImage(path, image);
        written.slices.push_back(path);
        written.sliceIndices.push_back(slice);
    }
    return written;
}

}  // namespace svogi
