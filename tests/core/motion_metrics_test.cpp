// The motion metric (core/compare/motion_metrics.hpp) against values worked by hand: a linear ramp
// has path ratio 1, a zigzag the ratio of its steps to its net change, the 99th percentile follows
// numpy's default rule, masked pixels count for nothing, a sequence without change says so
// without a NaN; and the static-geometry mask drops what the dynamic triangles cover.
#include "core/compare/motion_metrics.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace svogi;

namespace {

// Frames of a width x 1 grey image: values[f][x] is pixel x of frame f (luminance = value).
std::vector<Image> greyFrames(const std::vector<std::vector<float>>& values) {
    std::vector<Image> frames;
    for (const std::vector<float>& row : values) {
        Image image(static_cast<int>(row.size()), 1);
        for (std::size_t x = 0; x < row.size(); ++x)
            image.at(static_cast<int>(x), 0) = glm::vec4(row[x], row[x], row[x], 1.0f);
        frames.push_back(image);
    }
    return frames;
}

double meanOf(const std::vector<std::vector<float>>& values) {
    double sum = 0.0;
    std::size_t n = 0;
    for (const auto& row : values)
        for (const float v : row) {
            sum += v;
            ++n;
        }
    return sum / static_cast<double>(n);
}

}  // namespace

TEST(MotionMetrics, LuminanceIsRec709) {
    EXPECT_NEAR(motionLuminance({1.0f, 0.0f, 0.0f, 1.0f}), 0.2126, 1e-12);
    EXPECT_NEAR(motionLuminance({0.0f, 1.0f, 0.0f, 0.0f}), 0.7152, 1e-12);
    EXPECT_NEAR(motionLuminance({0.0f, 0.0f, 2.0f, 1.0f}), 0.1444, 1e-12);
}

TEST(MotionMetrics, ALinearRampHasPathRatioOne) {
    // Pixel 0 ramps 1 -> 5 in four equal steps, pixel 1 ramps down 3 -> 1: both monotonic.
    const std::vector<std::vector<float>> values = {
        {1.0f, 3.0f}, {2.0f, 2.5f}, {3.0f, 2.0f}, {4.0f, 1.5f}, {5.0f, 1.0f}};
    const std::vector<std::uint8_t> mask = {1, 1};
    const MotionMetrics m = measureMotion(greyFrames(values), mask);
    EXPECT_EQ(m.frames, 5);
    EXPECT_EQ(m.pixels, 2u);
    EXPECT_EQ(m.staticPixels, 2u);
    EXPECT_EQ(m.changingPixels, 2u);
    ASSERT_TRUE(m.pathRatio.has_value()) << m.note;
    EXPECT_NEAR(*m.pathRatio, 1.0, 1e-12);
    EXPECT_NEAR(m.pathSum, 4.0 + 2.0, 1e-9);
    EXPECT_NEAR(m.endToEndSum, 4.0 + 2.0, 1e-9);
    const double mean = meanOf(values);
    EXPECT_NEAR(m.imageMean, mean, 1e-9);
    EXPECT_NEAR(m.maxStep, 1.0 / mean, 1e-9);
    EXPECT_TRUE(m.note.empty()) << m.note;
}

TEST(MotionMetrics, AZigzagGivesTheRatioOfItsStepsToItsNetChange) {
    // 1 -> 3 -> 2 -> 4: steps 2 + 1 + 2 = 5 for a net change of 3.
    const MotionMetrics zigzag =
        measureMotion(greyFrames({{1.0f}, {3.0f}, {2.0f}, {4.0f}}), std::vector<std::uint8_t>{1});
    ASSERT_TRUE(zigzag.pathRatio.has_value());
    EXPECT_NEAR(*zigzag.pathRatio, 5.0 / 3.0, 1e-12);
    // Beside a monotonic pixel (1 -> 2 -> 3 -> 4: 3 for 3) the sums add, not the ratios:
    // (5 + 3) / (3 + 3).
    const MotionMetrics both =
        measureMotion(greyFrames({{1.0f, 1.0f}, {3.0f, 2.0f}, {2.0f, 3.0f}, {4.0f, 4.0f}}),
                      std::vector<std::uint8_t>{1, 1});
    ASSERT_TRUE(both.pathRatio.has_value());
    EXPECT_NEAR(*both.pathRatio, 8.0 / 6.0, 1e-12);
    EXPECT_GE(*both.pathRatio, 1.0);
}

