#include "planner/ipopt_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include <unistd.h>

#include <IpIpoptApplication.hpp>
#include <IpRegOptions.hpp>
#include <IpTNLP.hpp>

#include "common/demand.h"
#include "planner/dense_kkt.h"

namespace spatula::planner {
namespace {

using Ipopt::Index;
using Ipopt::Number;

const char* StatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop (wall time)";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown";
}

// The TNLP view of a segment transcription.
class SegmentTnlp : public Ipopt::TNLP {
 public:
  SegmentTnlp(SegmentTranscription* nlp, const NodeTrajectory& guess, const Multipliers* warm, double max_wall_time_s)
      : nlp_(nlp), warm_(warm), max_wall_time_s_(max_wall_time_s), start_(std::chrono::steady_clock::now()) {
    x0_.resize(nlp->num_vars());
    nlp->Pack(guess, x0_.data());
    x_final_ = x0_;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = nlp_->num_vars();
    m = nlp_->num_constraints();
    nnz_jac = nlp_->jacobian_nonzeros();
    nnz_h = nlp_->hessian_nonzeros();
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    nlp_->VariableBounds(x_l, x_u);
    nlp_->ConstraintBounds(g_l, g_u);
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index,
                          bool init_lambda, Number* lambda) override {
    // Multipliers are asked for only with warm_start_init_point, which only a
    // warm solve sets.
    SPATULA_DEMAND(init_x && ((!init_z && !init_lambda) || warm_ != nullptr));
    std::copy(x0_.begin(), x0_.end(), x);
    if (init_z) {
      std::copy(warm_->z_L.begin(), warm_->z_L.end(), z_L);
      std::copy(warm_->z_U.begin(), warm_->z_U.end(), z_U);
    }
    if (init_lambda) std::copy(warm_->lambda.begin(), warm_->lambda.end(), lambda);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = nlp_->Cost(x);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    nlp_->CostGradient(x, grad);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    nlp_->Constraints(x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      nlp_->JacobianStructure(rows, cols);
    } else {
      nlp_->JacobianValues(x, values);
    }
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number sigma, Index, const Number* lambda, bool,
              Index, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      nlp_->HessianStructure(rows, cols);
    } else {
      nlp_->HessianValues(x, sigma, lambda, values);
    }
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (mode == Ipopt::RestorationPhaseMode) ++restoration_iterations_;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return elapsed < max_wall_time_s_;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda, Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_final_.assign(x, x + n);
    multipliers_.z_L.assign(z_L, z_L + n);
    multipliers_.z_U.assign(z_U, z_U + n);
    multipliers_.lambda.assign(lambda, lambda + m);
    cost_ = obj;
  }

  const std::vector<double>& x_final() const { return x_final_; }
  const Multipliers& multipliers() const { return multipliers_; }
  double cost() const { return cost_; }
  int iterations() const { return iterations_; }
  int restoration_iterations() const { return restoration_iterations_; }

 private:
  SegmentTranscription* nlp_;
  const Multipliers* warm_;
  double max_wall_time_s_;
  std::chrono::steady_clock::time_point start_;
  std::vector<double> x0_, x_final_;
  Multipliers multipliers_;
  double cost_ = 0;
  int iterations_ = 0;
  int restoration_iterations_ = 0;
};

