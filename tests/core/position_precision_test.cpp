#include "core/scene/position_precision.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace svogi {
namespace {

TEST(PositionPrecision, FloatSpacingIsTheGapToTheNextFloat) {
    for (const double x : {1.0, 1.5, 3.0, 1000.0, 1e4, 1e6, 1e-4, -7.25}) {
        const float f = static_cast<float>(std::abs(x));
        // Exact for values that are floats; the spacing of the binade holds for the others.
        const float next = std::nextafter(f, std::numeric_limits<float>::infinity());
        EXPECT_EQ(floatSpacingAt(x), static_cast<double>(next) - static_cast<double>(f)) << x;
    }
    EXPECT_EQ(floatSpacingAt(1e6), 0.0625);
    EXPECT_EQ(floatSpacingAt(0.0), std::ldexp(1.0, -149));
}

Bounds3f cubeAt(double offset, double halfSize) {
    Bounds3f b;
    b.expand(glm::vec3(static_cast<float>(offset - halfSize)));
    b.expand(glm::vec3(static_cast<float>(offset + halfSize)));
    return b;
}

TEST(PositionPrecision, RefusesPositionsFartherApartThanASixteenthOfTheFinestLength) {
    const ResolvedLength voxel{0.03, "a voxel at 64^3"};
    EXPECT_NO_THROW(checkPositionPrecision(cubeAt(0.0, 1.0), voxel));
    EXPECT_NO_THROW(checkPositionPrecision(cubeAt(1000.0, 1.0), voxel));  // 6.1e-5 m apart
    try {
        checkPositionPrecision(cubeAt(1e6, 1.0), voxel);
        FAIL() << "1e6 m from the origin was accepted";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("0.0625 m apart"), std::string::npos) << what;
        EXPECT_NE(what.find("a voxel at 64^3"), std::string::npos) << what;
        // 0.03 / 16 = 0.001875 lies in [2^-10, 2^-9): spacing <= 2^-10 below 2^14 m.
        EXPECT_NE(what.find("within 1.64e+04 m"), std::string::npos) << what;
    }
}

TEST(PositionPrecision, TheStatedLimitIsTheFarthestDistanceThatPasses) {
    const ResolvedLength texel{0.00284, "a shadow-map texel at 1024^2"};
    // allowed = 1.775e-4 lies in [2^-13, 2^-12): spacing <= 2^-13 below 2^11 m.
    EXPECT_NO_THROW(checkPositionPrecision(cubeAt(2047.0, 0.5), texel));
    EXPECT_THROW(checkPositionPrecision(cubeAt(2049.0, 0.5), texel), Error);
}

TEST(FloatRange, RefusesCoordinatesTooLargeAndScenesTooSmall) {
    // Within the limits, at both ends, and a scene far out but small (the precision check's).
    EXPECT_EQ(whyOutsideFloatRange(cubeAt(0.0, 1.0)), std::nullopt);
    EXPECT_EQ(whyOutsideFloatRange(cubeAt(0.0, 0.99e9)), std::nullopt);
    EXPECT_EQ(whyOutsideFloatRange(cubeAt(0.0, 0.51e-10)), std::nullopt);
    EXPECT_EQ(whyOutsideFloatRange(cubeAt(0.9e9, 1.0)), std::nullopt);
    // No geometry, or one point: other errors name those.
    EXPECT_EQ(whyOutsideFloatRange(Bounds3f{}), std::nullopt);
    EXPECT_EQ(whyOutsideFloatRange(cubeAt(1.0, 0.0)), std::nullopt);

    const auto huge = whyOutsideFloatRange(cubeAt(0.0, 1e30));
    ASSERT_TRUE(huge.has_value());
    EXPECT_NE(huge->find("1e+30 m from the origin"), std::string::npos) << *huge;
    EXPECT_NE(huge->find("2e+30 x 2e+30 x 2e+30 m"), std::string::npos) << *huge;
    EXPECT_NE(huge->find("1e+09 m"), std::string::npos) << *huge;
    // Far out, whatever its size.
    EXPECT_TRUE(whyOutsideFloatRange(cubeAt(2e9, 1.0)).has_value());

    const auto tiny = whyOutsideFloatRange(cubeAt(0.0, 0.5e-12));
    ASSERT_TRUE(tiny.has_value());
    EXPECT_NE(tiny->find("only 1e-12 m across"), std::string::npos) << *tiny;
    EXPECT_NE(tiny->find("1e-10 m"), std::string::npos) << *tiny;
}

}  // namespace
}  // namespace svogi
