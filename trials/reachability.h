#pragma once

#include <cstddef>
#include <string>

#include "common/quantities.h"
#include <vector>

#include <Eigen/Core>

namespace spatula::trials {

/// Points to check against what the planner can reach in a kitchen world.
struct ReachabilityQuery {
  /// Flip: burger locations p_b (bottom centre), m, world; z is the grill
  /// height the planner is told there.
  std::vector<Eigen::Vector3d> burger_locations_W;
  /// Each burger may lie up to this far from its location in x-y, m.
  double placement_radius_m = 0;
  /// Translate: blade-centre key points, m, world; the blade flat, its x
  /// axis along the azimuth of the point from the base.
  std::vector<Eigen::Vector3d> waypoints_W;
};

/// One point of a ReachabilityQuery the planner cannot reach.
struct UnreachablePoint {
  enum class Problem {
    kOffTheGrill,        ///< the location, grown by the placement radius, leaves the grill's reachable box
    kNotAtGrillHeight,   ///< the location's z is not the model's grill height
    kOutsideWorkspace,   ///< the waypoint is outside the spatula's workspace box (Constraint 1)
    kNoFlatBladePose,    ///< no inverse kinematics puts the blade flat at the waypoint
  };
  size_t index = 0;  ///< into burger_locations_W or waypoints_W
  Problem problem = Problem::kOffTheGrill;
  /// What is wrong, the predicate of a sentence whose subject is the point
  /// (its z for kNotAtGrillHeight), with the allowed region: "is not
  /// reachable; a burger must lie with x in [0.55, 0.95] and y in [-0.55,
  /// 0.25] m".
  std::string reason;
};

/// The answer of FindUnreachable.
struct ReachabilityReport {
  bool model_loaded = false;  ///< false: `message` says why, and no point was checked
  std::string message;
  std::vector<UnreachablePoint> locations;  ///< unreachable burger locations, in index order
  std::vector<UnreachablePoint> waypoints;  ///< unreachable waypoints, in index order
  bool all_reachable() const { return model_loaded && locations.empty() && waypoints.empty(); }
};

/// Where the planner can plan for a burger in a kitchen world: the planner
/// world's grill box (x and y, m, world) and its grill height.
struct BurgerRegion {
  bool model_loaded = false;  ///< false: `message` says why
  std::string message;
  Eigen::Vector2d x_range_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d y_range_m = Eigen::Vector2d::Zero();
  double grill_height_m = 0;
};

/// The BurgerRegion of the world at `model_path`, as FindUnreachable checks locations against.
BurgerRegion FindBurgerRegion(const std::string& model_path);

/// The told grill height of a burger location may differ from the model's
/// by this much, m (Table I stands its locations on 0.072 and 0.073 m).
inline constexpr double kGrillHeightToleranceM = kLocationHeightOffsetM.hi;

/// Which points of `query` the planner cannot reach in the world at
/// `model_path`, and why: the planner's world (trials/planner_world.h) gives
/// the grill's reachable box and the workspace box, and inverse kinematics
/// from the home keyframe decides the waypoints.
ReachabilityReport FindUnreachable(const std::string& model_path, const ReachabilityQuery& query);

}  // namespace spatula::trials
