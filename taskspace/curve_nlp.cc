#include "taskspace/curve_nlp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlopt.hpp>

namespace spatula::taskspace {
namespace {

// Samples of the effort integral (trapezoid): enough for a quintic.
constexpr int kEffortSamples = 24;

struct Evaluation {
  double cost = std::numeric_limits<double>::infinity();
  std::vector<CurveRow> rows;
  double worst = std::numeric_limits<double>::infinity();  // max value / scale
};

Evaluation Evaluate(const CurveNlp& nlp, const std::vector<double>& x) {
  Evaluation e;
  const double T = x[0];
  const BladePath path = nlp.make_path(x);
  double effort = 0;
  for (int k = 0; k <= kEffortSamples; ++k) {
    const double t = T * k / kEffortSamples;
    const planner::SiteMotion<double> m = BladeMotionAt(path, T, t);
    const double w = (k == 0 || k == kEffortSamples) ? 0.5 : 1.0;
    effort += w * (m.a_WS.squaredNorm() + nlp.lever_m * nlp.lever_m * m.alpha_WS.squaredNorm());
  }
  e.cost = T + nlp.effort_weight * effort * T / kEffortSamples;
  nlp.rows(x, path, T, &e.rows);
  e.worst = -std::numeric_limits<double>::infinity();
  for (const CurveRow& r : e.rows) e.worst = std::max(e.worst, r.value / r.scale);
  return e;
}

struct Context {
  const CurveNlp* nlp;
  int evaluations = 0;
};

// Forward-difference step of the polish's gradients, as a share of each
// variable's range.
constexpr double kGradientStep = 1e-6;

double CostAt(const CurveNlp& nlp, const std::vector<double>& x) {
  return Evaluate(nlp, x).cost;
}

void ScaledRows(const CurveNlp& nlp, const std::vector<double>& x, unsigned m, double* result) {
  std::vector<CurveRow> rows;
  nlp.rows(x, nlp.make_path(x), x[0], &rows);
  for (unsigned i = 0; i < m; ++i) result[i] = i < rows.size() ? rows[i].value / rows[i].scale : 0.0;
}

double Objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  ++c->evaluations;
  std::vector<double> xs(x, x + n);
  const double f = CostAt(*c->nlp, xs);
  if (grad != nullptr) {
    for (unsigned i = 0; i < n; ++i) {
      const double h = kGradientStep * (c->nlp->upper[i] - c->nlp->lower[i]);
      xs[i] += h;
      grad[i] = (CostAt(*c->nlp, xs) - f) / h;
      xs[i] = x[i];
    }
  }
  return f;
}

void Constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const auto* c = static_cast<const Context*>(data);
  std::vector<double> xs(x, x + n);
  ScaledRows(*c->nlp, xs, m, result);
  if (grad != nullptr) {
    std::vector<double> shifted(m);
    for (unsigned i = 0; i < n; ++i) {
      const double h = kGradientStep * (c->nlp->upper[i] - c->nlp->lower[i]);
      xs[i] += h;
      ScaledRows(*c->nlp, xs, m, shifted.data());
      for (unsigned r = 0; r < m; ++r) grad[r * n + i] = (shifted[r] - result[r]) / h;
      xs[i] = x[i];
    }
  }
}

// One run of `algorithm` from `start`; returns the point it ended at.
std::vector<double> Run(nlopt::algorithm algorithm, const CurveNlp& nlp, std::vector<double> start, int rows,
                        Context* context) {
  const unsigned n = static_cast<unsigned>(start.size());
  nlopt::opt opt(algorithm, n);
  opt.set_lower_bounds(nlp.lower);
  opt.set_upper_bounds(nlp.upper);
  opt.set_min_objective(Objective, context);
  if (rows > 0) {
    opt.add_inequality_mconstraint(Constraints, context, std::vector<double>(rows, 0.0));
  }
  std::vector<double> step(n);
  for (unsigned i = 0; i < n; ++i) step[i] = std::max(1e-3, 0.1 * (nlp.upper[i] - nlp.lower[i]));
  opt.set_initial_step(step);
  opt.set_xtol_rel(1e-4);
  opt.set_maxeval(nlp.max_evaluations);
  double f = 0;
  try {
    opt.optimize(start, f);
  } catch (const std::exception&) {
    // NLopt stops on round-off; the last point is still a candidate.
  }
  return start;
}

}  // namespace

