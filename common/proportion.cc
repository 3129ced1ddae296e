#include "common/proportion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/demand.h"

namespace spatula {

Proportion WilsonInterval(int successes, int trials, double z) {
  SPATULA_DEMAND(successes >= 0 && successes <= trials && z > 0);
  Proportion p;
  p.successes = successes;
  p.trials = trials;
  if (trials == 0) {
    p.rate = std::numeric_limits<double>::quiet_NaN();
    return p;
  }
  const double n = trials, k = successes, z2 = z * z;
  p.rate = k / n;
  const double centre = (k + 0.5 * z2) / (n + z2);
  const double half = z * std::sqrt(k * (n - k) / n + 0.25 * z2) / (n + z2);
  // At k = 0 and k = n one end is exactly 0 or 1; clamp round-off there.
  p.lo = std::max(0.0, centre - half);
  p.hi = std::min(1.0, centre + half);
  return p;
}

std::string RateWithInterval(int successes, int trials) {
  if (trials <= 0 || successes < 0 || successes > trials) return "-";
  const Proportion p = WilsonInterval(successes, trials);
  return fmt::format("{}/{} ({:.1f}-{:.1f} %)", successes, trials, 100 * p.lo, 100 * p.hi);
}

}  // namespace spatula
