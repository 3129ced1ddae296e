// Where a sweep's rates cross 90 % and 50 %: a walk along the last field's
// levels of each stage's point rates.
#include "scenarios/sweep_crossings.h"

#include <cmath>
#include <cstdlib>
#include <limits>

#include <fmt/format.h>

namespace spatula::scenarios {
namespace {

using Json = nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The level as a number, or NaN when it is not one ("true", "[0.1, 0.2]").
double LevelNumber(const std::string& level) {
  if (level.empty()) return kNaN;
  char* end = nullptr;
  const double x = std::strtod(level.c_str(), &end);
  return end != nullptr && *end == '\0' && std::isfinite(x) ? x : kNaN;
}

// One cell's rate of `stage`, or NaN without trials.
double CellRate(const Json& cell, const std::string& stage) {
  const Json& p = cell["stages"][stage];
  if (p.value("trials", 0) <= 0 || !p["rate"].is_number()) return kNaN;
  return p["rate"].get<double>();
}

struct LevelRate {
  std::string level;
  double rate;
};

// Walks `row` (the rates at the last field's levels, in order) for the
// first level below `threshold`.
SweepCrossing Walk(const std::vector<LevelRate>& row, double threshold) {
  SweepCrossing c;
  c.threshold = threshold;
  c.interpolated_level = kNaN;
  for (const LevelRate& lr : row) {
    if (lr.rate >= threshold) c.levels_at_or_above.push_back(lr.level);
  }
  const LevelRate* before = nullptr;
  size_t k = 0;
  for (; k < row.size(); ++k) {
    if (row[k].rate < threshold) break;
    before = &row[k];
  }
  if (k == row.size()) return c;  // never below
  c.first_below = row[k].level;
  for (size_t later = k + 1; later < row.size(); ++later) c.recovers |= row[later].rate >= threshold;
  if (before == nullptr) return c;
  c.last_at_or_above = before->level;
  const double x0 = LevelNumber(before->level), x1 = LevelNumber(row[k].level);
  if (std::isfinite(x0) && std::isfinite(x1) && before->rate > row[k].rate) {
    c.interpolated_level = x0 + (before->rate - threshold) / (before->rate - row[k].rate) * (x1 - x0);
  }
  return c;
}

std::string Percent(double rate) { return fmt::format("{:g} %", rate * 100); }

}  // namespace

const std::vector<double>& SweepCrossingThresholds() {
  static const std::vector<double> kThresholds = {0.9, 0.5};
  return kThresholds;
}

std::vector<SweepCrossing> SweepCrossings(const Json& r, const std::vector<double>& thresholds) {
  std::vector<SweepCrossing> out;
  const size_t axes = r["fields"].size();
  if (axes < 1 || axes > 2) return out;
  const size_t inner = r["levels"][axes - 1].size();
  const size_t rows = axes == 2 ? r["levels"][0].size() : 1;
  for (size_t i = 0; i < rows; ++i) {
    for (const Json& stage_json : r["stages"]) {
      const std::string stage = stage_json.get<std::string>();
      std::vector<LevelRate> row;
      for (size_t j = 0; j < inner; ++j) {
        const size_t cell = i * inner + j;
        if (cell >= r["cells"].size()) break;
        const double rate = CellRate(r["cells"][cell], stage);
        if (std::isfinite(rate)) row.push_back({r["levels"][axes - 1][j].get<std::string>(), rate});
      }
      if (row.empty()) continue;
      for (const double t : thresholds) {
        SweepCrossing c = Walk(row, t);
        c.stage = stage;
        if (axes == 2) c.fixed_levels = {r["levels"][0][i].get<std::string>()};
        out.push_back(std::move(c));
      }
    }
  }
  return out;
}

Json SweepCrossingsToJson(const std::vector<SweepCrossing>& crossings) {
  Json a = Json::array();
  for (const SweepCrossing& c : crossings) {
    const auto level = [](const std::string& s) { return s.empty() ? Json() : Json(s); };
    a.push_back({{"stage", c.stage},
                 {"threshold", c.threshold},
                 {"fixed_levels", c.fixed_levels},
                 {"last_at_or_above", level(c.last_at_or_above)},
                 {"first_below", level(c.first_below)},
                 {"interpolated_level", std::isfinite(c.interpolated_level) ? Json(c.interpolated_level) : Json()},
                 {"recovers", c.recovers},
                 {"levels_at_or_above", c.levels_at_or_above}});
  }
  return a;
}

std::string SweepCrossingText(const SweepCrossing& c) {
  const std::string t = Percent(c.threshold);
  if (c.first_below.empty()) return "at or above " + t + " at every level";
  if (c.levels_at_or_above.empty()) return "below " + t + " at every level";
  if (c.recovers) {
    std::string s = "at or above " + t + " only at ";
    for (size_t i = 0; i < c.levels_at_or_above.size(); ++i) s += (i ? ", " : "") + c.levels_at_or_above[i];
    return s;
  }
  // Above from the first level, then below for good.
  std::string s = "at or above " + t + " up to " + c.last_at_or_above + ", below from " + c.first_below;
  if (std::isfinite(c.interpolated_level)) s += fmt::format(" (about {:.3g})", c.interpolated_level);
  return s;
}

}  // namespace spatula::scenarios
