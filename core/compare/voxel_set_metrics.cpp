#include "core/compare/voxel_set_metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

namespace svogi {

namespace {

void sortUnique(std::vector<std::uint64_t>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

double ratio(std::uint64_t a, std::uint64_t b) {
    return b == 0 ? 1.0 : static_cast<double>(a) / static_cast<double>(b);
}

}  // namespace

std::string VoxelSetMetrics::summary() const {
    return fmt::format(
        "test {}, reference {}, extra {}, missed {}, precision {:.4f}, recall {:.4f}, IoU {:.4f}, "
        "Dice {:.4f}",
        testCount, referenceCount, extra.size(), missed.size(), precision, recall, iou, dice);
}

VoxelSetMetrics compareVoxelSets(std::vector<std::uint64_t> test,
                                 std::vector<std::uint64_t> reference) {
    sortUnique(test);
    sortUnique(reference);
    VoxelSetMetrics m;
    m.testCount = test.size();
    m.referenceCount = reference.size();
    std::set_difference(test.begin(), test.end(), reference.begin(), reference.end(),
                        std::back_inserter(m.extra));
    std::set_difference(reference.begin(), reference.end(), test.begin(), test.end(),
                        std::back_inserter(m.missed));
    m.common = m.testCount - m.extra.size();
    m.precision = ratio(m.common, m.testCount);
    m.recall = ratio(m.common, m.referenceCount);
    m.iou = ratio(m.common, m.testCount + m.referenceCount - m.common);
    m.dice = ratio(2 * m.common, m.testCount + m.referenceCount);
    return m;
}

std::vector<std::uint64_t> sortedLinearIndices(const VoxelGridMap& grid,
                                               std::span<const glm::ivec3> voxels) {
    std::vector<std::uint64_t> out;
    out.reserve(voxels.size());
    for (const glm::ivec3& v : voxels)
        out.push_back(grid.linearIndex(v));
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace svogi
