#pragma once

#include <cstddef>
#include <vector>

namespace spatula {

/// The q-quantile of `values`, 0 <= q <= 1, interpolated linearly between
/// the order statistics (Hyndman and Fan's type 7, numpy's default): q = 0.5
/// is the median, q = 1 the maximum. NaN when `values` is empty.
double Quantile(std::vector<double> values, double q);

/// The figures spatula reports of a sample: median, 95th percentile and
/// maximum (Quantile at 0.5, 0.95 and 1) and the sample size. All zero for
/// an empty sample (count says so).
struct Summary {
  double median = 0, p95 = 0, max = 0;
  std::size_t count = 0;
};
Summary Summarise(std::vector<double> values);

}  // namespace spatula