// Sets each (name, value) by the type Ipopt registered for the name.
bool ApplyExtraOptions(const Ipopt::SmartPtr<Ipopt::IpoptApplication>& app,
                       const std::vector<std::pair<std::string, std::string>>& extra, std::string* error) {
  for (const auto& [name, text] : extra) {
    const Ipopt::SmartPtr<const Ipopt::RegisteredOption> option = app->RegOptions()->GetOption(name);
    if (!Ipopt::IsValid(option)) {
      *error = "Ipopt option " + name + " does not exist";
      return false;
    }
    bool ok = false;
    std::ostringstream expected;
    char* end = nullptr;
    switch (option->Type()) {
      case Ipopt::OT_Number: {
        const double v = std::strtod(text.c_str(), &end);
        ok = end != text.c_str() && *end == '\0' && option->IsValidNumberSetting(v) &&
             app->Options()->SetNumericValue(name, v);
        expected << "a number";
        if (option->HasLower()) expected << (option->LowerStrict() ? " > " : " >= ") << option->LowerNumber();
        if (option->HasUpper()) expected << (option->UpperStrict() ? " < " : " <= ") << option->UpperNumber();
        break;
      }
      case Ipopt::OT_Integer: {
        const long v = std::strtol(text.c_str(), &end, 10);
        ok = end != text.c_str() && *end == '\0' && option->IsValidIntegerSetting(static_cast<int>(v)) &&
             app->Options()->SetIntegerValue(name, static_cast<int>(v));
        expected << "an integer";
        if (option->HasLower()) expected << " >= " << option->LowerInteger();
        if (option->HasUpper()) expected << " <= " << option->UpperInteger();
        break;
      }
      default: {
        ok = option->IsValidStringSetting(text) && app->Options()->SetStringValue(name, text);
        expected << "one of";
        const auto settings = option->GetValidStrings();
        for (size_t k = 0; k < settings.size(); ++k) expected << (k ? ", " : " ") << settings[k].value_;
        break;
      }
    }
    if (!ok) {
      *error = "Ipopt option " + name + " = '" + text + "' is not valid; allowed: " + expected.str();
      return false;
    }
  }
  return true;
}

}  // namespace

const char* LinearSolverName(LinearSolver s) {
  switch (s) {
    case LinearSolver::kMumps: return "mumps";
    case LinearSolver::kDense: return "dense";
    case LinearSolver::kAuto: return "auto";
  }
  return "?";
}

bool ParseLinearSolver(const std::string& name, LinearSolver* out) {
  for (LinearSolver s : {LinearSolver::kMumps, LinearSolver::kDense, LinearSolver::kAuto}) {
    if (name == LinearSolverName(s)) {
      *out = s;
      return true;
    }
  }
  return false;
}

bool UsesDenseKkt(const SolverOptions& options, int num_vars) {
  switch (options.linear_solver) {
    case LinearSolver::kDense: return true;
    case LinearSolver::kAuto: return DenseKktAvailable() && num_vars <= kDenseKktMaxVars;
    case LinearSolver::kMumps: return false;
  }
  return false;
}

bool SolverOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (max_iterations < 1) msg << "max_iterations = " << max_iterations << " must be >= 1";
  else if (!(tolerance > 0)) msg << "tolerance = " << tolerance << " must be > 0";
  else if (!(constraint_tolerance > 0)) msg << "constraint_tolerance = " << constraint_tolerance << " must be > 0";
  else if (!(max_wall_time_s > 0)) msg << "max_wall_time_s = " << max_wall_time_s << " must be > 0";
  else if (print_level < 0 || print_level > 12) msg << "print_level = " << print_level << " must be in [0, 12]";
  else if (!(screen_distance >= 0) || !std::isfinite(screen_distance)) {
    msg << "screen_distance = " << screen_distance << " must be finite and >= 0";
  }
  else if (linear_solver == LinearSolver::kDense && !DenseKktAvailable()) {
    msg << "linear_solver = dense is not in this build (it needs Ipopt 3.11.9's headers)";
  }
  *error = msg.str();
  return error->empty();
}

std::vector<std::pair<std::string, std::string>> BaseIpoptOptions(const SolverOptions& options) {
  // Numbers as text that reads back to the same double.
  auto number = [](double v) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.17g", v);
    return std::string(text);
  };
  return {
      {"print_level", std::to_string(options.print_level)},
      {"sb", "yes"},  // no banner
      {"max_iter", std::to_string(options.max_iterations)},
      {"tol", number(options.tolerance)},
      {"constr_viol_tol", number(options.constraint_tolerance)},
      {"linear_solver", "mumps"},
      {"mumps_pivot_order", "0"},  // AMD: a little faster on this structure
      {"hessian_approximation", "exact"},
      {"mu_strategy", "adaptive"},
  };
}

