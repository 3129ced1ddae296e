#pragma once

#include <string>
#include <vector>

#include "planner/sequence_planner.h"

namespace spatula::planner {

/// What a plan file says besides the segments.
struct PlanFileHeader {
  std::string model;   ///< MJCF path, relative to the repository root
  std::vector<std::string> joint_names;
  std::string site;    ///< the spatula site
  double mu = 0;       ///< friction coefficient the cone used
  std::string cone;    ///< cone model name
  std::string behavior;
  std::string planner = "collocation";  ///< the planner kind that made it
  std::vector<double> burger;  ///< p_b (m) for flip plans, empty otherwise
};

/// Writes `plan` as JSON: {"model", "joint_names", "site", "mu", "cone",
/// "behavior", "planner", "success", "message", "total_solve_time_s", "segments": [{"name",
/// "status", "success", "iterations", "solve_time_s", "cost", "max_violation",
/// "T", "t" (N+1, s), "q", "qd", "qdd", "u" ((N+1) x 6; rad, rad/s, rad/s^2,
/// N m), "alpha" (7 x 6, rad), "message"}]}; "transcription" and
/// "linear_solver" only for the collocation planner's plans. Written to a temporary file and
/// renamed, so a reader never sees half a file. False with `*error` on I/O failure.
bool WritePlanJson(const std::string& path, const PlanFileHeader& header, const Plan& plan,
                   std::string* error);

/// Reads the segments back (for tracking a saved plan). False with `*error`
/// naming the file and field on malformed input.
bool ReadPlanJson(const std::string& path, PlanFileHeader* header, std::vector<NodeTrajectory>* segments,
                  std::vector<std::string>* names, std::string* error);

}  // namespace spatula::planner
