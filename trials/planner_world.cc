#include "trials/planner_world.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "common/demand.h"

namespace spatula::trials {
using sim::KitchenLayout;
using sim::kMotorNames;
using sim::kNumArmJoints;
using sim::kSpatulaSiteName;

bool MakePlannerWorld(const mjModel* m, const KitchenLayout& layout, planner::PlannerWorld* world,
                      std::string* error) {
  SPATULA_DEMAND(m != nullptr && world != nullptr && error != nullptr);
  std::optional<planner::RobotModel> robot = planner::RobotModel::FromMjModel(m, kSpatulaSiteName, error);
  if (!robot) return false;
  planner::PlannerWorld w;
  w.robot = *robot;
  for (int j = 0; j < kNumArmJoints; ++j) {
    const int a = layout.actuator_id[j];
    if (!m->actuator_ctrllimited[a]) {
      *error = std::string("actuator '") + kMotorNames[j] + "' has no ctrlrange (the torque limit)";
      return false;
    }
    w.u_limit_nm[j] = std::min(std::abs(m->actuator_ctrlrange[2 * a]), std::abs(m->actuator_ctrlrange[2 * a + 1])) *
                      std::abs(m->actuator_gear[6 * a]);
    w.qd_limit_rad_s[j] = layout.speed_limit_rad_s[j];
    w.q_home[j] = m->key_qpos[layout.home_key_id * m->nq + layout.qpos_adr[j]];
  }
  w.grill_height_m = layout.grill_height_m;
  w.blade_length_m = layout.blade_length_m;
  w.blade_width_m = layout.blade_width_m;
  w.blade_thickness_m = layout.blade_thickness_m;
  // Where a burger may lie: wholly on the grill's top face (the geom's box
  // shrunk by the burger's radius and the edge margin), and where the arm
  // reaches it (the model's grill_reach_x, grill_reach_y).
  Eigen::Vector2d on_grill_x, on_grill_y;
  sim::BurgerRangeOnGrill(layout, 0.5 * sim::BurgerFromModel(m).diameter_m, &on_grill_x, &on_grill_y);
  w.grill_x_range_m = Eigen::Vector2d(std::max(on_grill_x[0], layout.grill_reach_x_m[0]),
                                      std::min(on_grill_x[1], layout.grill_reach_x_m[1]));
  w.grill_y_range_m = Eigen::Vector2d(std::max(on_grill_y[0], layout.grill_reach_y_m[0]),
                                      std::min(on_grill_y[1], layout.grill_reach_y_m[1]));
  if (!(w.grill_x_range_m[0] <= w.grill_x_range_m[1] && w.grill_y_range_m[0] <= w.grill_y_range_m[1])) {
    std::ostringstream msg;
    msg << "no burger can be planned for: where it lies on the grill (x in [" << on_grill_x[0] << ", "
        << on_grill_x[1] << "], y in [" << on_grill_y[0] << ", " << on_grill_y[1]
        << "] m) and where the arm reaches it (" << sim::kGrillReachXNumeric << " [" << layout.grill_reach_x_m[0]
        << ", " << layout.grill_reach_x_m[1] << "], " << sim::kGrillReachYNumeric << " ["
        << layout.grill_reach_y_m[0] << ", " << layout.grill_reach_y_m[1] << "] m) do not overlap";
    *error = msg.str();
    return false;
  }
  // Constraint 1's box, from the model's workspace_lower, workspace_upper.
  w.site_lower_m = layout.workspace_lower_m;
  w.site_upper_m = layout.workspace_upper_m;
  SPATULA_DEMAND(w.IsValid(error));
  *world = w;
  return true;
}

planner::BurgerParams BurgerParamsFromModel(const mjModel* m) {
  const sim::BurgerSpec spec = sim::BurgerFromModel(m);
  planner::BurgerParams b;
  b.diameter_m = spec.diameter_m;
  b.thickness_m = spec.thickness_m;
  b.mass_kg = spec.mass_kg;
  return b;
}

}  // namespace spatula::trials
