#pragma once

// Retiming a task-space segment whose joint trajectory breaks a speed,
// acceleration or torque limit: the method's durations are free, so the
// same blade curve walked k times slower (uniform time scaling: speeds
// scale by 1/k, accelerations by 1/k^2) is the method's own answer to a
// limit its curve NLP never saw. Without it the baseline would fail where
// the method does not.
//
// Which sub-behaviours may be stretched is a property of the task, not of
// the limits, and each curve says it (CurveNlp::max_retimed_T_s):
// - go_to, turn_back, translate: free; nothing but the cycle time depends
//   on their durations.
// - pickup: free within its friction cone; walking the same lift slower
//   only lowers the blade's specific force, and the cone's rows are
//   re-evaluated at the stretched duration anyway.
// - scoop: only up to scoop_max_duration_s, the task's own bound (a slow
//   scoop pushes the patty along the grill instead of sliding under it).
// - flip: never; its duration fixes the release timing and so the patty's
//   flight and landing, which its NLP solved for.
// A stretch is also refused when any of the curve NLP's task rows would no
// longer hold at the stretched duration.

#include <string>
#include <vector>

#include "common/node_trajectory.h"
#include "planner/world.h"
#include "taskspace/curve_nlp.h"

namespace spatula::taskspace {

/// The worst share of its limit a joint trajectory uses, over every sample
/// and joint: max |qd| / qd_limit, |qdd| / qdd_limit, |u| / u_limit (1 is at
/// the limit).
struct LimitRatios {
  double speed = 0;
  double acceleration = 0;
  double torque = 0;
};

struct RetimingOptions {
  /// Stretches tried before the segment fails with the limit it breaks.
  int max_tries = 4;
  /// The factor is the worst ratio's times this, so that the retimed
  /// trajectory lands inside its limits and not on them.
  double safety_factor = 1.02;
};

/// The ratios of `samples` against the limits of `world`.
LimitRatios WorstLimitRatios(const planner::PlannerWorld& world, const NodeTrajectory& samples);

/// The time stretch k that should bring `ratios` under 1: max(speed,
/// sqrt(acceleration), sqrt(torque)) * safety_factor, at least
/// safety_factor. Torques only partly scale (gravity does not), so a
/// torque-bound segment may need a further try.
double RetimingFactor(const LimitRatios& ratios, double safety_factor);

/// Whether `nlp`'s curve at variables `x` (x[0] its optimal duration) may be
/// walked in `T_s` instead: T_s within nlp.max_retimed_T_s and every task row
/// of the NLP held at T_s. False with `*why` ("its duration is pinned by
/// the task", the longest duration, or the row that would break).
bool MayRetime(const CurveNlp& nlp, const std::vector<double>& x, const BladePath& path, double T_s,
               std::string* why);

}  // namespace spatula::taskspace
