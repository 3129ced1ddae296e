#pragma once

#include <nlohmann/json.hpp>

#include "common/proportion.h"

namespace spatula::scenarios {

/// A rate as the reports' JSON carries it beside its counts: {"rate": k/n,
/// "lo": ..., "hi": ...}, the 95 % Wilson score interval (WilsonInterval);
/// the rate is null, lo 0 and hi 1 when n = 0. Demands 0 <= k <= n.
inline nlohmann::json IntervalJson(int successes, int trials) {
  const Proportion p = WilsonInterval(successes, trials);
  return {{"rate", trials > 0 ? nlohmann::json(p.rate) : nlohmann::json()}, {"lo", p.lo}, {"hi", p.hi}};
}

}  // namespace spatula::scenarios
