#pragma once

#include <vector>

#include "trials/service_scheduler.h"

namespace spatula::trials {

/// The best schedule for one arm and a handful of tasks (Section I's grill
/// service; issue "Service on a full grill", item 4).
///
/// The problem. Task i wants its patty off the grill at due_s; started at
/// s_i it leaves at s_i + lead_s, an error e_i = s_i + lead_s - due_s (s;
/// > 0 the side cooks too long). Write a_i = due_s - lead_s for the start
/// that is on time and c_i = duration_s + gap_s for the arm's time per task.
/// A schedule is an order and starts with s_first >= now_s and, for
/// consecutive tasks, s_next >= s_prev + c_prev.
///
/// The measure. The largest |e_i| first: a cook judges a rush by its worst
/// patty (the one that burns), and a sum would trade one patty 10 s over
/// for ten 1 s early. Among the schedules that reach the smallest largest
/// error, the sum of |e_i| is made small so that a task with slack is on
/// time instead of merely within the bound.
///
/// Why the subset program is exact for the largest error. Fix a bound B.
/// Then task i may start in [a_i - B, a_i + B], and a set S of tasks can be
/// done within B, in some order, with the arm free again no earlier than
///   F(S) = min over j in S with t = max(F(S \ {j}), a_j - B) <= a_j + B
///          of t + c_j,    F({}) = now_s,
/// because starting a task as early as its window and the arm allow never
/// hurts the tasks after it: their earliest starts grow with the time the
/// arm is free, and so do their windows' violations (an exchange argument:
/// any feasible schedule of S ending in j frees the arm no earlier than
/// F(S\{j}) + ... as above, by induction on |S|). So B is achievable if and
/// only if F(all) is finite, feasibility is monotone in B, and bisection on
/// B finds the optimum B* to within kExactScheduleToleranceS. 2^n n steps
/// per bound: for n <= kMaxExactTasks (12) a few hundred thousand.
///
/// The starts. With the order that reaches B*, the starts minimise the sum
/// of |e_i| subject to |e_i| <= B* and the order's constraints: with
/// t_i = s_i - (c_1 + ... + c_{i-1}) the constraints are t non-decreasing
/// and t_1 >= now_s, a chain of one-dimensional piecewise-linear convex
/// costs, whose optimum lies at one of the costs' breakpoints (a_i, a_i +-
/// B*, now_s, shifted into t): a dynamic program over the tasks and those
/// values finds it exactly. The sum is the best for that order, not over
/// every order that reaches B*.
///
/// The lower bound. B* is itself the bound no schedule of these tasks (with
/// these durations, from now_s) can beat. PackingBound is a weaker one a
/// user can check by hand: for any tasks due within a window shorter than
/// the arm's time for them, the largest error is at least half the excess.

/// Most tasks the exact program takes (2^n states).
inline constexpr int kMaxExactTasks = 12;
/// How close the bisection brings the largest error to its optimum, s.
inline constexpr double kExactScheduleToleranceS = 1e-6;

/// An exact schedule and what it achieves.
struct ExactSchedule {
  /// The tasks in the order they run, with their starts (empty: no tasks,
  /// or more than kMaxExactTasks).
  std::vector<ScheduledTask> tasks;
  double largest_error_s = 0;  ///< max |error_s()| of `tasks`, s
  double sum_error_s = 0;      ///< sum of |error_s()| of `tasks`, s
  /// The smallest largest error any schedule of these tasks can reach, s
  /// (B*, to within kExactScheduleToleranceS below largest_error_s).
  double lower_bound_s = 0;
  bool ok = false;  ///< at most kMaxExactTasks tasks
};

/// The schedule of `tasks` from `now_s` with `gap_s` between tasks (s) that
/// minimises the largest |error|, then, for that order, the sum.
ExactSchedule ScheduleExact(const std::vector<PendingTask>& tasks, double now_s, double gap_s);

/// The smallest largest error of `tasks` in the fixed order given (s): the
/// closed form max(0, max over i <= k of (a_i - a_k + c_i + ... +
/// c_{k-1}) / 2, max over k of now_s + c_1 + ... + c_{k-1} - a_k).
double LargestErrorForOrder(const std::vector<PendingTask>& ordered, double now_s, double gap_s);

/// Starts for `ordered` (in that order) minimising the sum of |error| with
/// every |error| <= bound_s (s; a little slack is allowed for the
/// bisection's tolerance). Infeasible bounds give the earliest starts.
std::vector<ScheduledTask> StartsForOrder(const std::vector<PendingTask>& ordered, double now_s, double gap_s,
                                          double bound_s);

/// A lower bound on the largest |error| any schedule of `tasks` reaches,
/// s, from packing alone: for every window [a_i, a_k] of on-time starts
/// (a = due_s - lead_s), the tasks whose on-time starts fall in it start
/// one after another, the last of them at least the others' duration_s +
/// gap_s after the first (at least the total less the longest); what does
/// not fit in the window is at best split evenly between the first (early)
/// and the last (late): (total - longest - window) / 2.
double PackingBound(const std::vector<PendingTask>& tasks, double gap_s);

}  // namespace spatula::trials
