#include "trials/exact_schedule.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

namespace spatula::trials {
namespace {

// The bisection stops this close to the optimum, plus rounding, s.
constexpr double kTolS = 2 * kExactScheduleToleranceS;
constexpr double kGapS = 0.5;

PendingTask Task(int burger, double due_s, double duration_s, double lead_s = 1.2) {
  PendingTask t;
  t.burger = burger;
  t.due_s = due_s;
  t.lead_s = lead_s;
  t.duration_s = duration_s;
  return t;
}

// A schedule starts nothing before now and never overlaps two tasks.
void ExpectFeasible(const std::vector<ScheduledTask>& s, double now_s) {
  for (size_t i = 0; i < s.size(); ++i) {
    EXPECT_GE(s[i].start_s, now_s - 1e-9) << i;
    if (i > 0) {
      EXPECT_GE(s[i].start_s, s[i - 1].start_s + s[i - 1].duration_s + kGapS - 1e-9) << i;
    }
  }
}

double Largest(const std::vector<ScheduledTask>& s) {
  double e = 0;
  for (const ScheduledTask& t : s) e = std::max(e, std::abs(t.error_s()));
  return e;
}

double Sum(const std::vector<ScheduledTask>& s) {
  double e = 0;
  for (const ScheduledTask& t : s) e += std::abs(t.error_s());
  return e;
}

TEST(ExactScheduleTest, TwoDueAtOnceFourSecondsApartSplitTwoSecondsEach) {
  // 3.5 s of motion + 0.5 s pause: the arm serves one every 4 s.
  const ExactSchedule s = ScheduleExact({Task(0, 100, 3.5), Task(1, 100, 3.5)}, 0, kGapS);
  ASSERT_TRUE(s.ok);
  ASSERT_EQ(s.tasks.size(), 2u);
  EXPECT_NEAR(s.tasks[0].error_s(), -2.0, kTolS);
  EXPECT_NEAR(s.tasks[1].error_s(), 2.0, kTolS);
  EXPECT_NEAR(s.largest_error_s, 2.0, kTolS);
  EXPECT_NEAR(s.lower_bound_s, 2.0, kTolS);
  EXPECT_NEAR(PackingBound({Task(0, 100, 3.5), Task(1, 100, 3.5)}, kGapS), 2.0, 1e-12);
}

TEST(ExactScheduleTest, ATaskWithSlackIsOnTime) {
  // b0, b1 packed around 100 s; b2 alone at 200 s is on time, not merely
  // within the 2 s bound.
  const ExactSchedule s = ScheduleExact({Task(2, 200, 3.5), Task(0, 100, 3.5), Task(1, 100, 3.5)}, 0, kGapS);
  ASSERT_EQ(s.tasks.size(), 3u);
  EXPECT_EQ(s.tasks[2].burger, 2);
  EXPECT_NEAR(s.tasks[2].error_s(), 0, kTolS);
  EXPECT_NEAR(s.largest_error_s, 2.0, kTolS);
  EXPECT_NEAR(s.sum_error_s, 4.0, 1e-6);
}

TEST(ExactScheduleTest, AShortTaskGoesBetweenWhereDueOrderWouldBeWorse) {
  // Due order (b0 at 10, b1 at 11, b2 at 12) with b0 long: b0 first makes
  // b1 and b2 wait for it. The best order puts the short ones around it.
  const std::vector<PendingTask> tasks{Task(0, 10, 9.5, 0), Task(1, 11, 0.5, 0), Task(2, 12, 0.5, 0)};
  const ExactSchedule s = ScheduleExact(tasks, 0, kGapS);
  EXPECT_LT(s.largest_error_s, LargestErrorForOrder(tasks, 0, kGapS) - 1);
  ExpectFeasible(s.tasks, 0);
}

TEST(ExactScheduleTest, NothingStartsBeforeNow) {
  // Overdue at 95 s: the first starts now, the second after it.
  const ExactSchedule s = ScheduleExact({Task(0, 90, 4.0), Task(1, 92, 4.0)}, 95, kGapS);
  ASSERT_EQ(s.tasks.size(), 2u);
  ExpectFeasible(s.tasks, 95);
  EXPECT_NEAR(s.tasks[0].start_s, 95, kTolS);
  // Order b0, b1: b0 leaves 95 + 1.2 (6.2 s late), b1 starts 95 + 4.5 and
  // leaves at 100.7 (8.7 s late); b1 first would leave b0 10.7 s late.
  EXPECT_EQ(s.tasks[0].burger, 0);
  EXPECT_NEAR(s.largest_error_s, 8.7, kTolS);
}

TEST(ExactScheduleTest, MoreThanTwelveTasksAreNotTaken) {
  std::vector<PendingTask> tasks;
  for (int k = 0; k <= kMaxExactTasks; ++k) tasks.push_back(Task(k, 10.0 * k, 3.5));
  EXPECT_FALSE(ScheduleExact(tasks, 0, kGapS).ok);
  tasks.pop_back();
  EXPECT_TRUE(ScheduleExact(tasks, 0, kGapS).ok);
}

// Random rushes: patties due within a few seconds of each other, durations
// of flips and transfers.
std::vector<PendingTask> RandomRush(std::mt19937* rng, int n) {
  std::uniform_real_distribution<double> due(20, 20 + 3.0 * n), duration(2.5, 5.0), lead(0.8, 1.6);
  std::vector<PendingTask> tasks;
  for (int k = 0; k < n; ++k) tasks.push_back(Task(k, due(*rng), duration(*rng), lead(*rng)));
  return tasks;
}

TEST(ExactScheduleTest, MatchesBruteForceOverEveryOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> now(0, 25);
  int beat_due_order = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 2 + trial % 6;  // 2..7
    const std::vector<PendingTask> tasks = RandomRush(&rng, n);
    const double now_s = now(rng);
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    double best = std::numeric_limits<double>::infinity(), due_order = 0;
    bool first = true;
    std::vector<PendingTask> by_due = tasks;
    std::sort(by_due.begin(), by_due.end(), [](const PendingTask& a, const PendingTask& b) {
      return a.due_s - a.lead_s < b.due_s - b.lead_s;
    });
    due_order = LargestErrorForOrder(by_due, now_s, kGapS);
    do {
      std::vector<PendingTask> ordered;
      for (const int i : perm) ordered.push_back(tasks[i]);
      best = std::min(best, LargestErrorForOrder(ordered, now_s, kGapS));
      first = false;
    } while (std::next_permutation(perm.begin(), perm.end()));
    ASSERT_FALSE(first);
    const ExactSchedule s = ScheduleExact(tasks, now_s, kGapS);
    ASSERT_EQ(static_cast<int>(s.tasks.size()), n);
    ExpectFeasible(s.tasks, now_s);
    EXPECT_NEAR(s.largest_error_s, best, kTolS) << "trial " << trial;
    EXPECT_NEAR(Largest(s.tasks), best, kTolS) << "trial " << trial;
    EXPECT_LE(s.lower_bound_s, best + 1e-12);
    EXPECT_GE(s.lower_bound_s, best - kTolS);
    EXPECT_LE(PackingBound(tasks, kGapS), best + 1e-9) << "trial " << trial;
    if (best < due_order - 0.1) ++beat_due_order;
  }
  // The rushes are tight enough that the order matters in some.
  EXPECT_GT(beat_due_order, 0);
}

TEST(ExactScheduleTest, TheStartsOfAnOrderMinimiseTheSum) {
  // The sum of |error| over starts is convex: no feasible small move of
  // one start, or of a run of consecutive starts together, lowers it.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> step(-0.3, 0.3);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + trial % 6;
    const std::vector<PendingTask> tasks = RandomRush(&rng, n);
    const double now_s = 10;
    const double bound = LargestErrorForOrder(tasks, now_s, kGapS) + 0.5 * (trial % 3);
    const std::vector<ScheduledTask> s = StartsForOrder(tasks, now_s, kGapS, bound);
    ExpectFeasible(s, now_s);
    EXPECT_LE(Largest(s), bound + 1e-6);
    const double sum = Sum(s);
    for (int b = 0; b < n; ++b) {
      for (int e = b; e < n; ++e) {
        for (int k = 0; k < 8; ++k) {
          std::vector<ScheduledTask> moved = s;
          const double d = step(rng);
          for (int i = b; i <= e; ++i) moved[i].start_s += d;
          bool feasible = Largest(moved) <= bound + 1e-6 && moved[0].start_s >= now_s - 1e-9;
          for (int i = 1; i < n; ++i) {
            feasible = feasible && moved[i].start_s >= moved[i - 1].start_s + moved[i - 1].duration_s + kGapS - 1e-9;
          }
          if (feasible) {
            EXPECT_GE(Sum(moved), sum - 1e-6) << "trial " << trial << " run " << b << ".." << e;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace spatula::trials
