#include "trials/planner_world.h"

#include <cmath>
#include <optional>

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