TEST(MotionMetrics, P99AndMaxStepOfAConstructedSequence) {
    // One step; pixel i (1..101) changes by 0.01 i, pixel 0 not at all (not counted). The 101
    // counted changes are 0.01 .. 1.01; type 7 puts the 99th percentile at h = 0.99 * 100 = 99,
    // the 100th smallest: 1.00. The largest is 1.01.
    std::vector<float> before(102, 1.0f), after(102, 1.0f);
    for (int i = 1; i <= 101; ++i)
        after[static_cast<std::size_t>(i)] = 1.0f + 0.01f * static_cast<float>(i);
    const std::vector<std::vector<float>> values = {before, after};
    const MotionMetrics m = measureMotion(greyFrames(values), std::vector<std::uint8_t>(102, 1));
    EXPECT_EQ(m.staticPixels, 102u);
    EXPECT_EQ(m.changingPixels, 101u);
    const double mean = meanOf(values);
    EXPECT_NEAR(m.p99Step, 1.00 / mean, 1e-6);
    EXPECT_NEAR(m.maxStep, 1.01 / mean, 1e-6);
    ASSERT_TRUE(m.pathRatio.has_value());
    EXPECT_NEAR(*m.pathRatio, 1.0, 1e-12);  // one step is its own end-to-end change

    // Two steps, three pixels: changes {0.5, 0.5}, {1, 3}, {0, 2} (the last goes 1 -> 1 -> 3).
    // Sorted: 0, 0.5, 0.5, 1, 2, 3; h = 0.99 * 5 = 4.95 -> 2 + 0.95 (3 - 2) = 2.95.
    const std::vector<std::vector<float>> three = {
        {1.0f, 1.0f, 1.0f}, {1.5f, 2.0f, 1.0f}, {2.0f, 5.0f, 3.0f}};
    const MotionMetrics t = measureMotion(greyFrames(three), std::vector<std::uint8_t>(3, 1));
    const double mean3 = meanOf(three);
    EXPECT_NEAR(t.p99Step, 2.95 / mean3, 1e-6);
    EXPECT_NEAR(t.maxStep, 3.0 / mean3, 1e-6);
}

TEST(MotionMetrics, MaskedPixelsAreIgnored) {
    // Pixel 1 flickers wildly but is masked: the ratio is pixel 0's ramp alone.
    const std::vector<std::vector<float>> values = {
        {1.0f, 0.0f}, {2.0f, 50.0f}, {3.0f, 0.0f}, {4.0f, 50.0f}};
    const MotionMetrics m = measureMotion(greyFrames(values), std::vector<std::uint8_t>{1, 0});
    EXPECT_EQ(m.staticPixels, 1u);
    EXPECT_EQ(m.changingPixels, 1u);
    ASSERT_TRUE(m.pathRatio.has_value());
    EXPECT_NEAR(*m.pathRatio, 1.0, 1e-12);
    EXPECT_NEAR(m.pathSum, 3.0, 1e-9);
    // The image mean is every pixel's (the masked one gives the scale too).
    EXPECT_NEAR(m.imageMean, meanOf(values), 1e-9);
    EXPECT_NEAR(m.maxStep, 1.0 / meanOf(values), 1e-9);
    // Unmasked, the flicker dominates: (3 + 150) / (3 + 50).
    const MotionMetrics unmasked =
        measureMotion(greyFrames(values), std::vector<std::uint8_t>{1, 1});
    ASSERT_TRUE(unmasked.pathRatio.has_value());
    EXPECT_NEAR(*unmasked.pathRatio, 153.0 / 53.0, 1e-9);
}

TEST(MotionMetrics, ChangesBelowTheThresholdDoNotCount) {
    // Pixel 1 moves by 1e-5 of the mean, below the default 1e-3: it is not counted.
    const std::vector<std::vector<float>> values = {{1.0f, 1.0f}, {2.0f, 1.00001f}};
    const MotionMetrics m = measureMotion(greyFrames(values), std::vector<std::uint8_t>{1, 1});
    EXPECT_EQ(m.changingPixels, 1u);
    MotionMetricsOptions all;
    all.changeThreshold = 0.0;
    EXPECT_EQ(
        measureMotion(greyFrames(values), std::vector<std::uint8_t>{1, 1}, all).changingPixels, 2u);
}

TEST(MotionMetrics, NoChangeIsReportedWithoutANaN) {
    const std::vector<std::vector<float>> still = {{1.0f, 2.0f}, {1.0f, 2.0f}, {1.0f, 2.0f}};
    const MotionMetrics m = measureMotion(greyFrames(still), std::vector<std::uint8_t>{1, 1});
    EXPECT_EQ(m.changingPixels, 0u);
    EXPECT_FALSE(m.pathRatio.has_value());
    EXPECT_EQ(m.p99Step, 0.0);
    EXPECT_EQ(m.maxStep, 0.0);
    EXPECT_NE(m.note.find("no static pixel changes"), std::string::npos) << m.note;

    // Up and back: the light changes, the net change is 0, so there is no ratio to give.
    const MotionMetrics back =
        measureMotion(greyFrames({{1.0f}, {2.0f}, {1.0f}}), std::vector<std::uint8_t>{1});
    EXPECT_EQ(back.changingPixels, 1u);
    EXPECT_FALSE(back.pathRatio.has_value());
    EXPECT_NE(back.note.find("no end-to-end change"), std::string::npos) << back.note;
    EXPECT_TRUE(std::isfinite(back.p99Step) && std::isfinite(back.maxStep));

    // Black frames: no scale.
    const MotionMetrics black =
        measureMotion(greyFrames({{0.0f}, {0.0f}}), std::vector<std::uint8_t>{1});
    EXPECT_FALSE(black.pathRatio.has_value());
    EXPECT_EQ(black.p99Step, 0.0);
    EXPECT_NE(black.note.find("black"), std::string::npos) << black.note;

    // Every pixel masked.
    const MotionMetrics none =
        measureMotion(greyFrames({{1.0f}, {2.0f}}), std::vector<std::uint8_t>{0});
    EXPECT_EQ(none.staticPixels, 0u);
    EXPECT_FALSE(none.pathRatio.has_value());
}

