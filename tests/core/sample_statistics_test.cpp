// Benchmark summaries against values worked by hand (and by numpy's default quantile, type 7).
#include "core/compare/sample_statistics.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

using namespace svogi;

TEST(SampleStatistics, QuartilesInterpolateBetweenOrderStatistics) {
    // numpy.quantile([1, 2, 4, 8], [0.25, 0.5, 0.75]) = [1.75, 3.0, 5.0]
    const SampleSummary s = summarize({8.0, 1.0, 4.0, 2.0});
    EXPECT_EQ(s.count, 4u);
    EXPECT_DOUBLE_EQ(s.median, 3.0);
    EXPECT_DOUBLE_EQ(s.p25, 1.75);
    EXPECT_DOUBLE_EQ(s.p75, 5.0);
    EXPECT_DOUBLE_EQ(s.iqr(), 3.25);
    EXPECT_DOUBLE_EQ(s.min, 1.0);
    EXPECT_DOUBLE_EQ(s.max, 8.0);
    EXPECT_DOUBLE_EQ(s.mean, 3.75);
    // An odd count: the median is the middle sample.
    EXPECT_DOUBLE_EQ(summarize({5.0, 3.0, 100.0}).median, 5.0);
    EXPECT_DOUBLE_EQ(quantile({0.0, 10.0}, 0.3), 3.0);
    const SampleSummary one = summarize({2.5});
    EXPECT_DOUBLE_EQ(one.median, 2.5);
    EXPECT_DOUBLE_EQ(one.iqr(), 0.0);
    EXPECT_EQ(one.toJson()["n"], 1);
    EXPECT_DOUBLE_EQ(one.toJson()["median"].get<double>(), 2.5);
}

TEST(SampleStatistics, BadSamplesAreClearErrors) {
    EXPECT_THROW(summarize({}), Error);
    EXPECT_THROW(summarize({1.0, std::numeric_limits<double>::quiet_NaN()}), Error);
    EXPECT_THROW(quantile({1.0}, 1.5), Error);
}
