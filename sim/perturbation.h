#pragma once

#include <limits>
#include <string>

#include <mujoco/mujoco.h>

#include "sim/kitchen.h"

namespace spatula::sim {

/// How one trial's world differs from the nominal kitchen: the real
/// variation the paper names (Section V: placement, grill height at the
/// millimetre level, grease, stickiness, burger size and mass). NaN keeps the
/// model's value. The planner is not told of any of it except the blade
/// friction, which stands for a measured grease level (its cone uses it).
struct WorldPerturbation {
  double grill_height_offset_m = 0;  ///< grill top moved up by this, m
  double blade_friction = std::numeric_limits<double>::quiet_NaN();  ///< patty on blade, friction[0]
  double grill_friction = std::numeric_limits<double>::quiet_NaN();  ///< patty on grill, friction[0]
  double burger_mass_kg = std::numeric_limits<double>::quiet_NaN();
  double burger_diameter_m = std::numeric_limits<double>::quiet_NaN();
  /// False with a message naming the field, its value and the allowed range
  /// (common/quantities.h: kGrillHeightOffsetM, kBladeFriction, ...).
  bool IsValid(std::string* error) const;
};

/// Applies `p` to `model` (a kitchen, resolved into `layout`): moves the grill
/// geom, sets the frictions, rescales the burger's geoms (core radius, rim
/// capsules; thickness kept) and its mass and inertia as a uniform disc, and
/// updates the burger_* numerics so that the judges see the true burger; then
/// mj_setConst. Re-resolve the layout afterwards (the grill height moved).
/// False with a message on bad input or an unexpected burger.
bool ApplyWorldPerturbation(mjModel* model, const KitchenLayout& layout, const WorldPerturbation& p,
                            std::string* error);

}  // namespace spatula::sim
