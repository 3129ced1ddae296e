#pragma once

#include <string>
#include <utility>
#include <vector>

#include "planner/segment_nlp.h"

namespace spatula::planner {

/// The linear solver for Ipopt's KKT systems.
enum class LinearSolver {
  kMumps,  ///< MUMPS (sparse), for every NLP
  /// planner/dense_kkt.h: the slacks and inequality multipliers eliminated,
  /// the rest factorised dense by LAPACK. For NLPs of at most
  /// kDenseKktMaxVars variables (the condensed segments).
  kDense,
  /// Dense for NLPs of at most kDenseKktMaxVars variables when the build has
  /// it (planner/dense_kkt.h), MUMPS otherwise: the default.
  kAuto,
};
/// Past this many variables the dense reduced system (n + equality rows,
/// factorised in O(n^3)) costs more than MUMPS: the paper transcription's
/// 529 variables would make a 1033-row dense factorisation.
inline constexpr int kDenseKktMaxVars = 100;
const char* LinearSolverName(LinearSolver s);
/// "mumps", "dense" or "auto"; false for anything else.
bool ParseLinearSolver(const std::string& name, LinearSolver* out);

/// Ipopt settings for one segment solve.
struct SolverOptions {
  int max_iterations = 300;
  double tolerance = 1e-6;             ///< Ipopt `tol`
  double constraint_tolerance = 1e-6;  ///< Ipopt `constr_viol_tol`
  double max_wall_time_s = 20.0;       ///< enforced by the intermediate callback (3.11 lacks max_wall_time)
  int print_level = 0;                 ///< Ipopt's own console output, 0..12
  /// Runs Ipopt's derivative checker at the start point (then one iteration).
  bool derivative_test = false;
  /// With derivative_test: also check the Hessian (Ipopt's second-order test,
  /// which costs about one Hessian evaluation per constraint row).
  bool derivative_test_second_order = true;
  /// Further Ipopt options by name and value text, set after the ones above
  /// (e.g. {"mu_init", "0.01"}): for tuning and benchmarks. A name Ipopt does
  /// not know, or a value outside its range, fails the solve with a message
  /// naming both, before Ipopt runs.
  std::vector<std::pair<std::string, std::string>> ipopt;
  /// Row screening: Ipopt sees the equality rows, the rows at node 0 (whose
  /// state is the previous segment's end) and the inequality rows
  /// within `screen_distance` of a bound at the start (distance measured to
  /// first order in the variables: slack / |gradient|); after each solve every
  /// row is checked at the solution, the violated ones are added and the
  /// solve is repeated from there, warm, until none is. Without it every row
  /// is in every solve.
  bool screen_rows = false;
  double screen_distance = 0.5;
  LinearSolver linear_solver = LinearSolver::kAuto;
  bool IsValid(std::string* error) const;
};

/// Whether `options` solve an NLP of `num_vars` variables with the dense KKT
/// solver: kDense always (SolveSegment refuses one past kDenseKktMaxVars),
/// kAuto when the build has it and the NLP is small enough.
bool UsesDenseKkt(const SolverOptions& options, int num_vars);

/// Ipopt's multipliers at a solution: lambda for the constraint rows, z_L and
/// z_U for the variables' lower and upper bounds. With the solution they
/// warm-start a solve of a neighbouring problem of the same structure.
struct Multipliers {
  std::vector<double> lambda, z_L, z_U;
  bool empty() const { return lambda.empty(); }
  /// Of a problem with `num_vars` variables and `num_constraints` rows.
  bool Fits(int num_vars, int num_constraints) const {
    return lambda.size() == static_cast<size_t>(num_constraints) && z_L.size() == static_cast<size_t>(num_vars) &&
           z_U.size() == static_cast<size_t>(num_vars);
  }
};

/// Outcome of one segment solve: never throws, never crashes.
struct SolveResult {
  bool success = false;  ///< Ipopt converged (Solve_Succeeded or Solved_To_Acceptable_Level)
  int status = 0;        ///< Ipopt's ApplicationReturnStatus
  std::string status_name;
  int iterations = 0;
  double cost = 0;
  double max_violation = 0;  ///< largest bound violation over all constraint rows
  double solve_time_s = 0;   ///< wall time of the Ipopt call
  std::string worst_group;   ///< constraint group of the largest violation
  int worst_node = -1;
  std::string message;       ///< one human-readable line
  /// With derivative_test: Ipopt's checker found no errors.
  bool derivative_test_passed = false;
  std::string derivative_test_report;
  NodeTrajectory trajectory;  ///< the final iterate (even on failure)
  Multipliers multipliers;    ///< at the final iterate
  bool warm_started = false;  ///< the solve started from given multipliers
  bool dense_kkt = false;     ///< the KKT systems were solved dense (planner/dense_kkt.h), not by MUMPS
  /// "dense" or "mumps", as plan.json and trials.jsonl record it.
  const char* kkt_solver_name() const { return dense_kkt ? "dense" : "mumps"; }
  /// With row screening: the solves it took (1 when the first one's solution
  /// kept every screened-out row) and the rows of the last.
  int screening_rounds = 0;
  int screened_rows = 0;
  /// Of `iterations`, those in Ipopt's feasibility restoration phase.
  int restoration_iterations = 0;
};

/// Checks options.ipopt against Ipopt's registered options (names, types,
/// ranges) without solving anything.
bool ValidateIpoptOptions(const std::vector<std::pair<std::string, std::string>>& ipopt, std::string* error);

/// The Ipopt options every segment solve sets, by name and value text, in the
/// order SolveSegment sets them (before the derivative test's and
/// options.ipopt): tolerances, MUMPS, the exact Hessian, the adaptive mu.
/// One list, so that a peer solver (bench/casadi_go_to.py, through `spatula
/// export-go-to`) can be given the same settings.
std::vector<std::pair<std::string, std::string>> BaseIpoptOptions(const SolverOptions& options);

/// The options a warm-started solve sets on top of BaseIpoptOptions.
std::vector<std::pair<std::string, std::string>> WarmStartIpoptOptions();
/// Solves `nlp` from `guess` with Ipopt. With `warm` (the multipliers of a
/// neighbouring problem's solution, whose trajectory is `guess`) of this
/// problem's sizes, Ipopt starts from them (warm_start_init_point) with a
/// small barrier parameter instead of from mu_init = 0.1; of other sizes
/// they are ignored and the solve is cold.
SolveResult SolveSegment(SegmentTranscription* nlp, const NodeTrajectory& guess, const SolverOptions& options,
                         const Multipliers* warm = nullptr);

/// Largest bound violation of the constraints at `x` (and where it is).
double MaxViolation(SegmentTranscription* nlp, const double* x, std::string* group, int* node);

}  // namespace spatula::planner
