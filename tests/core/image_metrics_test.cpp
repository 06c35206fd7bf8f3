#include "core/compare/image_metrics.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using svogi::Image;

TEST(ImageMetrics, KnownAnswers) {
    // Reference 0.5 everywhere; test differs by +0.1 in red on half of the 4 pixels.
    const Image reference(2, 2, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    Image test = reference;
    test.at(0, 0).x = 0.6f;
    test.at(1, 1).x = 0.6f;
    test.at(1, 0).w = 0.0f;  // alpha is not part of the error
    // MSE = 2 * 0.01 / 12.
    const double mse = 2.0 * 0.01 / 12.0;
    EXPECT_NEAR(svogi::rmse(test, reference), std::sqrt(mse), 1e-7);
    EXPECT_NEAR(svogi::psnr(test, reference), 10.0 * std::log10(1.0 / mse), 1e-5);
    EXPECT_NEAR(svogi::relativeMse(test, reference, 0.01), 2.0 * 0.01 / (0.25 + 0.01) / 12.0, 1e-7);
    EXPECT_NEAR(svogi::psnr(test, reference, 2.0), 10.0 * std::log10(4.0 / mse), 1e-5);
}

TEST(ImageMetrics, EqualImagesHaveZeroError) {
    const Image a(3, 5, glm::vec4(0.2f, 7.0f, 0.0f, 1.0f));
    EXPECT_EQ(svogi::rmse(a, a), 0.0);
    EXPECT_EQ(svogi::relativeMse(a, a), 0.0);
    EXPECT_TRUE(std::isinf(svogi::psnr(a, a)));
}

TEST(ImageMetrics, RelativeMseIsScaleInvariantForBrightPixels) {
    // With r^2 >> epsilon, scaling both images by k leaves relative MSE unchanged.
    Image r(4, 1, glm::vec4(10.0f, 20.0f, 30.0f, 1.0f));
    Image t = r;
    t.at(2, 0) = glm::vec4(11.0f, 18.0f, 33.0f, 1.0f);
    Image r2 = r, t2 = t;
    for (int x = 0; x < 4; ++x) {
        r2.at(x, 0) *= glm::vec4(100.0f, 100.0f, 100.0f, 1.0f);
        t2.at(x, 0) *= glm::vec4(100.0f, 100.0f, 100.0f, 1.0f);
    }
    EXPECT_NEAR(svogi::relativeMse(t, r, 1e-6), svogi::relativeMse(t2, r2, 1e-6), 1e-9);
}

TEST(ImageMetrics, SizeMismatchIsAnError) {
    EXPECT_THROW(svogi::rmse(Image(2, 2), Image(2, 3)), svogi::Error);
    EXPECT_THROW(svogi::relativeMse(Image(2, 2), Image(2, 2), 0.0), svogi::Error);
}

TEST(ImageMetrics, MeanRgbIsThePerChannelMeanOverPixels) {
    svogi::Image image(2, 2, glm::vec4(0.0f, 1.0f, 2.0f, 9.0f));
    image.at(1, 1) = glm::vec4(4.0f, 1.0f, -2.0f, 0.0f);
    EXPECT_EQ(svogi::meanRgb(image), glm::dvec3(1.0, 1.0, 1.0));  // alpha is ignored
    EXPECT_EQ(svogi::meanRgb(svogi::Image()), glm::dvec3(0.0));
}

TEST(ImageMetrics, RelativeMeanAbsoluteDifferenceIsTheSummedDifferenceOverTheReference) {
    // Reference 0.5 in 3 channels of 4 pixels (sum 6); the test is 0.2 off in two channels.
    const Image reference(2, 2, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    Image test = reference;
    test.at(0, 1).y = 0.7f;
    test.at(1, 1).z = 0.3f;
    test.at(1, 0).w = 0.0f;  // alpha is not part of it
    EXPECT_NEAR(svogi::relativeMeanAbsoluteDifference(test, reference), 0.4 / 6.0, 1e-7);
    EXPECT_EQ(svogi::relativeMeanAbsoluteDifference(reference, reference), 0.0);
    const Image black(2, 2, glm::vec4(0.0f));
    EXPECT_EQ(svogi::relativeMeanAbsoluteDifference(black, black), 0.0);
    EXPECT_EQ(svogi::relativeMeanAbsoluteDifference(test, black), 1.0);
    EXPECT_THROW((void)svogi::relativeMeanAbsoluteDifference(test, Image(1, 2)), svogi::Error);
}
