#include "trials/exact_schedule.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace spatula::trials {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Comparisons of shift times allow this much rounding, s.
constexpr double kSlackS = 1e-9;

double OnTimeStart(const PendingTask& t) { return t.due_s - t.lead_s; }

// The subset program at bound `bound_s`: the earliest the arm is free
// after each set (infinite: not within the bound), and the last task of
// the set's best order.
struct SubsetProgram {
  std::vector<double> free_s;
  std::vector<int> last;
};

SubsetProgram RunSubsetProgram(const std::vector<PendingTask>& tasks, double now_s, double gap_s, double bound_s) {
  const int n = static_cast<int>(tasks.size());
  const uint32_t full = (1u << n);
  SubsetProgram p{std::vector<double>(full, kInf), std::vector<int>(full, -1)};
  p.free_s[0] = now_s;
  for (uint32_t set = 1; set < full; ++set) {
    for (int j = 0; j < n; ++j) {
      if (!(set & (1u << j))) continue;
      const double before = p.free_s[set & ~(1u << j)];
      if (!std::isfinite(before)) continue;
      const double a = OnTimeStart(tasks[j]);
      const double start = std::max(before, a - bound_s);
      if (start > a + bound_s + kSlackS) continue;
      const double free = start + tasks[j].duration_s + gap_s;
      if (free < p.free_s[set] - kSlackS) p.free_s[set] = free, p.last[set] = j;
    }
  }
  return p;
}

// The order the program found, first task first.
std::vector<PendingTask> OrderOf(const SubsetProgram& p, const std::vector<PendingTask>& tasks) {
  std::vector<PendingTask> order;
  uint32_t set = (1u << tasks.size()) - 1;
  while (set != 0) {
    const int j = p.last[set];
    order.push_back(tasks[j]);
    set &= ~(1u << j);
  }
  std::reverse(order.begin(), order.end());
  return order;
}

void Measure(ExactSchedule* s) {
  s->largest_error_s = s->sum_error_s = 0;
  for (const ScheduledTask& t : s->tasks) {
    s->largest_error_s = std::max(s->largest_error_s, std::abs(t.error_s()));
    s->sum_error_s += std::abs(t.error_s());
  }
}

}  // namespace

double LargestErrorForOrder(const std::vector<PendingTask>& ordered, double now_s, double gap_s) {
  const int n = static_cast<int>(ordered.size());
  double bound = 0;
  double from_now = now_s;  // now_s + c_1 + ... + c_{k-1}
  for (int k = 0; k < n; ++k) {
    const double a_k = OnTimeStart(ordered[k]);
    bound = std::max(bound, from_now - a_k);
    double packed = 0;  // c_i + ... + c_{k-1}
    for (int i = k - 1; i >= 0; --i) {
      packed += ordered[i].duration_s + gap_s;
      bound = std::max(bound, 0.5 * (OnTimeStart(ordered[i]) - a_k + packed));
    }
    from_now += ordered[k].duration_s + gap_s;
  }
  return bound;
}