std::vector<std::pair<std::string, std::string>> WarmStartIpoptOptions() {
  return {
      {"warm_start_init_point", "yes"},
      {"mu_init", "1e-5"},
      {"warm_start_bound_push", "1e-6"},
      {"warm_start_bound_frac", "1e-6"},
      {"warm_start_slack_bound_push", "1e-6"},
      {"warm_start_slack_bound_frac", "1e-6"},
      {"warm_start_mult_bound_push", "1e-6"},
  };
}

bool ValidateIpoptOptions(const std::vector<std::pair<std::string, std::string>>& ipopt, std::string* error) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  return ApplyExtraOptions(app, ipopt, error);
}

double MaxViolation(SegmentTranscription* nlp, const double* x, std::string* group, int* node) {
  const int m = nlp->num_constraints();
  std::vector<double> g(m), lo(m), hi(m);
  nlp->Constraints(x, g.data());
  nlp->ConstraintBounds(lo.data(), hi.data());
  double worst = 0;
  int worst_row = -1;
  for (int r = 0; r < m; ++r) {
    const double v = std::max({lo[r] - g[r], g[r] - hi[r], 0.0});
    if (v > worst || !std::isfinite(g[r])) {
      worst = std::isfinite(g[r]) ? v : INFINITY;
      worst_row = r;
    }
  }
  if (worst_row >= 0) {
    if (group) *group = nlp->row_info()[worst_row].group;
    if (node) *node = nlp->row_info()[worst_row].node;
  }
  return worst;
}

namespace {

// A transcription's rows `rows` (ascending) alone: what Ipopt sees of a
// screened problem. The Hessian keeps the full structure; the rows left out
// enter it with zero multipliers.
class RowSubset final : public SegmentTranscription {
 public:
  RowSubset(SegmentTranscription* full, std::vector<int> rows) : full_(full), rows_(std::move(rows)) {
    std::vector<int> position(full_->num_constraints(), -1);
    for (int k = 0; k < static_cast<int>(rows_.size()); ++k) position[rows_[k]] = k;
    std::vector<int> jr(full_->jacobian_nonzeros()), jc(full_->jacobian_nonzeros());
    full_->JacobianStructure(jr.data(), jc.data());
    for (int nz = 0; nz < static_cast<int>(jr.size()); ++nz) {
      if (position[jr[nz]] < 0) continue;
      nonzeros_.push_back(nz);
      jac_rows_.push_back(position[jr[nz]]);
      jac_cols_.push_back(jc[nz]);
    }
    for (int r : rows_) info_.push_back(full_->row_info()[r]);
    g_full_.resize(full_->num_constraints());
    jac_full_.resize(full_->jacobian_nonzeros());
    lambda_full_.assign(full_->num_constraints(), 0.0);
  }
  int num_vars() const override { return full_->num_vars(); }
  int num_constraints() const override { return static_cast<int>(rows_.size()); }
  int jacobian_nonzeros() const override { return static_cast<int>(nonzeros_.size()); }
  int hessian_nonzeros() const override { return full_->hessian_nonzeros(); }
  const SegmentSpec& spec() const override { return full_->spec(); }
  const std::vector<RowInfo>& row_info() const override { return info_; }
  void VariableBounds(double* lo, double* hi) const override { full_->VariableBounds(lo, hi); }
  void ConstraintBounds(double* lo, double* hi) const override {
    std::vector<double> l(full_->num_constraints()), h(full_->num_constraints());
    full_->ConstraintBounds(l.data(), h.data());
    for (int k = 0; k < num_constraints(); ++k) {
      lo[k] = l[rows_[k]];
      hi[k] = h[rows_[k]];
    }
  }
  void JacobianStructure(int* rows, int* cols) const override {
    std::copy(jac_rows_.begin(), jac_rows_.end(), rows);
    std::copy(jac_cols_.begin(), jac_cols_.end(), cols);
  }
  void HessianStructure(int* rows, int* cols) const override { full_->HessianStructure(rows, cols); }
  double Cost(const double* x) override { return full_->Cost(x); }
  void CostGradient(const double* x, double* grad) override { full_->CostGradient(x, grad); }
  void Constraints(const double* x, double* g) override {
    full_->Constraints(x, g_full_.data());
    for (int k = 0; k < num_constraints(); ++k) g[k] = g_full_[rows_[k]];
  }
  void JacobianValues(const double* x, double* values) override {
    full_->JacobianValues(x, jac_full_.data());
    for (int k = 0; k < jacobian_nonzeros(); ++k) values[k] = jac_full_[nonzeros_[k]];
  }
  void HessianValues(const double* x, double sigma, const double* lambda, double* values) override {
    for (int k = 0; k < num_constraints(); ++k) lambda_full_[rows_[k]] = lambda[k];
    full_->HessianValues(x, sigma, lambda_full_.data(), values);
  }
  void Pack(const NodeTrajectory& traj, double* x) const override { full_->Pack(traj, x); }
  NodeTrajectory Unpack(const double* x) override { return full_->Unpack(x); }
  std::vector<std::pair<std::string, std::string>> IpoptOptions() const override { return full_->IpoptOptions(); }

