#include "taskspace/retiming.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace spatula::taskspace {

LimitRatios WorstLimitRatios(const planner::PlannerWorld& world, const NodeTrajectory& samples) {
  LimitRatios out;
  for (int k = 0; k < samples.num_nodes(); ++k) {
    for (int j = 0; j < kNumJoints; ++j) {
      out.speed = std::max(out.speed, std::abs(samples.qd(k, j)) / world.qd_limit_rad_s[j]);
      out.acceleration = std::max(out.acceleration, std::abs(samples.qdd(k, j)) / world.qdd_limit_rad_s2[j]);
      out.torque = std::max(out.torque, std::abs(samples.u(k, j)) / world.u_limit_nm[j]);
    }
  }
  return out;
}

double RetimingFactor(const LimitRatios& ratios, double safety_factor) {
  const double worst = std::max({1.0, ratios.speed, std::sqrt(ratios.acceleration), std::sqrt(ratios.torque)});
  return worst * safety_factor;
}

bool MayRetime(const CurveNlp& nlp, const std::vector<double>& x, const BladePath& path, double T_s,
               std::string* why) {
  if (!(nlp.max_retimed_T_s > 0)) {
    *why = "its duration is pinned by the task";
    return false;
  }
  if (T_s > nlp.max_retimed_T_s) {
    *why = fmt::format("{:.3f} s would pass its longest duration {:.3f} s", T_s, nlp.max_retimed_T_s);
    return false;
  }
  // The task rows the NLP held at its own duration must still hold.
  std::vector<double> x_retimed = x;
  if (!x_retimed.empty()) x_retimed[0] = T_s;
  std::vector<CurveRow> rows;
  if (nlp.rows) nlp.rows(x_retimed, path, T_s, &rows);
  for (const CurveRow& row : rows) {
    if (row.value > nlp.feasibility_tolerance * row.scale) {
      *why = fmt::format("{:.3f} s would break {} at t={:.3f} s", T_s, row.name, row.t_s);
      return false;
    }
  }
  return true;
}

}  // namespace spatula::taskspace
