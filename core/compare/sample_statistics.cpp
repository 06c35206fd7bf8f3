#include "core/compare/sample_statistics.hpp"

#include "core/error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace svogi {

namespace {
void checkSamples(const std::vector<double>& samples) {
    SVOGI_CHECK(!samples.empty(), "sample statistics: no samples");
    for (double s : samples)
        SVOGI_CHECK(std::isfinite(s), "sample statistics: sample {} is not finite", s);
}

// Type 7 on sorted samples: position q (n - 1), linear between its neighbours.
double sortedQuantile(const std::vector<double>& sorted, double q) {
    const double position = q * static_cast<double>(sorted.size() - 1);
    const auto below = static_cast<std::size_t>(std::floor(position));
    const std::size_t above = std::min(below + 1, sorted.size() - 1);
    const double fraction = position - static_cast<double>(below);
    return sorted[below] + fraction * (sorted[above] - sorted[below]);
}
}  // namespace

double quantile(std::vector<double> samples, double q) {
    checkSamples(samples);
    SVOGI_CHECK(q >= 0.0 && q <= 1.0, "sample statistics: quantile {} is outside [0, 1]", q);
    std::sort(samples.begin(), samples.end());
    return sortedQuantile(samples, q);
}

SampleSummary summarize(const std::vector<double>& samples) {
    checkSamples(samples);
    std::vector<double> sorted = samples;
    std::sort(sorted.begin(), sorted.end());
    SampleSummary s;
    s.count = sorted.size();
    s.median = sortedQuantile(sorted, 0.5);
    s.min = sorted.front();
    s.max = sorted.back();
    s.p25 = sortedQuantile(sorted, 0.25);
    s.p75 = sortedQuantile(sorted, 0.75);
    s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(s.count);
    return s;
}

nlohmann::json SampleSummary::toJson() const {
    return {{"n", count}, {"median", median}, {"min", min},  {"max", max},
            {"p25", p25}, {"p75", p75},       {"mean", mean}};
}

}  // namespace svogi