 private:
  SegmentTranscription* full_;
  std::vector<int> rows_;
  std::vector<int> nonzeros_, jac_rows_, jac_cols_;
  std::vector<RowInfo> info_;
  std::vector<double> g_full_, jac_full_, lambda_full_;
};

SolveResult SolveOnce(SegmentTranscription* nlp, const NodeTrajectory& guess, const SolverOptions& options,
                      const Multipliers* warm);

// The rows a screened solve from `x` keeps: every equality row, every row
// with a multiplier in `warm`, every row at node 0, and the inequality rows
// within `distance` of a bound to first order (slack / |gradient row|;
// violated rows have none). Node 0's position and velocity are the previous
// segment's end, so its rows depend on the start acceleration alone, which a
// solve moves far from an IK guess: screened by distance, the flip's cone at
// node 0 could be left out, end outside its bound, and cost the re-check a
// second solve of tens of iterations.
std::vector<int> ScreenRows(SegmentTranscription* nlp, const double* x, double distance,
                            const Multipliers* warm) {
  const int m = nlp->num_constraints();
  std::vector<double> g(m), lo(m), hi(m), values(nlp->jacobian_nonzeros()), norm2(m, 0.0);
  std::vector<int> jr(nlp->jacobian_nonzeros()), jc(nlp->jacobian_nonzeros());
  nlp->Constraints(x, g.data());
  nlp->ConstraintBounds(lo.data(), hi.data());
  nlp->JacobianStructure(jr.data(), jc.data());
  nlp->JacobianValues(x, values.data());
  for (size_t nz = 0; nz < values.size(); ++nz) norm2[jr[nz]] += values[nz] * values[nz];
  const std::vector<RowInfo>& rows_info = nlp->row_info();
  std::vector<int> rows;
  for (int r = 0; r < m; ++r) {
    const double slack = std::min(g[r] - lo[r], hi[r] - g[r]);
    const bool keep = lo[r] == hi[r] || !(slack > distance * std::sqrt(norm2[r])) || rows_info[r].node == 0 ||
                      (warm != nullptr && warm->lambda[r] != 0.0 && std::abs(warm->lambda[r]) > 1e-8);
    if (keep) rows.push_back(r);
  }
  return rows;
}

Multipliers Gather(const Multipliers& full, const std::vector<int>& rows) {
  Multipliers sub;
  sub.z_L = full.z_L;
  sub.z_U = full.z_U;
  for (int r : rows) sub.lambda.push_back(full.lambda[r]);
  return sub;
}

Multipliers Scatter(const Multipliers& sub, const std::vector<int>& rows, int num_constraints) {
  Multipliers full;
  full.z_L = sub.z_L;
  full.z_U = sub.z_U;
  full.lambda.assign(num_constraints, 0.0);
  for (size_t k = 0; k < rows.size(); ++k) full.lambda[rows[k]] = sub.lambda[k];
  return full;
}

// The margin Ipopt keeps x0 off its variable bounds, push and frac:
// (warm_start_)bound_push and (warm_start_)bound_frac as SolveOnce sets them,
// Ipopt's defaults overridden by our options, the transcription's, the warm
// start's and options.ipopt, in that order (0 where one is not a number).
std::pair<double, double> BoundPush(SegmentTranscription* nlp, const SolverOptions& options, bool warm) {
  double push = warm ? 1e-3 : 1e-2, frac = push;  // Ipopt's defaults
  const std::string prefix = warm ? "warm_start_" : "";
  using Options = std::vector<std::pair<std::string, std::string>>;
  const Options base = BaseIpoptOptions(options), own = nlp->IpoptOptions();
  const Options warm_options = warm ? WarmStartIpoptOptions() : Options{};
  for (const auto* layer : {&base, &own, &warm_options, &options.ipopt}) {
    for (const auto& [name, value] : *layer) {
      if (name != prefix + "bound_push" && name != prefix + "bound_frac") continue;
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      const double set = end != value.c_str() && *end == '\0' && std::isfinite(v) ? v : 0.0;
      (name == prefix + "bound_push" ? push : frac) = set;
    }
  }
  return {push, frac};
}

// Moves x off its variable bounds (fixed variables aside) by Ipopt's margin,
// min(push max(1, |bound|), frac (hi - lo)), from the bounds themselves
// rather than from Ipopt's relaxed ones (1e-8 further out), so Ipopt's own
// push leaves x where it is: it then starts where the row screening
// evaluated, and the transcription's cached derivatives serve its first
// iterate. Whether anything moved.
bool PushOffBounds(SegmentTranscription* nlp, std::pair<double, double> push_frac, std::vector<double>* x) {
  const auto [push, frac] = push_frac;
  if (!(push > 0) || !(frac > 0) || push >= 0.5 || frac >= 0.5) return false;  // Ipopt's ranges: (0, 0.5]
  const int n = nlp->num_vars();
  std::vector<double> lo(n), hi(n);
  nlp->VariableBounds(lo.data(), hi.data());
  bool moved = false;
  for (int k = 0; k < n; ++k) {
    if (!(lo[k] < hi[k])) continue;
    const double range = hi[k] - lo[k];
    const double margin_lo = std::min(push * std::max(1.0, std::abs(lo[k])), frac * range);
    const double margin_hi = std::min(push * std::max(1.0, std::abs(hi[k])), frac * range);
    const double v = std::clamp((*x)[k], lo[k] + margin_lo, hi[k] - margin_hi);
    if (v != (*x)[k]) {
      (*x)[k] = v;
      moved = true;
    }
  }
  return moved;
}

}  // namespace

