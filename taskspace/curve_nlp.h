#pragma once

// The small NLP of one task-space sub-behaviour: a few variables (the
// duration T first, then the path's shape parameters), a cost of time plus
// the blade's effort, and the task constraints sampled along the curve.
//
// Why NLopt's COBYLA and not Ipopt: the problem has one to eleven
// variables and a few hundred cheap constraint rows whose derivatives would
// have to be taken through the path's finite differences; a derivative-free
// method with inequality constraints solves it in tens to a thousand
// evaluations (well under 0.5 s for the flip, under 0.02 s for the others)
// with no derivative code to get wrong. Where it stalls short of the
// feasible set, SLSQP on forward differences polishes its point. Ipopt pays
// off for the collocation's thousands of variables, not here.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "taskspace/blade_curve.h"

namespace spatula::taskspace {

/// One constraint row at a candidate curve: it holds when value <= 0.
/// `scale` (in the value's unit, > 0) is what counts as a violation of 1 to
/// the solver, so that rows in m/s^2 and in m weigh alike.
struct CurveRow {
  const char* name;  ///< a literal naming the task constraint ("friction cone at the patty")
  double value;
  double scale;
  double t_s;  ///< where along the curve it is taken, s
};

/// The rows of the task constraints at variables `x`, for `path` walked in T.
using CurveRows = std::function<void(const std::vector<double>& x, const BladePath& path, double T_s,
                                     std::vector<CurveRow>* rows)>;

/// One sub-behaviour's NLP: minimise T + effort_weight * int (|a|^2 +
/// (l |alpha|)^2) dt over x in [lower, upper] subject to every row <= 0.
struct CurveNlp {
  std::string name;                    ///< the sub-behaviour (go_to, scoop, ...)
  std::vector<double> x0;              ///< start; x[0] is T, s
  /// Further starts, tried in order after x0 while none has met every row.
  std::vector<std::vector<double>> more_starts;
  std::vector<double> lower, upper;    ///< bounds, the same size
  std::function<BladePath(const std::vector<double>& x)> make_path;
  CurveRows rows;
  /// Seconds per (m/s^2)^2 s of effort: a 0.5 m straight move then takes
  /// about 1 s, as the collocation's go_to does.
  double effort_weight = 0.013;
  /// Blade length that turns angular acceleration into linear, m.
  double lever_m = 0.15;
  /// A row counts as held up to this share of its scale.
  double feasibility_tolerance = 1e-2;
  int max_evaluations = 600;
  /// The longest duration the curve may be stretched to when its joint
  /// trajectory breaks a speed, acceleration or torque limit, s
  /// (taskspace/retiming.h); 0: the task pins the duration and the curve is
  /// never retimed.
  double max_retimed_T_s = 3.0;
  /// When COBYLA ends infeasible, polish its point with SLSQP on
  /// forward-difference gradients.
  bool polish = true;
};

/// The NLP's answer: the best x found, the curve it makes, and, when no start
/// met every row, the worst row.
struct CurveSolution {
  bool success = false;
  std::vector<double> x;
  double T_s = 0;
  BladePath path;
  double cost = 0;
  int evaluations = 0;
  double solve_time_s = 0;
  std::string message;  ///< on failure: the worst row, its value and where
};

/// Solves `nlp` with COBYLA (and the SLSQP polish) from x0 and, while the answer is infeasible,
/// from x0 with T at the middle and the top of its range, then from
/// more_starts.
CurveSolution SolveCurveNlp(const CurveNlp& nlp);

/// Appends `count` starts to nlp->more_starts, each drawn uniformly within
/// [lower, upper] from a SplitMix64 stream seeded with `seed`: the same
/// starts on every machine and every call, so plans stay deterministic.
void AppendUniformStarts(int count, uint64_t seed, CurveNlp* nlp);

/// The standard rows every sub-behaviour keeps (Constraint 1): at `samples`
/// times in [0, T], the site's speed and acceleration under their limits and
/// the site inside the workspace box [lower, upper] (m, world).
void AddSiteLimitRows(const BladePath& path, double T_s, int samples, double speed_limit_m_s,
                      double accel_limit_m_s2, const Eigen::Vector3d& lower_m, const Eigen::Vector3d& upper_m,
                      std::vector<CurveRow>* rows);

}  // namespace spatula::taskspace
