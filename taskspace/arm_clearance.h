#pragma once

// The arm's clearance to the grill along a joint trajectory. The task-space
// method constrains the blade's pose alone; the links that carry it are
// free to swing wherever inverse kinematics puts them, and during a flip
// the wrist (link5_hub, link5_neck) can dip into the grill the blade is
// meant to sweep. This check finds that at planning time, in the believed
// MuJoCo model: for every arm link geom that can collide (not the spatula's
// blade, leg and shank, which must touch the patty and the grill) the lowest
// point of its shape against the grill's top face, wherever the geom's
// bounding circle overlaps the grill's footprint.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "common/node_trajectory.h"
#include "planner/robot_model.h"
#include "taskspace/behavior_curves.h"

namespace spatula::taskspace {

struct ArmClearanceOptions {
  /// How far above the grill's top every arm link must stay, m.
  double margin_m = 0.005;
  /// Every how many samples the check runs (the last sample always): at
  /// 1 ms samples, 10 ms apart the wrist moves under 2 cm.
  int sample_stride = 10;
  bool IsValid(std::string* error) const;
};

/// The first sample at which an arm link comes too near the grill, if any.
struct ArmClearanceCheck {
  bool ok = true;
  std::string message;  ///< "link5_hub comes 3 mm into the grill at sample 412 (t=0.412 s, flip)"
  int sample = -1;      ///< 0-based
  double t_s = 0;
  std::string geom;     ///< the link geom's name
  double clearance_m = 0;  ///< its lowest point above the grill's top (negative: inside), m
};

/// The arm link geoms and the grill of a MuJoCo model, and the check.
class ArmClearance {
 public:
  /// From `model` (copied; the caller's may go): the collidable geoms of the
  /// bodies of `robot`'s six links (the spatula's body is not one of them)
  /// and the box geom `grill_geom`'s top face. Nothing with `*error` when the
  /// grill is missing or not a box, or a link body is not in the model.
  static std::optional<ArmClearance> FromMjModel(const mjModel* model, const planner::RobotModel& robot,
                                                 const std::string& grill_geom, const ArmClearanceOptions& options,
                                                 std::string* error);

  /// Checks every options.sample_stride-th sample of `samples` (uniform in
  /// time over samples.T), in time order; `name` labels the message.
  ArmClearanceCheck Check(const NodeTrajectory& samples, const std::string& name) const;

  /// The lowest clearance of any arm link geom at joint angles `q` (rad),
  /// m above the grill's top (negative: inside), and that geom's name; a
  /// large value when no link is over the grill.
  double ClearanceAt(const JointVec<double>& q, std::string* geom) const;

  /// The link geoms whose centres stay fixed in the blade's frame whatever
  /// the joints (the wrist's, centred on joint 6's axis), each as its
  /// bounding ball (geom_rbound): what a flip curve can keep above the
  /// grill without knowing the joints (FlipCurve's "wrist above the grill").
  std::vector<BladeFixedBall> BladeFixedBalls(const planner::RobotModel& robot) const;

  double grill_top_z_m() const { return grill_top_z_m_; }
  const std::vector<int>& link_geoms() const { return link_geoms_; }

 private:
  double ClearanceAt(const JointVec<double>& q, mjData* data, int* geom) const;
  std::shared_ptr<const mjModel> model_;
  ArmClearanceOptions options_;
  std::vector<int> link_geoms_;
  JointVec<int> qpos_adr_ = JointVec<int>::Constant(-1);
  double grill_top_z_m_ = 0;
  Eigen::Vector2d grill_x_range_m_ = Eigen::Vector2d::Zero(), grill_y_range_m_ = Eigen::Vector2d::Zero();
};

}  // namespace spatula::taskspace