SolveResult SolveSegment(SegmentTranscription* nlp, const NodeTrajectory& guess, const SolverOptions& options,
                         const Multipliers* warm) {
  if (!options.screen_rows || options.derivative_test) return SolveOnce(nlp, guess, options, warm);
  if (warm != nullptr && !warm->Fits(nlp->num_vars(), nlp->num_constraints())) warm = nullptr;
  const int m = nlp->num_constraints();
  std::vector<double> x(nlp->num_vars());
  nlp->Pack(guess, x.data());
  NodeTrajectory start = guess;
  if (PushOffBounds(nlp, BoundPush(nlp, options, warm != nullptr), &x)) start = nlp->Unpack(x.data());
  std::vector<int> rows = ScreenRows(nlp, x.data(), options.screen_distance, warm);
  std::vector<double> g(m), lo(m), hi(m);
  nlp->ConstraintBounds(lo.data(), hi.data());
  constexpr int kMaxRounds = 6;
  Multipliers start_multipliers;
  if (warm != nullptr) start_multipliers = *warm;
  double time_s = 0;
  int iterations = 0, restoration_iterations = 0;
  SolveResult result;
  for (int round = 1;; ++round) {
    const bool all_rows = static_cast<int>(rows.size()) == m || round == kMaxRounds;
    if (all_rows && static_cast<int>(rows.size()) != m) {
      rows.resize(m);
      for (int r = 0; r < m; ++r) rows[r] = r;
    }
    RowSubset subset(nlp, rows);
    const Multipliers sub_warm = start_multipliers.empty() ? Multipliers{} : Gather(start_multipliers, rows);
    result = SolveOnce(&subset, start, options, start_multipliers.empty() ? nullptr : &sub_warm);
    time_s += result.solve_time_s;
    iterations += result.iterations;
    restoration_iterations += result.restoration_iterations;
    result.screening_rounds = round;
    result.screened_rows = static_cast<int>(rows.size());
    if (!result.success && !all_rows) {
      // The screened problem failed: the whole problem decides, from the
      // same start.
      rows.resize(m);
      for (int r = 0; r < m; ++r) rows[r] = r;
      continue;
    }
    if (!result.success) break;
    // Every row, at the solution: add the ones the screened solve violated.
    nlp->Pack(result.trajectory, x.data());
    nlp->Constraints(x.data(), g.data());
    std::vector<char> in(m, 0);
    for (int r : rows) in[r] = 1;
    std::vector<int> added;
    for (int r = 0; r < m; ++r) {
      if (!in[r] && !(g[r] >= lo[r] - options.constraint_tolerance && g[r] <= hi[r] + options.constraint_tolerance)) {
        added.push_back(r);
      }
    }
    result.multipliers = Scatter(result.multipliers, rows, m);
    if (added.empty()) break;
    rows.insert(rows.end(), added.begin(), added.end());
    std::sort(rows.begin(), rows.end());
    start = result.trajectory;
    start_multipliers = result.multipliers;
  }
  result.solve_time_s = time_s;
  result.iterations = iterations;
  result.restoration_iterations = restoration_iterations;
  result.warm_started = warm != nullptr;
  if (result.multipliers.lambda.size() != static_cast<size_t>(m)) result.multipliers = Multipliers{};
  nlp->Pack(result.trajectory, x.data());
  result.max_violation = MaxViolation(nlp, x.data(), &result.worst_group, &result.worst_node);
  return result;
}

