#include "common/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/demand.h"

namespace spatula {
namespace {

// Type-7 quantile of values sorted ascending (not empty).
double SortedQuantile(const std::vector<double>& v, double q) {
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

double Quantile(std::vector<double> values, double q) {
  SPATULA_DEMAND(q >= 0 && q <= 1);
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  return SortedQuantile(values, q);
}

Summary Summarise(std::vector<double> values) {
  Summary s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.median = SortedQuantile(values, 0.5);
  s.p95 = SortedQuantile(values, 0.95);
  s.max = values.back();
  return s;
}

}  // namespace spatula
