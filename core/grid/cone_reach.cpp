#include "core/grid/cone_reach.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace svogi {

namespace {

constexpr int kEveryLevel = 1 << 20;
constexpr double kLevelMargin = 1e-3;

int levelOfFootprint(double footprint, double voxelSize) {
    if (!(footprint < INFINITY) || !(voxelSize > 0.0))
        return kEveryLevel;
    if (footprint <= voxelSize)
        return 0;
    const double level = std::ceil(std::log2(footprint / voxelSize) + kLevelMargin);
    return static_cast<int>(std::clamp(level, 0.0, static_cast<double>(kEveryLevel)));
}

}  // namespace

int coarsestConeLevel(double apertureRadians, double maxDistance, double voxelSize) {
    if (!(apertureRadians < std::numbers::pi))
        return kEveryLevel;
    return levelOfFootprint(2.0 * maxDistance * std::tan(0.5 * apertureRadians), voxelSize);
}

int coarsestShadowConeLevel(double maxDistance, double voxelSize) {
    return levelOfFootprint(maxDistance, voxelSize);
}

}  // namespace svogi