namespace {

// An IpoptApplication as IpoptApplicationFactory() makes one (a console
// journal, empty options), but with the registry of Ipopt's options made once
// per thread: registering its few hundred options (RegisterAllIpoptOptions)
// for every solve was about 7 % of a warm plan. The registry is only read
// after that.
Ipopt::SmartPtr<Ipopt::IpoptApplication> NewIpoptApplication() {
  thread_local const Ipopt::SmartPtr<Ipopt::RegisteredOptions> registered = IpoptApplicationFactory()->RegOptions();
  Ipopt::SmartPtr<Ipopt::Journalist> journalist = new Ipopt::Journalist();
  journalist->AddFileJournal("console", "stdout", Ipopt::J_ITERSUMMARY)->SetPrintLevel(Ipopt::J_DBG, Ipopt::J_NONE);
  Ipopt::SmartPtr<Ipopt::OptionsList> options = new Ipopt::OptionsList(registered, journalist);
  return new Ipopt::IpoptApplication(registered, options, journalist);
}

SolveResult SolveOnce(SegmentTranscription* nlp, const NodeTrajectory& guess, const SolverOptions& options,
                      const Multipliers* warm) {
  SolveResult result;
  std::string error;
  if (!options.IsValid(&error)) {
    result.message = nlp->spec().name + ": bad solver options: " + error;
    result.trajectory = guess;
    return result;
  }
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = NewIpoptApplication();
  app->RethrowNonIpoptException(false);
  Ipopt::OptionsList& o = *app->Options();
  if (!ApplyExtraOptions(app, BaseIpoptOptions(options), &error) ||
      !ApplyExtraOptions(app, nlp->IpoptOptions(), &error)) {
    result.message = nlp->spec().name + ": " + error;
    result.trajectory = guess;
    return result;
  }
  std::string report_path;
  if (options.derivative_test) {
    o.SetStringValue("derivative_test", options.derivative_test_second_order ? "second-order" : "first-order");
    o.SetNumericValue("derivative_test_perturbation", 1e-7);
    o.SetNumericValue("derivative_test_tol", 1e-4);
    report_path = (std::filesystem::temp_directory_path() /
                   ("spatula_derivative_test_" + std::to_string(::getpid()) + ".txt"))
                      .string();
    o.SetStringValue("output_file", report_path);
    o.SetIntegerValue("file_print_level", 5);
    o.SetIntegerValue("max_iter", 1);
  }
  // A warm start only from multipliers of this problem's sizes, and never
  // under the derivative test.
  if (warm != nullptr && (options.derivative_test || !warm->Fits(nlp->num_vars(), nlp->num_constraints()))) {
    warm = nullptr;
  }
  // From a neighbour's solution: start near the central path's end rather
  // than at mu_init = 0.1, which would undo most of what the guess gives,
  // and keep the guess where it is rather than pushing it off its bounds.
  if (warm != nullptr && !ApplyExtraOptions(app, WarmStartIpoptOptions(), &error)) {
    result.message = nlp->spec().name + ": " + error;
    result.trajectory = guess;
    return result;
  }
  // The dense KKT solver for small NLPs (Ipopt's "custom" linear solver);
  // an explicit linear_solver in options.ipopt, set after this, still wins.
  bool dense = UsesDenseKkt(options, nlp->num_vars());
  if (dense && nlp->num_vars() > kDenseKktMaxVars) {
    result.message = nlp->spec().name + ": linear_solver = dense takes at most " + std::to_string(kDenseKktMaxVars) +
                     " variables, this NLP has " + std::to_string(nlp->num_vars());
    result.trajectory = guess;
    return result;
  }
  if (dense) o.SetStringValue("linear_solver", "custom");
  if (!ApplyExtraOptions(app, options.ipopt, &error)) {
    result.message = nlp->spec().name + ": " + error;
    result.trajectory = guess;
    return result;
  }
  if (dense) {
    std::string chosen;
    o.GetStringValue("linear_solver", chosen, "");
    dense = chosen == "custom";
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.message = nlp->spec().name + ": Ipopt failed to initialise";
    result.trajectory = guess;
    return result;
  }
  Ipopt::SmartPtr<SegmentTnlp> tnlp = new SegmentTnlp(nlp, guess, warm, options.max_wall_time_s);
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::SmartPtr<Ipopt::TNLP> as_tnlp(GetRawPtr(tnlp));
  const Ipopt::ApplicationReturnStatus status =
      dense ? static_cast<Ipopt::ApplicationReturnStatus>(OptimizeWithDenseKkt(*app, GetRawPtr(as_tnlp)))
            : app->OptimizeTNLP(as_tnlp);
  result.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.status = static_cast<int>(status);
  result.status_name = StatusName(status);
  result.success = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  result.iterations = tnlp->iterations();
  result.restoration_iterations = tnlp->restoration_iterations();
  result.cost = tnlp->cost();
  result.trajectory = nlp->Unpack(tnlp->x_final().data());
  result.multipliers = tnlp->multipliers();
  result.warm_started = warm != nullptr;
  result.dense_kkt = dense;
  result.max_violation = MaxViolation(nlp, tnlp->x_final().data(), &result.worst_group, &result.worst_node);
  if (options.derivative_test) {
    std::ifstream in(report_path);
    std::stringstream text;
    text << in.rdbuf();
    result.derivative_test_report = text.str();
    std::remove(report_path.c_str());
    result.derivative_test_passed =
        result.derivative_test_report.find("No errors detected by derivative checker") != std::string::npos;
  }
  std::ostringstream msg;
  msg << nlp->spec().name << ": " << result.status_name << " after " << result.iterations
      << " iterations, " << result.solve_time_s << " s, cost " << result.cost;
  if (!result.success) {
    msg << "; worst violation: " << result.worst_group;
    if (result.worst_node >= 0) msg << " at node " << result.worst_node;
    msg << " violated by " << result.max_violation;
  }
  result.message = msg.str();
  return result;
}

}  // namespace

}  // namespace spatula::planner