std::vector<ScheduledTask> StartsForOrder(const std::vector<PendingTask>& ordered, double now_s, double gap_s,
                                          double bound_s) {
  const int n = static_cast<int>(ordered.size());
  std::vector<ScheduledTask> out(n);
  for (int i = 0; i < n; ++i) static_cast<PendingTask&>(out[i]) = ordered[i];
  if (n == 0) return out;
  // In t_i = s_i - (c_1 + ... + c_{i-1}) the order's constraints are t
  // non-decreasing from now_s; each task's cost |t_i - y_i| within its box.
  std::vector<double> offset(n, 0.0), y(n);
  for (int i = 1; i < n; ++i) offset[i] = offset[i - 1] + ordered[i - 1].duration_s + gap_s;
  std::vector<double> values{now_s};
  for (int i = 0; i < n; ++i) {
    y[i] = OnTimeStart(ordered[i]) - offset[i];
    for (const double v : {y[i], y[i] - bound_s, y[i] + bound_s}) values.push_back(v);
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  const int m = static_cast<int>(values.size());
  const double box = bound_s + 1e3 * kSlackS;
  // cost[i][v]: the least sum of the first i+1 tasks with t_i = values[v];
  // from[i][v]: the value t_{i-1} took.
  std::vector<std::vector<double>> cost(n, std::vector<double>(m, kInf));
  std::vector<std::vector<int>> from(n, std::vector<int>(m, -1));
  for (int i = 0; i < n; ++i) {
    double best = kInf;
    int best_v = -1;
    for (int v = 0; v < m; ++v) {
      if (i > 0 && cost[i - 1][v] < best) best = cost[i - 1][v], best_v = v;
      const double t = values[v];
      if (t < now_s - kSlackS || std::abs(t - y[i]) > box) continue;
      const double before = i == 0 ? 0.0 : best;
      if (!std::isfinite(before)) continue;
      cost[i][v] = before + std::abs(t - y[i]);
      from[i][v] = best_v;
    }
  }
  int v = static_cast<int>(std::min_element(cost[n - 1].begin(), cost[n - 1].end()) - cost[n - 1].begin());
  if (!std::isfinite(cost[n - 1][v])) {
    // Not within the bound: the earliest starts the order allows.
    out[0].start_s = std::max(now_s, OnTimeStart(out[0]) - bound_s);
    for (int i = 1; i < n; ++i) {
      out[i].start_s = std::max(OnTimeStart(out[i]) - bound_s, out[i - 1].start_s + out[i - 1].duration_s + gap_s);
    }
    return out;
  }
  for (int i = n - 1; i >= 0; --i) {
    out[i].start_s = values[v] + offset[i];
    v = from[i][v];
  }
  return out;
}

ExactSchedule ScheduleExact(const std::vector<PendingTask>& tasks, double now_s, double gap_s) {
  ExactSchedule s;
  const int n = static_cast<int>(tasks.size());
  if (n > kMaxExactTasks) return s;
  s.ok = true;
  if (n == 0) return s;
  // Due order is one schedule: its largest error bounds the optimum above.
  std::vector<PendingTask> by_due = tasks;
  std::stable_sort(by_due.begin(), by_due.end(),
                   [](const PendingTask& a, const PendingTask& b) { return OnTimeStart(a) < OnTimeStart(b); });
  double lo = 0, hi = LargestErrorForOrder(by_due, now_s, gap_s);
  if (std::isfinite(RunSubsetProgram(tasks, now_s, gap_s, 0).free_s.back())) hi = 0;
  while (hi - lo > kExactScheduleToleranceS) {
    const double mid = 0.5 * (lo + hi);
    (std::isfinite(RunSubsetProgram(tasks, now_s, gap_s, mid).free_s.back()) ? hi : lo) = mid;
  }
  s.lower_bound_s = lo;
  // The program's order, or due order where it reaches the bound too and
  // puts the tasks closer to their times.
  const SubsetProgram p = RunSubsetProgram(tasks, now_s, gap_s, hi);
  s.tasks = StartsForOrder(OrderOf(p, tasks), now_s, gap_s, hi);
  Measure(&s);
  if (LargestErrorForOrder(by_due, now_s, gap_s) <= hi + kSlackS) {
    ExactSchedule due;
    due.tasks = StartsForOrder(by_due, now_s, gap_s, hi);
    Measure(&due);
    if (due.sum_error_s < s.sum_error_s - kSlackS) s.tasks = std::move(due.tasks), Measure(&s);
  }
  return s;
}

double PackingBound(const std::vector<PendingTask>& tasks, double gap_s) {
  double bound = 0;
  for (const PendingTask& first : tasks) {
    for (const PendingTask& last : tasks) {
      const double lo = OnTimeStart(first), hi = OnTimeStart(last);
      if (hi < lo) continue;
      double total = 0, longest = 0;
      for (const PendingTask& t : tasks) {
        const double a = OnTimeStart(t);
        if (a < lo || a > hi) continue;
        total += t.duration_s + gap_s;
        longest = std::max(longest, t.duration_s + gap_s);
      }
      bound = std::max(bound, 0.5 * (total - longest - (hi - lo)));
    }
  }
  return bound;
}

}  // namespace spatula::trials
