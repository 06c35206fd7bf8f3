#include "core/compare/image_metrics.hpp"

#include "core/error.hpp"

#include <cmath>
#include <limits>

namespace svogi {

namespace {

void checkSameSize(const Image& test, const Image& reference) {
    SVOGI_CHECK(!test.isEmpty() && !reference.isEmpty(), "cannot compare empty images");
    SVOGI_CHECK(test.width() == reference.width() && test.height() == reference.height(),
                "image sizes differ: {}x{} vs reference {}x{}", test.width(), test.height(),
                reference.width(), reference.height());
}

template <typename PerChannel>
double meanOverChannels(const Image& test, const Image& reference, PerChannel perChannel) {
    checkSameSize(test, reference);
    double sum = 0.0;
    for (size_t i = 0; i < test.pixels().size(); ++i)
        for (int c = 0; c < 3; ++c)
            sum += perChannel(static_cast<double>(test.pixels()[i][c]),
                              static_cast<double>(reference.pixels()[i][c]));
    return sum / (3.0 * static_cast<double>(test.pixels().size()));
}

double mse(const Image& test, const Image& reference) {
    return meanOverChannels(test, reference, [](double t, double r) { return (t - r) * (t - r); });
}

}  // namespace

double rmse(const Image& test, const Image& reference) {
    return std::sqrt(mse(test, reference));
}

double relativeMse(const Image& test, const Image& reference, double epsilon) {
    SVOGI_CHECK(epsilon > 0.0, "relative MSE epsilon {} must be positive", epsilon);
    return meanOverChannels(test, reference, [epsilon](double t, double r) {
        return (t - r) * (t - r) / (r * r + epsilon);
    });
}

double psnr(const Image& test, const Image& reference, double peak) {
    const double e = mse(test, reference);
    if (e == 0.0)
        return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(peak * peak / e);
}

double relativeMeanAbsoluteDifference(const Image& test, const Image& reference) {
    SVOGI_CHECK(test.width() == reference.width() && test.height() == reference.height(),
                "image sizes differ: {}x{} and {}x{}", test.width(), test.height(),
                reference.width(), reference.height());
    double difference = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < reference.pixels().size(); ++i) {
        const glm::dvec3 t(test.pixels()[i]), r(reference.pixels()[i]);
        const glm::dvec3 d = glm::abs(t - r);
        difference += d.x + d.y + d.z;
        sum += r.x + r.y + r.z;
    }
    if (sum > 0.0)
        return difference / sum;
    return difference > 0.0 ? 1.0 : 0.0;
}

glm::dvec3 meanRgb(const Image& image) {
    glm::dvec3 sum(0.0);
    for (const glm::vec4& p : image.pixels())
        sum += glm::dvec3(p);
    return image.pixels().empty() ? sum : sum / static_cast<double>(image.pixels().size());
}

}  // namespace svogi
