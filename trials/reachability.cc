// FindUnreachable: burger locations against the grill's reachable box and
// height, waypoints against the workspace box and inverse kinematics.
#include "trials/reachability.h"

#include <cmath>
#include <optional>
#include <sstream>

#include <Eigen/Geometry>

#include "planner/inverse_kinematics.h"
#include "planner/world.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "trials/planner_world.h"

namespace spatula::trials {
namespace {

using Problem = UnreachablePoint::Problem;

// Why the planner cannot plan for a burger at `p` that may lie up to `r`
// from it, or nothing.
std::optional<UnreachablePoint> CheckLocation(const planner::PlannerWorld& world, const Eigen::Vector3d& p, double r) {
  // The perturbed placements must be plannable too: the box shrunk by r.
  const Eigen::Vector2d lo = world.grill_x_range_m, hi = world.grill_y_range_m;
  std::ostringstream why;
  UnreachablePoint u;
  if (p.x() - r < lo[0] || p.x() + r > lo[1] || p.y() - r < hi[0] || p.y() + r > hi[1]) {
    u.problem = Problem::kOffTheGrill;
    why << "is not reachable; a burger must lie with x in [" << lo[0] << ", " << lo[1] << "] and y in [" << hi[0]
        << ", " << hi[1] << "] m";
  } else if (std::abs(p.z() - world.grill_height_m) > kGrillHeightToleranceM) {
    u.problem = Problem::kNotAtGrillHeight;
    why << "is not the grill height; allowed: [" << world.grill_height_m - kGrillHeightToleranceM << ", "
        << world.grill_height_m + kGrillHeightToleranceM << "] m";
  } else {
    return std::nullopt;
  }
  u.reason = why.str();
  return u;
}

// Why the blade cannot be flat at `p_WS`, facing along its azimuth, or nothing.
std::optional<UnreachablePoint> CheckWaypoint(const planner::PlannerWorld& world, const Eigen::Vector3d& p_WS) {
  planner::SitePoseTarget goal;
  goal.p_WS = p_WS;
  goal.R_WS = Eigen::AngleAxisd(std::atan2(goal.p_WS.y(), goal.p_WS.x()), Eigen::Vector3d::UnitZ()).matrix();
  const planner::IkResult ik = planner::SolveInverseKinematics(world.robot, goal, world.q_home);
  const Eigen::Vector3d& p = goal.p_WS;
  std::ostringstream why;
  UnreachablePoint u;
  if ((p.array() < world.site_lower_m.array()).any() || (p.array() > world.site_upper_m.array()).any()) {
    u.problem = Problem::kOutsideWorkspace;
    why << "is outside the spatula's workspace box [" << world.site_lower_m.transpose() << "] .. ["
        << world.site_upper_m.transpose() << "] m";
  } else if (!ik.success) {
    u.problem = Problem::kNoFlatBladePose;
    why << "is not reachable with the blade flat (inverse kinematics: " << ik.message << ")";
  } else {
    return std::nullopt;
  }
  u.reason = why.str();
  return u;
}

// The planner's world, as a trial builds it from the nominal model; false with `*error`.
bool NominalPlannerWorld(const std::string& model_path, planner::PlannerWorld* world, std::string* error) {
  sim::ModelPtr model = sim::LoadModelFromFile(model_path, error);
  if (!model) return false;
  sim::KitchenLayout layout;
  if (!sim::ResolveKitchenLayout(model.get(), model_path, &layout, error)) return false;
  return MakePlannerWorld(model.get(), layout, world, error);
}

}  // namespace

BurgerRegion FindBurgerRegion(const std::string& model_path) {
  BurgerRegion region;
  planner::PlannerWorld world;
  if (!NominalPlannerWorld(model_path, &world, &region.message)) return region;
  region.model_loaded = true;
  region.x_range_m = world.grill_x_range_m;
  region.y_range_m = world.grill_y_range_m;
  region.grill_height_m = world.grill_height_m;
  return region;
}

ReachabilityReport FindUnreachable(const std::string& model_path, const ReachabilityQuery& query) {
  ReachabilityReport report;
  planner::PlannerWorld world;
  if (!NominalPlannerWorld(model_path, &world, &report.message)) return report;
  report.model_loaded = true;

  for (size_t i = 0; i < query.burger_locations_W.size(); ++i) {
    if (std::optional<UnreachablePoint> u = CheckLocation(world, query.burger_locations_W[i], query.placement_radius_m)) {
      u->index = i;
      report.locations.push_back(*u);
    }
  }
  for (size_t i = 0; i < query.waypoints_W.size(); ++i) {
    if (std::optional<UnreachablePoint> u = CheckWaypoint(world, query.waypoints_W[i])) {
      u->index = i;
      report.waypoints.push_back(*u);
    }
  }
  return report;
}

}  // namespace spatula::trials