TEST(MotionMetrics, BadInputsAreErrors) {
    const std::vector<std::uint8_t> one = {1};
    EXPECT_THROW(measureMotion(greyFrames({{1.0f}}), one), Error);
    EXPECT_THROW(measureMotion(greyFrames({{1.0f}, {1.0f, 2.0f}}), one), Error);
    EXPECT_THROW(measureMotion(greyFrames({{1.0f}, {2.0f}}), std::vector<std::uint8_t>{1, 1}),
                 Error);
    EXPECT_THROW(
        measureMotion(greyFrames({{1.0f}, {std::numeric_limits<float>::quiet_NaN()}}), one), Error);
}

TEST(MotionMetrics, PointTriangleDistance) {
    const glm::dvec3 a(0.0, 0.0, 0.0), b(1.0, 0.0, 0.0), c(0.0, 1.0, 0.0);
    EXPECT_NEAR(pointTriangleDistance({0.25, 0.25, 0.5}, a, b, c), 0.5, 1e-12);           // above
    EXPECT_NEAR(pointTriangleDistance({0.25, 0.25, -2.0}, a, b, c), 2.0, 1e-12);          // below
    EXPECT_NEAR(pointTriangleDistance({0.5, -1.0, 0.0}, a, b, c), 1.0, 1e-12);            // edge ab
    EXPECT_NEAR(pointTriangleDistance({1.0, 1.0, 0.0}, a, b, c), std::sqrt(0.5), 1e-12);  // bc
    EXPECT_NEAR(pointTriangleDistance({-3.0, -4.0, 0.0}, a, b, c), 5.0, 1e-12);  // vertex a
    // Degenerate (three points on a line): the distance to the segment.
    EXPECT_NEAR(pointTriangleDistance({0.5, 2.0, 0.0}, a, b, {2.0, 0.0, 0.0}), 2.0, 1e-12);
}

TEST(MotionMetrics, StaticMaskDropsWhatTheDynamicTrianglesCoverInAnyFrame) {
    // A triangle in the plane z = 0 slides along x within its own plane; five pixels:
    //  0 a static point far away;
    //  1 the same point in both frames, on the triangle in frame 1 only (it moved there);
    //  2 the same point in both frames, on the triangle in both (a face moving in its plane);
    //  3 a point whose position changes (something else came into view);
    //  4 no surface in frame 0.
    const std::vector<glm::vec3> at0 = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const std::vector<glm::vec3> at1 = {{0.5f, 0, 0}, {1.5f, 0, 0}, {0.5f, 1, 0}};
    MotionFrameGeometry f0, f1;
    f0.dynamicTriangles = at0;
    f1.dynamicTriangles = at1;
    f0.positions = {
        {5, 5, 5, 1}, {1.2f, 0.1f, 0, 1}, {0.6f, 0.1f, 0, 1}, {3, 3, 3, 1}, {0, 0, 0, 0}};
    f1.positions = {
        {5, 5, 5, 1}, {1.2f, 0.1f, 0, 1}, {0.6f, 0.1f, 0, 1}, {3, 3, 2, 1}, {4, 4, 4, 1}};
    const std::vector<MotionFrameGeometry> frames = {f0, f1};
    const std::vector<std::uint8_t> mask = staticGeometryMask(frames, 1e-4);
    EXPECT_EQ(mask, (std::vector<std::uint8_t>{1, 0, 0, 0, 0}));
    // Only the first frame: pixel 1 is static there, pixel 2 is on the triangle.
    const std::vector<MotionFrameGeometry> first = {f0};
    EXPECT_EQ(staticGeometryMask(first, 1e-4), (std::vector<std::uint8_t>{1, 1, 0, 1, 0}));
    // A point just beside the triangle counts unless the tolerance reaches it.
    MotionFrameGeometry beside = f0;
    beside.positions = {{0.5f, -0.01f, 0, 1}};
    const std::vector<MotionFrameGeometry> near = {beside};
    EXPECT_EQ(staticGeometryMask(near, 1e-3), std::vector<std::uint8_t>{1});
    EXPECT_EQ(staticGeometryMask(near, 0.02), std::vector<std::uint8_t>{0});
}
