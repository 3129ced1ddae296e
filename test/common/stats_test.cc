// Percentiles: one helper for every report, checked against values worked
// out by hand (and by numpy.percentile, which uses the same type-7 rule).
#include "common/stats.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace spatula {
namespace {

// Interpolation does a multiply and an add on numbers of order 10.
constexpr double kTol = 1e-12;

TEST(QuantileTest, InterpolatesBetweenOrderStatisticsLikeNumpy) {
  // Sorted: 0 3 5 7 10. q = 0.95 sits at position 3.8: 7 + 0.8 * (10 - 7).
  const std::vector<double> v = {10, 0, 7, 3, 5};
  EXPECT_NEAR(Quantile(v, 0.0), 0.0, kTol);
  EXPECT_NEAR(Quantile(v, 0.25), 3.0, kTol);
  EXPECT_NEAR(Quantile(v, 0.5), 5.0, kTol);
  EXPECT_NEAR(Quantile(v, 0.95), 9.4, kTol);
  EXPECT_NEAR(Quantile(v, 1.0), 10.0, kTol);
  // An even count: the median is the mean of the middle two.
  EXPECT_NEAR(Quantile({4, 1, 3, 2}, 0.5), 2.5, kTol);
  EXPECT_NEAR(Quantile({4, 1, 3, 2}, 0.95), 3.85, kTol);
}

TEST(QuantileTest, OneValueIsEveryQuantileAndNoValueIsNaN) {
  EXPECT_EQ(Quantile({0.7}, 0.0), 0.7);
  EXPECT_EQ(Quantile({0.7}, 0.95), 0.7);
  EXPECT_TRUE(std::isnan(Quantile({}, 0.5)));
}

TEST(SummariseTest, GivesMedianP95MaxAndCountOfTheSample) {
  std::vector<double> v;
  for (int i = 20; i >= 0; --i) v.push_back(0.1 * i);  // 0, 0.1, ..., 2 in reverse
  const Summary s = Summarise(v);
  EXPECT_EQ(s.count, 21u);
  EXPECT_NEAR(s.median, 1.0, kTol);
  EXPECT_NEAR(s.p95, 1.9, kTol);  // position 0.95 * 20 = 19
  EXPECT_NEAR(s.max, 2.0, kTol);
  EXPECT_EQ(s.median, Quantile(v, 0.5));
  EXPECT_EQ(s.p95, Quantile(v, 0.95));
}

TEST(SummariseTest, AnEmptySampleIsAllZeroWithCountZero) {
  const Summary s = Summarise({});
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.median, 0.0);
  EXPECT_EQ(s.p95, 0.0);
  EXPECT_EQ(s.max, 0.0);
}

}  // namespace
}  // namespace spatula
