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

double ApproachClearance(const Eigen::Vector2d& p_b_xy, double offset_y_m, const std::vector<Eigen::Vector2d>& others_xy,
                         const ApproachGeometry& g) {
  const double x_lo =
      std::min(p_b_xy.x() - g.burger_radius_m - g.approach_gap_m - g.low_behind_tip_m, p_b_xy.x() - 0.5 * g.blade_length_m);
  const double x_hi = p_b_xy.x() + 0.5 * g.blade_length_m + g.ahead_m;
  const double y_lo = p_b_xy.y() + offset_y_m - 0.5 * g.blade_width_m;
  const double y_hi = p_b_xy.y() + offset_y_m + 0.5 * g.blade_width_m;
  double clearance = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& c : others_xy) {
    const double dx = std::max({x_lo - c.x(), 0.0, c.x() - x_hi});
    const double dy = std::max({y_lo - c.y(), 0.0, c.y() - y_hi});
    clearance = std::min(clearance, std::hypot(dx, dy) - g.burger_radius_m);
  }
  return clearance;
}

double ChooseApproachOffset(const Eigen::Vector2d& p_b_xy, const std::vector<Eigen::Vector2d>& others_xy,
                            const ApproachGeometry& g, double* clearance_m) {
  constexpr double kEnoughM = 0.01;
  double best = 0, best_clearance = ApproachClearance(p_b_xy, 0, others_xy, g);
  const int steps = static_cast<int>(std::round(g.max_offset_m / g.step_m));
  // Outward from 0: the first offset that clears by kEnoughM wins; else the
  // one that clears most.
  for (int i = 1; i <= steps && best_clearance < kEnoughM; ++i) {
    for (const double sign : {-1.0, 1.0}) {
      const double offset = sign * i * g.step_m;
      const double c = ApproachClearance(p_b_xy, offset, others_xy, g);
      if (c > best_clearance + 1e-12) best = offset, best_clearance = c;
    }
  }
  if (clearance_m) *clearance_m = best_clearance;
  return best;
}

}  // namespace spatula::trials