CurveSolution SolveCurveNlp(const CurveNlp& nlp) {
  const auto t0 = std::chrono::steady_clock::now();
  CurveSolution out;
  Context context{&nlp};
  const int rows = static_cast<int>(Evaluate(nlp, nlp.x0).rows.size());
  // Starts: x0, then x0 with T at the middle and at the top of its range.
  std::vector<std::vector<double>> starts = {nlp.x0, nlp.x0, nlp.x0};
  starts[1][0] = 0.5 * (nlp.lower[0] + nlp.upper[0]);
  starts[2][0] = nlp.upper[0];
  starts.insert(starts.end(), nlp.more_starts.begin(), nlp.more_starts.end());
  Evaluation best;
  std::vector<double> best_x = nlp.x0;
  for (const std::vector<double>& start : starts) {
    std::vector<double> x = Run(nlopt::LN_COBYLA, nlp, start, rows, &context);
    Evaluation e = Evaluate(nlp, x);
    // COBYLA closes in on the feasible set slowly; SLSQP on forward
    // differences finishes the job from where it stopped.
    if (e.worst > nlp.feasibility_tolerance && nlp.polish) {
      const std::vector<double> polished = Run(nlopt::LD_SLSQP, nlp, x, rows, &context);
      const Evaluation p = Evaluate(nlp, polished);
      if (p.worst < e.worst) {
        x = polished;
        e = p;
      }
    }
    const bool feasible = e.worst <= nlp.feasibility_tolerance;
    const bool best_feasible = best.worst <= nlp.feasibility_tolerance;
    if ((feasible && (!best_feasible || e.cost < best.cost)) || (!feasible && !best_feasible && e.worst < best.worst)) {
      best = e;
      best_x = x;
    }
    if (feasible) break;
  }
  out.x = best_x;
  out.T_s = best_x[0];
  out.path = nlp.make_path(best_x);
  out.cost = best.cost;
  out.evaluations = context.evaluations;
  out.success = best.worst <= nlp.feasibility_tolerance;
  if (!out.success) {
    const CurveRow* worst = &best.rows.front();
    for (const CurveRow& r : best.rows) {
      if (r.value / r.scale > worst->value / worst->scale) worst = &r;
    }
    out.message = fmt::format("no blade curve meets the {} at t = {:.3f} s of T = {:.3f} s (violated by {:.3g}, {:.3g} of its scale)",
                              worst->name, worst->t_s, out.T_s, worst->value, worst->value / worst->scale);
  }
  out.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void AppendUniformStarts(int count, uint64_t seed, CurveNlp* nlp) {
  uint64_t state = seed;
  auto next_unit = [&state]() {  // SplitMix64, then the top 53 bits as a double in [0, 1)
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  for (int k = 0; k < count; ++k) {
    std::vector<double> x(nlp->lower.size());
    for (size_t i = 0; i < x.size(); ++i) x[i] = nlp->lower[i] + next_unit() * (nlp->upper[i] - nlp->lower[i]);
    nlp->more_starts.push_back(std::move(x));
  }
}

void AddSiteLimitRows(const BladePath& path, double T_s, int samples, double speed_limit_m_s,
                      double accel_limit_m_s2, const Eigen::Vector3d& lower_m, const Eigen::Vector3d& upper_m,
                      std::vector<CurveRow>* rows) {
  for (int k = 0; k <= samples; ++k) {
    const double t = T_s * k / samples;
    const planner::SiteMotion<double> m = BladeMotionAt(path, T_s, t);
    rows->push_back({"site speed limit (Constraint 1)", m.v_WS.norm() - speed_limit_m_s, speed_limit_m_s, t});
    rows->push_back({"site acceleration limit (Constraint 1)", m.a_WS.norm() - accel_limit_m_s2, accel_limit_m_s2, t});
    for (int i = 0; i < 3; ++i) {
      rows->push_back({"workspace box (Constraint 1)", lower_m[i] - m.p_WS[i], 0.01, t});
      rows->push_back({"workspace box (Constraint 1)", m.p_WS[i] - upper_m[i], 0.01, t});
    }
  }
}

}  // namespace spatula::taskspace
