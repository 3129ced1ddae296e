#pragma once

// The joint trajectory that inverse kinematics made of a task-space curve,
// checked against the arm's limits (Constraints 4 and 5): every sample's
// joint angles within their ranges, speeds and accelerations within their
// limits, and the torques inverse dynamics gives within the motors'. The
// task-space NLP never sees these limits; this check is where a curve that
// the arm cannot follow is found out.

#include <string>

#include "common/node_trajectory.h"
#include "planner/world.h"

namespace spatula::taskspace {

/// The first broken limit along a trajectory, if any.
struct LimitCheck {
  bool ok = true;
  std::string message;  ///< "joint 3 speed 6.2 rad/s over its limit 5.2 rad/s at sample 530 of 1200 (t=1.060 s, flip)"
  int sample = -1;      ///< the sample, 0-based
  int joint = -1;       ///< the joint, 1-based (q1 ... q6 of the paper)
  std::string limit;    ///< "range", "speed", "acceleration", "torque"
};

/// Checks `samples` (uniform in time over samples.T) sample by sample, in
/// time order, and at each sample the range, the speed, the acceleration
/// and the torque; `name` labels the message.
LimitCheck CheckJointLimits(const planner::PlannerWorld& world, const NodeTrajectory& samples,
                            const std::string& name);

}  // namespace spatula::taskspace
