#pragma once

#include <array>
#include <string>

#include <mujoco/mujoco.h>

namespace spatula::sim {

/// Names the rest of spatula relies on in the kitchen world (sim/models/).
inline constexpr int kNumArmJoints = 6;
inline constexpr std::array<const char*, kNumArmJoints> kJointNames = {
    "joint1", "joint2", "joint3", "joint4", "joint5", "joint6"};
inline constexpr std::array<const char*, kNumArmJoints> kMotorNames = {
    "motor1", "motor2", "motor3", "motor4", "motor5", "motor6"};
inline constexpr const char* kSpatulaSiteName = "spatula_site";
inline constexpr const char* kBladeGeomName = "blade";
inline constexpr const char* kGrillGeomName = "grill";
inline constexpr const char* kBurgerBodyName = "burger";
inline constexpr const char* kBurgerJointName = "burger_free";
inline constexpr const char* kOverheadCameraName = "overhead";
inline constexpr const char* kHomeKeyName = "home";
inline constexpr const char* kSpeedLimitsNumeric = "joint_speed_limits";

/// Ids and derived quantities of a loaded kitchen world.
struct KitchenLayout {
  std::array<int, kNumArmJoints> joint_id{};     ///< mjModel joint ids
  std::array<int, kNumArmJoints> qpos_adr{};     ///< index into qpos
  std::array<int, kNumArmJoints> dof_adr{};      ///< index into qvel
  std::array<int, kNumArmJoints> actuator_id{};  ///< motor per joint
  int site_id = -1;             ///< spatula site (blade centre, paper's axes)
  int blade_geom_id = -1;
  int grill_geom_id = -1;
  int burger_body_id = -1;
  int burger_joint_id = -1;     ///< free joint of the burger
  int overhead_camera_id = -1;
  int home_key_id = -1;
  double grill_height_m = 0;    ///< world z of the grill's top face
  double blade_length_m = 0;    ///< l_l, along the site's x axis
  double blade_width_m = 0;     ///< l_w, along the site's y axis
  double blade_thickness_m = 0;
  /// Joint speed limits, rad/s, from the model's custom numeric field.
  std::array<double, kNumArmJoints> speed_limit_rad_s{};
};

/// The burger as the model describes it: its custom numerics
/// burger_diameter, burger_thickness and burger_mass (these defaults where absent).
struct BurgerSpec {
  double diameter_m = 0.10;
  double thickness_m = 0.015;
  double mass_kg = 0.11;
};
BurgerSpec BurgerFromModel(const mjModel* model);

/// Finds every name above in `model` and fills `*layout`. On failure returns
/// false and sets `*error` to one message naming `file` and listing every
/// missing or malformed element.
bool ResolveKitchenLayout(const mjModel* model, const std::string& file,
                          KitchenLayout* layout, std::string* error);

}  // namespace spatula::sim
