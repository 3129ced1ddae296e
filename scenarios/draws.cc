#include "scenarios/draws.h"

#include <cmath>

namespace spatula::scenarios {

double DrawStream::In(const std::optional<Range>& range) {
  // Drawn even when absent, so that the other draws keep their values.
  const double u = stream_.Uniform01();
  return range ? range->lo + u * (range->hi - range->lo) : std::nan("");
}

double DrawStream::Within(double half_width) { return half_width * (2 * stream_.Uniform01() - 1); }

Eigen::Vector2d DrawStream::InDisc(double radius_m) {
  const double radius = radius_m * std::sqrt(stream_.Uniform01());
  const double angle = 2 * M_PI * stream_.Uniform01();
  return radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

}  // namespace spatula::scenarios
