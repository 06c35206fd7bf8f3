// core/compare/voxel_slice_images.hpp: on a 16^3 grid with known common, extra and missed voxels,
// the files, the per-slice selection, the 8-bit colours where each voxel must land (read back from
// the PNG), the overview's layout and size, and the error for a folder that cannot be made.
#include "core/compare/voxel_slice_images.hpp"

#include "core/error.hpp"
#include "core/io/image.hpp"
#include "loader_test_support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>

namespace svogi {
namespace {

namespace fs = std::filesystem;
using Rgb = std::array<int, 3>;

constexpr int kN = 16;
const Rgb kBlack{0, 0, 0}, kCommon{200, 200, 200}, kExtra{230, 40, 40}, kMissed{50, 110, 255},
    kGap{40, 40, 40};

std::uint64_t at(int i, int j, int k) {
    return static_cast<std::uint64_t>(i + kN * (j + kN * k));
}

Rgb pixel(const Image& image, int x, int y) {
    const glm::vec4 p = image.at(x, y);
    return {static_cast<int>(std::lround(linearToSrgb(p.r) * 255.0f)),
            static_cast<int>(std::lround(linearToSrgb(p.g) * 255.0f)),
            static_cast<int>(std::lround(linearToSrgb(p.b) * 255.0f))};
}

// Slice 3: two common voxels and one extra; slice 7: two extra and one missed; slice 10: one
// missed. Sorted linear indices, as the contract asks.
const std::vector<std::uint64_t> kCommonSet{at(1, 2, 3), at(5, 5, 3)};
const std::vector<std::uint64_t> kExtraSet{at(0, 15, 3), at(4, 4, 7), at(5, 4, 7)};
const std::vector<std::uint64_t> kMissedSet{at(6, 6, 7), at(2, 3, 10)};

TEST(VoxelSliceImages, PicksTheWorstSlicesAndColoursEachVoxel) {
    const test::TempDir dir;
    VoxelSliceImageOptions options;
    options.pixelsPerVoxel = 2;
    options.maxSliceImages = 2;
    options.overviewSlices = 4;
    const VoxelSliceImages written = writeVoxelSliceImages(dir.path() / "images", kN, kCommonSet,
                                                           kExtraSet, kMissedSet, options);

    // Slice 7 has three differences; 3 and 10 tie at one, so the lower index wins.
    EXPECT_EQ(written.sliceIndices, (std::vector<int>{3, 7}));
    ASSERT_EQ(written.slices.size(), 2u);
    EXPECT_EQ(written.slices[0], dir.path() / "images" / "slice_2_0003.png");
    EXPECT_EQ(written.slices[1], dir.path() / "images" / "slice_2_0007.png");
    EXPECT_TRUE(fs::exists(written.slices[0]));
    EXPECT_TRUE(fs::exists(written.slices[1]));
    EXPECT_FALSE(fs::exists(dir.path() / "images" / "slice_2_0010.png"));
    EXPECT_EQ(written.overview, dir.path() / "images" / "overview.png");

    // Voxel (i, j) of a z slice covers x in [2i, 2i + 2), y in [2 (15 - j), 2 (15 - j) + 2).
    const Image slice3 = readImage(written.slices[0]);
    ASSERT_EQ(slice3.width(), 32);
    ASSERT_EQ(slice3.height(), 32);
    EXPECT_EQ(pixel(slice3, 0, 0), kExtra);  // (0, 15): top left
    EXPECT_EQ(pixel(slice3, 1, 1), kExtra);
    EXPECT_EQ(pixel(slice3, 2, 26), kCommon);  // (1, 2)
    EXPECT_EQ(pixel(slice3, 3, 27), kCommon);
    EXPECT_EQ(pixel(slice3, 10, 20), kCommon);  // (5, 5)
    EXPECT_EQ(pixel(slice3, 4, 26), kBlack);
    EXPECT_EQ(pixel(slice3, 2, 4), kBlack);  // (1, 13): j mirrored would put (1, 2) here
    EXPECT_EQ(slice3.at(0, 31).a, 1.0f);     // opaque background

    const Image slice7 = readImage(written.slices[1]);
    EXPECT_EQ(pixel(slice7, 8, 22), kExtra);    // (4, 4)
    EXPECT_EQ(pixel(slice7, 11, 23), kExtra);   // (5, 4)
    EXPECT_EQ(pixel(slice7, 12, 18), kMissed);  // (6, 6)
    EXPECT_EQ(pixel(slice7, 12, 22), kBlack);   // (6, 4)

    // Overview: 4 of 16 slices evenly spaced (2, 6, 10, 14), 2 x 2 tiles of 32 pixels and a
    // 2-pixel gap. Slice 10 is the third tile (bottom left).
    const Image overview = readImage(written.overview);
    ASSERT_EQ(overview.width(), 66);
    ASSERT_EQ(overview.height(), 66);
    EXPECT_EQ(pixel(overview, 32, 5), kGap);
    EXPECT_EQ(pixel(overview, 33, 40), kGap);
    EXPECT_EQ(pixel(overview, 5, 32), kGap);
    EXPECT_EQ(pixel(overview, 4, 34 + 24), kMissed);  // (2, 3) of slice 10
    EXPECT_EQ(pixel(overview, 5, 34 + 25), kMissed);
    EXPECT_EQ(pixel(overview, 4, 34 + 22), kBlack);
    for (int y = 0; y < 66; ++y)
        for (int x = 0; x < 66; ++x)
            if (x < 4 || x > 5 || y < 58 || y > 59) {
                ASSERT_NE(pixel(overview, x, y), kMissed) << x << ", " << y;
            }
}

TEST(VoxelSliceImages, OtherAxesKeepTheirOwnCoordinates) {
    const test::TempDir dir;
    const std::vector<std::uint64_t> extra{at(1, 2, 3)};
    VoxelSliceImageOptions options;
    options.pixelsPerVoxel = 1;
    options.overviewSlices = 1;
    // x slices are over (j, k): slice 1, column j = 2, row 15 - k = 12.
    options.axis = 0;
    VoxelSliceImages written = writeVoxelSliceImages(dir.path(), kN, {}, extra, {}, options);
    ASSERT_EQ(written.sliceIndices, std::vector<int>{1});
    EXPECT_EQ(written.slices[0].filename(), "slice_0_0001.png");
    Image image = readImage(written.slices[0]);
    EXPECT_EQ(pixel(image, 2, 12), kExtra);
    EXPECT_EQ(pixel(image, 3, 14), kBlack);
    // y slices are over (k, i): slice 2, column k = 3, row 15 - i = 14.
    options.axis = 1;
    written = writeVoxelSliceImages(dir.path(), kN, {}, extra, {}, options);
    ASSERT_EQ(written.sliceIndices, std::vector<int>{2});
    image = readImage(written.slices[0]);
    EXPECT_EQ(pixel(image, 3, 14), kExtra);
    EXPECT_EQ(pixel(image, 2, 12), kBlack);
    // One overview slice: the middle one, 8; a 16 x 16 image without gaps.
    const Image overview = readImage(written.overview);
    EXPECT_EQ(overview.width(), 16);
    EXPECT_EQ(overview.height(), 16);
}

TEST(VoxelSliceImages, DefaultSizes) {
    const test::TempDir dir;
    const VoxelSliceImages written =
        writeVoxelSliceImages(dir.path(), kN, kCommonSet, kExtraSet, kMissedSet);
    // 512 / 16 = 32 pixels a voxel; all 16 slices in a 4 x 4 montage with 2-pixel gaps.
    EXPECT_EQ(written.sliceIndices, (std::vector<int>{3, 7, 10}));
    const Image slice = readImage(written.slices[0]);
    EXPECT_EQ(slice.width(), 512);
    EXPECT_EQ(slice.height(), 512);
    const Image overview = readImage(written.overview);
    EXPECT_EQ(overview.width(), 4 * 512 + 3 * 2);
    EXPECT_EQ(overview.height(), 4 * 512 + 3 * 2);
    // Slice 3 is the fourth tile (top right); its voxel (0, 15) is extra.
    EXPECT_EQ(pixel(overview, 3 * 514, 0), kExtra);
    EXPECT_EQ(pixel(overview, 3 * 514 - 1, 0), kGap);
}

TEST(VoxelSliceImages, NoDifferencesNoSliceImages) {
    const test::TempDir dir;
    VoxelSliceImageOptions options;
    options.pixelsPerVoxel = 1;
    const VoxelSliceImages written =
        writeVoxelSliceImages(dir.path(), kN, kCommonSet, {}, {}, options);
    EXPECT_TRUE(written.slices.empty());
    EXPECT_TRUE(fs::exists(written.overview));
}

TEST(VoxelSliceImages, BadInputsAreErrors) {
    const test::TempDir dir;
    const fs::path file = dir.write("not_a_folder", "x");
    EXPECT_THROW(writeVoxelSliceImages(file / "images", kN, kCommonSet, {}, {}), Error);
    EXPECT_THROW(writeVoxelSliceImages(file, kN, kCommonSet, {}, {}), Error);
    try {
        writeVoxelSliceImages(file / "images", kN, kCommonSet, {}, {});
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not_a_folder"), std::string::npos) << e.what();
    }
    EXPECT_THROW(writeVoxelSliceImages(dir.path(), kN, {{kN * kN * kN}}, {}, {}), Error);
    VoxelSliceImageOptions options;
    options.axis = 3;
    EXPECT_THROW(writeVoxelSliceImages(dir.path(), kN, {}, {}, {}, options), Error);
    options = {};
    options.pixelsPerVoxel = -1;
    EXPECT_THROW(writeVoxelSliceImages(dir.path(), kN, {}, {}, {}, options), Error);
    EXPECT_THROW(writeVoxelSliceImages(dir.path(), 0, {}, {}, {}), Error);
}

}  // namespace
}  // namespace svogi
