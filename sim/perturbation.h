#pragma once

#include <array>
#include <limits>
#include <string>

#include <Eigen/Core>

#include <mujoco/mujoco.h>

#include "sim/kitchen.h"
#include "sim/scene_look.h"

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
  double burger_thickness_m = std::numeric_limits<double>::quiet_NaN();
  /// The arm as built, against its drawing: each link's (link1..link6) mass
  /// scaled by this factor (its inertia with it) and its centre of mass moved
  /// by this offset (m, in the link's body frame). The planner and the
  /// feed-forward keep the MJCF's.
  std::array<double, kNumArmJoints> link_mass_scale = {1, 1, 1, 1, 1, 1};
  std::array<Eigen::Vector3d, kNumArmJoints> link_com_offset_m = {
      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  /// Joint friction the MJCF leaves out (eq. (1) has none): viscous, N m s/rad,
  /// and Coulomb (MuJoCo's frictionloss), N m, per joint.
  std::array<double, kNumArmJoints> joint_viscous_nm_s_per_rad = {0, 0, 0, 0, 0, 0};
  std::array<double, kNumArmJoints> joint_coulomb_nm = {0, 0, 0, 0, 0, 0};
  /// Where the overhead camera truly is, against its calibration: moved by
  /// this, m, world, and turned by this rotation vector, rad, in the camera's
  /// own frame. The detector keeps the calibrated pose.
  Eigen::Vector3d camera_offset_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d camera_rotation_rad = Eigen::Vector3d::Zero();
  /// The lights and the patty's colours (the model's by default).
  SceneLook look;
  /// False with a message naming the field, its value and the allowed range
  /// (common/quantities.h: kGrillHeightOffsetM, kBladeFriction, ...).
  bool IsValid(std::string* error) const;
};

/// Applies `p` to `model` (a kitchen, resolved into `layout`): moves the grill
/// geom, sets the frictions, rescales the burger's geoms (core radius and
/// height, rim capsules, marks) and its mass and inertia as a uniform disc,
/// changes the arm's link masses, centres of mass and joint friction, moves
/// the overhead camera, sets the lights and the patty's colours
/// (ApplySceneLook), and updates the burger_* numerics so that the judges see the true burger; then
/// mj_setConst. Re-resolve the layout afterwards (the grill height moved).
/// False with a message on bad input or an unexpected burger.
bool ApplyWorldPerturbation(mjModel* model, const KitchenLayout& layout, const WorldPerturbation& p,
                            std::string* error);

}  // namespace spatula::sim
