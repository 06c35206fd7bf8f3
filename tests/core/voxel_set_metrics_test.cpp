// core/compare/voxel_set_metrics.hpp: counts, differences and overlap scores on small sets.
#include "core/compare/voxel_set_metrics.hpp"

#include <gtest/gtest.h>

namespace svogi {
namespace {

TEST(VoxelSetMetrics, CountsDifferencesAndScores) {
    const VoxelSetMetrics m = compareVoxelSets({4, 1, 3, 2, 3}, {5, 3, 4});
    EXPECT_EQ(m.testCount, 4u);
    EXPECT_EQ(m.referenceCount, 3u);
    EXPECT_EQ(m.common, 2u);
    EXPECT_EQ(m.extra, (std::vector<std::uint64_t>{1, 2}));
    EXPECT_EQ(m.missed, (std::vector<std::uint64_t>{5}));
    EXPECT_DOUBLE_EQ(m.precision, 0.5);
    EXPECT_DOUBLE_EQ(m.recall, 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(m.iou, 2.0 / 5.0);
    EXPECT_DOUBLE_EQ(m.dice, 4.0 / 7.0);
    EXPECT_NE(m.summary().find("extra 2, missed 1"), std::string::npos) << m.summary();
}

TEST(VoxelSetMetrics, EmptySetsScoreOne) {
    const VoxelSetMetrics m = compareVoxelSets({}, {});
    EXPECT_EQ(m.iou, 1.0);
    EXPECT_EQ(m.dice, 1.0);
    const VoxelSetMetrics none = compareVoxelSets({}, {1});
    EXPECT_EQ(none.recall, 0.0);
    EXPECT_EQ(none.precision, 1.0);
    EXPECT_EQ(none.iou, 0.0);
}

}  // namespace
}  // namespace svogi
