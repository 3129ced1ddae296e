#include "trials/service_scheduler.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spatula::trials {

std::vector<ScheduledTask> ScheduleTasks(std::vector<PendingTask> tasks, double now_s, double gap_s) {
  std::stable_sort(tasks.begin(), tasks.end(),
                   [](const PendingTask& a, const PendingTask& b) { return a.due_s < b.due_s; });
  const int n = static_cast<int>(tasks.size());
  std::vector<ScheduledTask> out(n);
  for (int i = 0; i < n; ++i) static_cast<PendingTask&>(out[i]) = tasks[i];
  if (n == 0) return out;
  // As late as possible: each on time, or earlier when the next needs the arm.
  out[n - 1].start_s = out[n - 1].due_s - out[n - 1].lead_s;
  for (int i = n - 2; i >= 0; --i) {
    out[i].start_s = std::min(out[i].due_s - out[i].lead_s, out[i + 1].start_s - out[i].duration_s - gap_s);
  }
  // Split each packed block's errors: the block [b, e] runs back to back.
  auto packed = [&](int i) {
    return out[i + 1].start_s - (out[i].start_s + out[i].duration_s + gap_s) < 1e-9;
  };
  for (int b = 0; b < n;) {
    int e = b;
    while (e + 1 < n && packed(e)) ++e;
    double earliest = 0;
    for (int i = b; i <= e; ++i) earliest = std::min(earliest, out[i].error_s());
    double shift = -0.5 * earliest;
    if (e + 1 < n) shift = std::min(shift, out[e + 1].start_s - (out[e].start_s + out[e].duration_s + gap_s));
    for (int i = b; i <= e; ++i) out[i].start_s += shift;
    b = e + 1;
  }
  // Never in the past, never overlapping.
  out[0].start_s = std::max(out[0].start_s, now_s);
  for (int i = 1; i < n; ++i) {
    out[i].start_s = std::max(out[i].start_s, out[i - 1].start_s + out[i - 1].duration_s + gap_s);
  }
  return out;
}

double ApproachClearance(const Eigen::Vector2d& p_b_xy, double offset_m, const std::vector<Eigen::Vector2d>& others_xy,
                         const ApproachGeometry& g, double yaw_rad) {
  // In the approach's frame: x along it, y across it, origin at the patty.
  const double x_lo = std::min(-g.burger_radius_m - g.approach_gap_m - g.low_behind_tip_m, -0.5 * g.blade_length_m);
  const double x_hi = 0.5 * g.blade_length_m + g.ahead_m;
  const double y_lo = offset_m - 0.5 * g.blade_width_m - g.descent_band_m;
  const double y_hi = offset_m + 0.5 * g.blade_width_m + g.descent_band_m;
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  double clearance = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& other : others_xy) {
    const Eigen::Vector2d d = other - p_b_xy;
    const double along = c * d.x() + s * d.y(), across = -s * d.x() + c * d.y();
    const double dx = std::max({x_lo - along, 0.0, along - x_hi});
    const double dy = std::max({y_lo - across, 0.0, across - y_hi});
    clearance = std::min(clearance, std::hypot(dx, dy) - g.burger_radius_m);
  }
  return clearance;
}

Eigen::Vector2d ApproachChoice::offset_W() const {
  return offset_m * Eigen::Vector2d(-std::sin(yaw_rad), std::cos(yaw_rad));
}

std::vector<ApproachChoice> RankApproaches(const Eigen::Vector2d& p_b_xy, const std::vector<Eigen::Vector2d>& others_xy,
                                           const ApproachGeometry& g) {
  // Every candidate, from straight in outward (minus before plus), ordered
  // by how much it turns and shifts.
  struct Candidate {
    ApproachChoice choice;
    double effort = 0;
    int tier = 0;
  };
  std::vector<Candidate> candidates;
  const int yaw_steps = g.yaw_step_rad > 0 ? static_cast<int>(std::round(g.max_yaw_rad / g.yaw_step_rad)) : 0;
  const int reach_steps =
      g.yaw_step_rad > 0 ? std::max(yaw_steps, static_cast<int>(std::round(g.reach_yaw_rad / g.yaw_step_rad))) : 0;
  const int offset_steps = g.step_m > 0 ? static_cast<int>(std::round(g.max_offset_m / g.step_m)) : 0;
  for (int i = 0; i <= reach_steps; ++i) {
    for (const double yaw_sign : {-1.0, 1.0}) {
      if (i == 0 && yaw_sign > 0) continue;
      for (int j = 0; j <= offset_steps; ++j) {
        for (const double offset_sign : {-1.0, 1.0}) {
          if (j == 0 && offset_sign > 0) continue;
          Candidate k;
          // Clamped: i steps may overshoot the planner's range by a rounding.
          k.choice.yaw_rad = i == 0 ? 0.0 : std::clamp(yaw_sign * i * g.yaw_step_rad, -g.reach_yaw_rad, g.reach_yaw_rad);
          k.choice.offset_m = j == 0 ? 0.0 : offset_sign * j * g.step_m;
          if (std::abs(k.choice.yaw_rad) >= g.turned_yaw_rad - 1e-12 &&
              std::abs(k.choice.offset_m) > g.max_offset_when_turned_m + 1e-12) {
            continue;
          }
          k.choice.clearance_m = ApproachClearance(p_b_xy, k.choice.offset_m, others_xy, g, k.choice.yaw_rad);
          k.effort = (yaw_steps > 0 ? static_cast<double>(i) / yaw_steps : 0.0) +
                     (offset_steps > 0 ? static_cast<double>(j) / offset_steps : 0.0);
          const bool wide = i > yaw_steps;
          const bool clear = k.choice.clearance_m >= g.enough_m;
          k.tier = k.choice.clearance_m < 0 ? 4 : (wide ? 2 : 0) + (clear ? 0 : 1);
          candidates.push_back(k);
        }
      }
    }
  }
  // By tier; those that clear enough by effort, the rest by clearance
  // (ties by effort).
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.effort < b.effort - 1e-12; });
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.tier != b.tier) return a.tier < b.tier;
    if (a.tier % 2 == 0 && a.tier < 4) return a.effort < b.effort - 1e-12;
    return a.choice.clearance_m > b.choice.clearance_m + 1e-12;
  });
  std::vector<ApproachChoice> out;
  for (const Candidate& k : candidates) out.push_back(k.choice);
  return out;
}

ApproachChoice ChooseApproach(const Eigen::Vector2d& p_b_xy, const std::vector<Eigen::Vector2d>& others_xy,
                              const ApproachGeometry& g) {
  return RankApproaches(p_b_xy, others_xy, g).front();
}

}  // namespace spatula::trials
