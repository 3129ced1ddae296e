#pragma once

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "planner/types.h"

namespace spatula::planner {

/// One link of the serial arm, in MuJoCo's conventions: the body frame B sits
/// at `p_PB` / `R_PB` in its parent frame P when its hinge is at zero, and the
/// hinge rotates B about `axis_B` through the point `p_BJ` (both in B).
struct LinkParams {
  std::string body_name;
  std::string joint_name;
  Eigen::Vector3d p_PB = Eigen::Vector3d::Zero();  ///< m, in P
  Eigen::Matrix3d R_PB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d axis_B = Eigen::Vector3d::UnitZ();  ///< unit, in B
  Eigen::Vector3d p_BJ = Eigen::Vector3d::Zero();     ///< m, in B
  double mass_kg = 0;
  Eigen::Vector3d p_BCm = Eigen::Vector3d::Zero();  ///< centre of mass, m, in B
  Eigen::Matrix3d I_BCm_B = Eigen::Matrix3d::Zero();  ///< kg m^2, about Cm, in B
  double armature_kgm2 = 0;  ///< rotor inertia added to D(q)'s diagonal
  double damping_nms = 0;    ///< viscous joint damping, N m s / rad
  double q_min_rad = 0, q_max_rad = 0;
  int qpos_adr = -1, dof_adr = -1;  ///< where the joint sits in mjData
};

/// Motion of the spatula site S (blade centre; x toward the tip, z the blade
/// normal), all in the world frame W.
template <typename T>
struct SiteMotion {
  Vec3<T> p_WS;      ///< position, m
  Mat3<T> R_WS;      ///< orientation
  Vec3<T> v_WS;      ///< linear velocity, m/s
  Vec3<T> w_WS;      ///< angular velocity, rad/s
  Vec3<T> a_WS;      ///< linear acceleration J qdd + Jdot qd (no gravity), m/s^2
  Vec3<T> alpha_WS;  ///< angular acceleration, rad/s^2
};

/// Rigid-body model of the 6-DOF arm plus spatula, built from a loaded mjModel
/// (the MJCF is the single source of truth). Kinematics and the recursive
/// Newton-Euler inverse dynamics of eq. (1) are templated on the scalar so
/// that the planner can differentiate them exactly (double or AutoDiff).
class RobotModel {
 public:
  /// Builds the model of the serial chain from the world to `site_name`'s
  /// body. Bodies without joints on the chain are merged into their parent
  /// link. Fails (nullopt, `*error` set) unless the chain has exactly six
  /// hinge joints and no other body hangs off it.
  static std::optional<RobotModel> FromMjModel(const mjModel* model,
                                               const std::string& site_name,
                                               std::string* error);

  const std::array<LinkParams, kNumJoints>& links() const { return links_; }
  /// Site pose in the frame of link 6.
  const Eigen::Vector3d& p_L6S() const { return p_L6S_; }
  const Eigen::Matrix3d& R_L6S() const { return R_L6S_; }
  /// Gravity, m/s^2, world frame.
  const Eigen::Vector3d& gravity_W() const { return gravity_W_; }
  JointVec<double> q_min() const;
  JointVec<double> q_max() const;

  /// Site position and orientation at joint angles `q` (rad).
  template <typename T>
  void SitePose(const JointVec<T>& q, Vec3<T>* p_WS, Mat3<T>* R_WS) const;

  /// Site pose, velocity and acceleration a = J qdd + Jdot qd.
  template <typename T>
  SiteMotion<T> SiteKinematics(const JointVec<T>& q, const JointVec<T>& qd,
                               const JointVec<T>& qdd) const;

  /// Joint torques u = D(q) qdd + C(q, qd) qd + G(q) (eq. 1, B = I), plus the
  /// model's armature and damping terms, N m.
  template <typename T>
  JointVec<T> InverseDynamics(const JointVec<T>& q, const JointVec<T>& qd,
                              const JointVec<T>& qdd) const;

  /// Both of the above from one forward pass: the torques, and the site's
  /// motion in `*site`.
  template <typename T>
  JointVec<T> InverseDynamicsAndSite(const JointVec<T>& q, const JointVec<T>& qd,
                                     const JointVec<T>& qdd, SiteMotion<T>* site) const;

  /// D(q), column by column from InverseDynamics without velocity and gravity.
  Eigen::Matrix<double, kNumJoints, kNumJoints> MassMatrix(const JointVec<double>& q) const;

  /// Site Jacobian, rows 0-2 linear (m/rad), rows 3-5 angular, world frame.
  Eigen::Matrix<double, 6, kNumJoints> SiteJacobian(const JointVec<double>& q) const;

 private:
  template <typename T>
  struct LinkState;
  // Link motion outward from a base at rest.
  template <typename T>
  void ForwardPass(const JointVec<T>& q, const JointVec<T>& qd,
                   const JointVec<T>& qdd,
                   std::array<LinkState<T>, kNumJoints>* links) const;
  // Newton-Euler inward, with the base accelerating at `a_base_W` (-g for
  // gravity): joint torques.
  template <typename T>
  JointVec<T> BackwardPass(const std::array<LinkState<T>, kNumJoints>& links, const JointVec<T>& qd,
                           const JointVec<T>& qdd, const Eigen::Vector3d& a_base_W) const;
  template <typename T>
  SiteMotion<T> SiteFromLinks(const std::array<LinkState<T>, kNumJoints>& links) const;

  std::array<LinkParams, kNumJoints> links_;
  Eigen::Vector3d p_L6S_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_L6S_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d gravity_W_ = Eigen::Vector3d(0, 0, -9.81);
};

/// Paper's orientation o = (o_x, o_y, o_z) with R = Rz(o_z) Ry(o_y) Rx(o_x)
/// (Section IV-B), rad. o_y is in [-pi/2, pi/2].
template <typename T>
Vec3<T> EulerZYXFromRotation(const Mat3<T>& R) {
  using std::atan2;
  using std::sqrt;
  return Vec3<T>(atan2(R(2, 1), R(2, 2)),
                 atan2(-R(2, 0), sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0))),
                 atan2(R(1, 0), R(0, 0)));
}

/// R = Rz(o_z) Ry(o_y) Rx(o_x).
template <typename T>
Mat3<T> RotationFromEulerZYX(const Vec3<T>& o) {
  using std::cos;
  using std::sin;
  const T cx = cos(o[0]), sx = sin(o[0]);
  const T cy = cos(o[1]), sy = sin(o[1]);
  const T cz = cos(o[2]), sz = sin(o[2]);
  Mat3<T> R;
  R << cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx,
      sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx,
      -sy, cy * sx, cy * cx;
  return R;
}

}  // namespace spatula::planner
