#include "common/quantities.h"

#include <cmath>

#include <fmt/format.h>

namespace spatula {

std::string RangeText(const Quantity& q) {
  // The bounds as written in the table; the unit once, after the range.
  return fmt::format("[{}, {}]{}{}", q.lo, q.hi, *q.unit ? " " : "", q.unit);
}

bool CheckInRange(const Quantity& q, double value, std::string* error) {
  const std::string unit = *q.unit ? std::string(" ") + q.unit : std::string();
  std::string why;
  if (!std::isfinite(value)) {
    why = fmt::format("{} = {:g} is not a finite number; allowed: {}", q.name, value, RangeText(q));
  } else if (value < q.lo || value > q.hi) {
    why = fmt::format("{} = {:g}{} is out of range {}", q.name, value, unit, RangeText(q));
  } else if (q.odd_integer && (value != std::floor(value) || std::fmod(value, 2.0) == 0.0)) {
    why = fmt::format("{} = {:g} is not odd; allowed: odd integers in {}", q.name, value, RangeText(q));
  }
  if (error) *error = why;
  return why.empty();
}

bool NanOrInRange(const Quantity& quantity, double value, std::string* error) {
  return std::isnan(value) || CheckInRange(quantity, value, error);
}

}  // namespace spatula
