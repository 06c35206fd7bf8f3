#pragma once
// Pictures of a voxel set against a reference: axis-aligned slices with the voxels both have,
// the extra ones (test only) and the missed ones (reference only) in distinct colours, for a
// person to look at where a voxelizer goes wrong (svogi validate --images DIR).
//
// Colours (sRGB PNG): background black; common voxels light grey (200, 200, 200); extra
// voxels red (230, 40, 40); missed voxels blue (50, 110, 255). Each voxel is a square of
// pixelsPerVoxel pixels; image row 0 is the slice's largest second coordinate (j = N - 1 at the
// top for a z slice, so the picture is not upside down).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace svogi {

struct VoxelSliceImageOptions {
    /// Slice normal: 0 = x (images over (j, k)), 1 = y (over (k, i)), 2 = z (over (i, j)).
    int axis = 2;
    /// Square side of one voxel in pixels; 0 = max(1, 512 / N).
    int pixelsPerVoxel = 0;
    /// At most this many per-slice images: the slices with the most extra + missed voxels
    /// (ties: lower slice index first); slices without any difference get no image of their own.
    int maxSliceImages = 16;
    /// The overview shows this many slices, evenly spaced (all of them when N is smaller),
    /// in a near-square montage with a 2-pixel dark grey (40, 40, 40) gap between slices.
    /// With c = min(overviewSlices, N) slices, tile s (0-based) shows slice
    /// floor((2 s + 1) N / (2 c)); the montage has ceil(sqrt(c)) columns and as many rows as
    /// needed, filled row by row from the top left; each tile is N * pixelsPerVoxel pixels
    /// square, so the image is columns * tile + (columns - 1) * 2 pixels wide (rows likewise);
    /// unused cells are dark grey like the gaps. Must be >= 1.
    int overviewSlices = 64;
};

/// What writeVoxelSliceImages wrote.
struct VoxelSliceImages {
    std::filesystem::path overview;  ///< DIR/overview.png
    /// DIR/slice_<axis as 0, 1 or 2>_<index, 4 digits>.png, in ascending slice index
    std::vector<std::filesystem::path> slices;
    std::vector<int> sliceIndices;  ///< the slice index of each file in `slices`
};

/// Writes the overview and the per-slice images of the sets (sorted linear indices, as in
/// core/compare/voxel_set_analysis.hpp; the order is not relied on here) into `directory` (created
/// if missing). A voxel listed in more than one set shows the colour of the last of common, extra,
/// missed. Throws svogi::Error naming the folder or file when it cannot be created or written,
/// and for N outside [1, 1024], an index outside the grid, an axis other than 0..2, negative
/// pixelsPerVoxel or maxSliceImages, overviewSlices < 1, or a slice wider than 8192 pixels.
VoxelSliceImages writeVoxelSliceImages(const std::filesystem::path& directory, int resolution,
                                       std::span<const std::uint64_t> common,
                                       std::span<const std::uint64_t> extra,
                                       std::span<const std::uint64_t> missed,
                                       const VoxelSliceImageOptions& options = {});

}  // namespace svogi
