#pragma once

// The blade's pose as a smooth curve in SE(3): a geometric path of the
// spatula site S (blade centre; x toward the tip, z the blade normal) in the
// world W, walked in time by a rest-to-rest quintic. This is the object the
// task-space planner optimises (in the manner of the paper's [8]).

#include <functional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "planner/inverse_kinematics.h"
#include "planner/robot_model.h"

namespace spatula::taskspace {

/// A pose of the site S in the world W: position (m) and orientation, the
/// planner's (and the IK's) own type.
using BladePose = planner::SitePoseTarget;

/// A geometric path of the blade: the pose at path parameter s, s in [0, 1]
/// (s = 0 the start, s = 1 the end). A path must be smooth (C2) in s and be
/// defined a little beyond [0, 1], where its derivatives are taken.
using BladePath = std::function<BladePose(double s)>;

/// The rest-to-rest quintic s(t) = 10 r^3 - 15 r^4 + 6 r^5 with r = t / T,
/// and its first two time derivatives (1/s, 1/s^2): speed and acceleration
/// vanish at both ends, so that each sub-behaviour starts and ends at rest
/// as the collocation behaviours do.
struct TimeScaling {
  double s = 0, sd = 0, sdd = 0;
};
/// At time `t_s` of a curve of duration `T_s` (> 0), t clamped to [0, T].
TimeScaling MinJerk(double t_s, double T_s);

/// The blade's motion at time `t_s` along `path` walked in `T_s`: pose,
/// velocity, angular velocity, acceleration (without gravity) and angular
/// acceleration, world. Path derivatives are central differences in s
/// (step 1e-4 for position, 1e-3 for the angular terms), accurate to about
/// 1e-6 of the values for the smooth paths used here.
planner::SiteMotion<double> BladeMotionAt(const BladePath& path, double T_s, double t_s);

/// The rotation vector of R (axis times angle, rad), angle in [0, pi].
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R);

/// The shortest rotation from R0 to R1 walked at s: R0 exp(s log(R0^T R1)).
Eigen::Matrix3d GeodesicRotation(const Eigen::Matrix3d& R0, const Eigen::Matrix3d& R1, double s);

/// A straight line in SE(3) from `from` to `to`: the position on the
/// segment between them plus `rise_m` * (27/4) s^2 (1 - s) along world z
/// (a bump that peaks at s = 2/3: the blade comes down onto its goal from
/// above), the orientation on the geodesic. rise_m = 0: the straight line.
BladePath StraightPath(const BladePose& from, const BladePose& to, double rise_m = 0);

}  // namespace spatula::taskspace
