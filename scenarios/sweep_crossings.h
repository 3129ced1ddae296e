#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spatula::scenarios {

/// Where a stage's success rate first falls below a threshold as a sweep's
/// last field runs through its levels, in the order the sweep lists them
/// (the other field, if any, held at one level). Read from the point
/// estimates of the cells' rates; each cell's interval is in sweep.md, and
/// with 30 trials a level a crossing is located to within a level, not
/// better.
struct SweepCrossing {
  std::string stage;                       ///< "flip", ...
  double threshold = 0;                    ///< a rate in (0, 1), e.g. 0.9
  std::vector<std::string> fixed_levels;   ///< the other fields' levels (empty for one field)
  std::string last_at_or_above;            ///< the level before the first one below; "" if below from the first
  std::string first_below;                 ///< the first level below the threshold; "" if none is
  /// The level at which the straight line between those two levels' rates
  /// meets the threshold; NaN when the levels are not numbers or one of
  /// the two is missing.
  double interpolated_level = 0;
  bool recovers = false;                   ///< a later level is at or above the threshold again
  std::vector<std::string> levels_at_or_above;  ///< every level at or above, in order
};

/// The thresholds a sweep report states its crossings for: 90 % and 50 %.
const std::vector<double>& SweepCrossingThresholds();

/// Every stage's crossings of every threshold in `thresholds`, for the
/// report BuildSweepReport makes (its "fields", "levels", "stages" and
/// "cells"). A two-field sweep gives one crossing per level of the first
/// field, along the second. Cells without trials are skipped.
std::vector<SweepCrossing> SweepCrossings(const nlohmann::json& sweep_report,
                                          const std::vector<double>& thresholds = SweepCrossingThresholds());

/// The crossings as sweep.json's "crossings" array: stage, threshold,
/// fixed_levels, last_at_or_above and first_below (null when absent),
/// interpolated_level (null when NaN), recovers.
nlohmann::json SweepCrossingsToJson(const std::vector<SweepCrossing>& crossings);

/// One line for a reader: "at or above 90 % up to 2, below from 4 (about
/// 2.4)", "at or above 90 % at every level", "below 90 % at every level";
/// a rate that falls and rises again (a factor with a best level in the
/// middle): "at or above 90 % only at 0.35, 0.45".
std::string SweepCrossingText(const SweepCrossing& crossing);

}  // namespace spatula::scenarios
