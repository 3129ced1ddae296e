#include "common/exact_tests.h"

#include <algorithm>
#include <cmath>

#include "common/demand.h"

namespace spatula {
namespace {

// log C(n, k).
double LogChoose(int n, int k) { return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0); }

// R's fisher.test counts a table as "as extreme" when its probability is
// within this relative tolerance of the observed one's (ties that rounding
// would otherwise split).
constexpr double kRelativeTieTolerance = 1e-7;

}  // namespace

double McNemarExactP(int only_first, int only_second) {
  SPATULA_DEMAND(only_first >= 0 && only_second >= 0);
  const int n = only_first + only_second;
  if (n == 0) return 1.0;
  const int k = std::min(only_first, only_second);
  // P(X <= k), X ~ Binomial(n, 1/2), summed in log space term by term.
  double tail = 0;
  for (int i = 0; i <= k; ++i) tail += std::exp(LogChoose(n, i) - n * std::log(2.0));
  return std::min(1.0, 2 * tail);
}

double FisherExactP(int a, int b, int c, int d) {
  SPATULA_DEMAND(a >= 0 && b >= 0 && c >= 0 && d >= 0);
  // Margins: row 1 has a + b, column 1 has a + c, of n. The table is fixed
  // by its top-left cell x, hypergeometric in [lo, hi].
  const int row1 = a + b, col1 = a + c, n = a + b + c + d;
  const int lo = std::max(0, col1 - (n - row1)), hi = std::min(row1, col1);
  auto log_p = [&](int x) { return LogChoose(col1, x) + LogChoose(n - col1, row1 - x) - LogChoose(n, row1); };
  const double observed = log_p(a);
  double p = 0;
  for (int x = lo; x <= hi; ++x) {
    const double lp = log_p(x);
    if (lp <= observed + std::log1p(kRelativeTieTolerance)) p += std::exp(lp);
  }
  return std::min(1.0, p);
}

}  // namespace spatula
