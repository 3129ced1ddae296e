#pragma once

#include <string>
#include <utility>
#include <vector>

#include "planner/segment_nlp.h"

namespace spatula::planner {

/// Ipopt (MUMPS) settings for one segment solve.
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
  bool IsValid(std::string* error) const;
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

/// Solves `nlp` from `guess` with Ipopt.
SolveResult SolveSegment(SegmentNlp* nlp, const NodeTrajectory& guess, const SolverOptions& options);

/// Largest bound violation of the constraints at `x` (and where it is).
double MaxViolation(SegmentNlp* nlp, const double* x, std::string* group, int* node);

}  // namespace spatula::planner
