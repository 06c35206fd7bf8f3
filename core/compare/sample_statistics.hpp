#pragma once
// Summaries of repeated measurements (benchmarks): the median and the spread of a set of
// samples, with the quartiles by linear interpolation between order statistics (the
// "type 7" rule of R and numpy's default), so that they agree with what a reader's own tools
// compute from the same samples.

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <vector>

namespace svogi {

struct SampleSummary {
    std::size_t count = 0;
    double median = 0.0;
    double min = 0.0;
    double max = 0.0;
    double p25 = 0.0;  ///< first quartile
    double p75 = 0.0;  ///< third quartile
    double mean = 0.0;

    /// Interquartile range, p75 - p25.
    double iqr() const { return p75 - p25; }
    /// {"n", "median", "min", "max", "p25", "p75", "mean"}.
    nlohmann::json toJson() const;
};

/// The q-quantile (0 <= q <= 1) of the samples, type 7. Throws svogi::Error for no samples,
/// q outside [0, 1] or a non-finite sample.
double quantile(std::vector<double> samples, double q);

/// The summary of the samples; throws svogi::Error as quantile() does.
SampleSummary summarize(const std::vector<double>& samples);

}  // namespace svogi
