#pragma once

#include <array>
#include <string>

#include <Eigen/Core>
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
/// Custom numerics of the world's facts the planner needs (sim/models/README.md).
inline constexpr const char* kGrillReachXNumeric = "grill_reach_x";
inline constexpr const char* kGrillReachYNumeric = "grill_reach_y";
inline constexpr const char* kGrillEdgeMarginNumeric = "grill_edge_margin";
inline constexpr const char* kWorkspaceLowerNumeric = "workspace_lower";
inline constexpr const char* kWorkspaceUpperNumeric = "workspace_upper";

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
  /// The grill's top face: its x and y ranges (lower, upper), m, world.
  Eigen::Vector2d grill_x_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d grill_y_m = Eigen::Vector2d::Zero();
  /// Where the arm reaches a burger's centre (custom grill_reach_x,
  /// grill_reach_y): x and y ranges (lower, upper), m, world.
  Eigen::Vector2d grill_reach_x_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d grill_reach_y_m = Eigen::Vector2d::Zero();
  /// How far inside the grill's edge a burger's rim stays, m (custom grill_edge_margin).
  double grill_edge_margin_m = 0;
  /// Constraint 1's box for the spatula centre, lower and upper corners, m,
  /// world (custom workspace_lower, workspace_upper).
  Eigen::Vector3d workspace_lower_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d workspace_upper_m = Eigen::Vector3d::Zero();
  double blade_length_m = 0;    ///< l_l, along the site's x axis
  double blade_width_m = 0;     ///< l_w, along the site's y axis
  double blade_thickness_m = 0;
  /// Joint speed limits, rad/s, from the model's custom numeric field.
  std::array<double, kNumArmJoints> speed_limit_rad_s{};
};

/// The burger as the model describes it: its custom numerics
/// burger_diameter, burger_thickness and burger_mass (these defaults where
/// absent; ResolveKitchenLayout checks them against common/quantities.h).
struct BurgerSpec {
  double diameter_m = 0.10;
  double thickness_m = 0.015;
  double mass_kg = 0.11;
};
BurgerSpec BurgerFromModel(const mjModel* model);
/// Writes `burger` into the model's burger_* numerics (those it has), so
/// that BurgerFromModel, and the judges with it, read it back.
void SetBurgerNumerics(mjModel* model, const BurgerSpec& burger);

/// Where the centre of a burger of radius `burger_radius_m` may lie so that
/// all of it is on the grill's top face with its rim at least
/// grill_edge_margin_m inside the edge: x and y ranges (lower, upper), m,
/// world. Empty (lower > upper) when the burger is wider than the grill.
void BurgerRangeOnGrill(const KitchenLayout& layout, double burger_radius_m, Eigen::Vector2d* x_m,
                        Eigen::Vector2d* y_m);

/// Finds every name above in `model` and fills `*layout`. On failure returns
/// false and sets `*error` to one message naming `file` and listing every
/// missing or malformed element.
bool ResolveKitchenLayout(const mjModel* model, const std::string& file,
                          KitchenLayout* layout, std::string* error);

}  // namespace spatula::sim
