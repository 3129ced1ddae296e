#pragma once

// A node trajectory as JSON, one way for every file that holds one (plan.json,
// the plan library): "T" (s), "q", "qd", "qdd", "u" ((N+1) x 6 rows; rad,
// rad/s, rad/s^2, N m) and "alpha" (7 x 6, rad).

#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "common/node_trajectory.h"

namespace spatula::planner::internal {

/// A matrix as an array of rows.
nlohmann::json MatrixJson(const Eigen::MatrixXd& m);
/// An array of rows of `cols` numbers into `*m`; false on any other shape.
bool MatrixFromJson(const nlohmann::json& j, int cols, Eigen::MatrixXd* m);

/// Sets the trajectory's fields in the object `*j`.
void AddTrajectoryJson(const NodeTrajectory& tr, nlohmann::json* j);
/// Reads them from the object `j` into `*tr`; false with `*what` naming the
/// first bad field (".q is not an n x 6 array").
bool TrajectoryFromJson(const nlohmann::json& j, NodeTrajectory* tr, std::string* what);

}  // namespace spatula::planner::internal
