#include "taskspace/joint_limit_check.h"

#include <cmath>

#include <fmt/format.h>

namespace spatula::taskspace {
namespace {

// Joint angles are checked to the IK's own margin: it keeps 0.02 rad inside
// the range, so a sample at the range itself is a broken limit.
constexpr double kRangeToleranceRad = 1e-9;

}  // namespace

LimitCheck CheckJointLimits(const planner::PlannerWorld& world, const NodeTrajectory& samples,
                            const std::string& name) {
  LimitCheck out;
  const int n = samples.num_nodes();
  const int intervals = std::max(1, n - 1);
  const JointVec<double> q_min = world.robot.q_min(), q_max = world.robot.q_max();
  for (int k = 0; k < n; ++k) {
    const double t = samples.T * k / intervals;
    const std::string where = fmt::format("at sample {} of {} (t={:.3f} s, {})", k, n - 1, t, name);
    for (int j = 0; j < kNumJoints; ++j) {
      auto broken = [&](const char* limit, const std::string& what) {
        out.ok = false;
        out.sample = k;
        out.joint = j + 1;
        out.limit = limit;
        out.message = fmt::format("joint {} {} {}", j + 1, what, where);
        return out;
      };
      const double q = samples.q(k, j), qd = samples.qd(k, j), qdd = samples.qdd(k, j), u = samples.u(k, j);
      if (q < q_min[j] - kRangeToleranceRad || q > q_max[j] + kRangeToleranceRad) {
        return broken("range", fmt::format("angle {:.3f} rad outside its range [{:.3f}, {:.3f}] rad", q, q_min[j],
                                           q_max[j]));
      }
      if (std::abs(qd) > world.qd_limit_rad_s[j]) {
        return broken("speed", fmt::format("speed {:.2f} rad/s over its limit {:.2f} rad/s", std::abs(qd),
                                           world.qd_limit_rad_s[j]));
      }
      if (std::abs(qdd) > world.qdd_limit_rad_s2[j]) {
        return broken("acceleration", fmt::format("acceleration {:.1f} rad/s^2 over its limit {:.1f} rad/s^2",
                                                  std::abs(qdd), world.qdd_limit_rad_s2[j]));
      }
      if (std::abs(u) > world.u_limit_nm[j]) {
        return broken("torque", fmt::format("torque {:.1f} N m over its limit {:.1f} N m", std::abs(u),
                                            world.u_limit_nm[j]));
      }
    }
  }
  return out;
}

}  // namespace spatula::taskspace
