#include "trials/swept_blade.h"

#include <cmath>

#include "sim/model_loader.h"

namespace spatula::trials {
namespace {

// The blade's bottom face sampled this finely along its length and width:
// the rim of a patty 5 cm in radius is then found within about 1 mm.
constexpr int kAlong = 15, kAcross = 13;

}  // namespace

SweptClearance SweptBladeClearance(const mjModel* model, const sim::KitchenLayout& layout, const PlannedMotion& motion,
                                   const std::vector<Eigen::Vector2d>& others_xy_W, double burger_radius_m,
                                   double low_z_m, int samples_per_interval) {
  SweptClearance out;
  if (others_xy_W.empty()) return out;
  sim::DataPtr data = sim::MakeData(model);
  mj_resetDataKeyframe(model, data.get(), layout.home_key_id);
  const int site = layout.site_id;
  const double half_l = 0.5 * layout.blade_length_m, half_w = 0.5 * layout.blade_width_m;
  const double bottom = -0.5 * layout.blade_thickness_m;
  // One moment: the arm at q, each low point of the blade against each patty.
  auto sample = [&](const PlannedMotionSegment& s, const Eigen::Matrix<double, 1, kNumJoints>& q, double t_s) {
    for (int j = 0; j < sim::kNumArmJoints; ++j) data->qpos[layout.qpos_adr[j]] = q(j);
    mj_kinematics(model, data.get());
    const Eigen::Map<const Eigen::Vector3d> p_WS(data->site_xpos + 3 * site);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WS(data->site_xmat + 9 * site);
    for (int a = 0; a < kAlong; ++a) {
      for (int b = 0; b < kAcross; ++b) {
        const Eigen::Vector3d p_S(-half_l + 2 * half_l * a / (kAlong - 1), -half_w + 2 * half_w * b / (kAcross - 1),
                                  bottom);
        const Eigen::Vector3d p_W = p_WS + R_WS * p_S;
        if (p_W.z() > low_z_m) continue;
        for (size_t o = 0; o < others_xy_W.size(); ++o) {
          const double c = (p_W.head<2>() - others_xy_W[o]).norm() - burger_radius_m;
          if (c < out.clearance_m) out = {c, static_cast<int>(o), s.name, t_s};
        }
      }
    }
  };
  const int steps = std::max(1, samples_per_interval);
  for (const PlannedMotionSegment& s : motion.segments) {
    const NodeTrajectory& tr = s.trajectory;
    const int nodes = tr.num_nodes();
    if (nodes == 0) continue;
    const double dt = nodes > 1 ? tr.T / (nodes - 1) : 0.0;
    for (int i = 0; i + 1 < nodes; ++i) {
      for (int k = 0; k < steps; ++k) {
        const double f = static_cast<double>(k) / steps;
        sample(s, tr.q.row(i) + f * (tr.q.row(i + 1) - tr.q.row(i)), (i + f) * dt);
      }
    }
    sample(s, tr.q.row(nodes - 1), tr.T);
  }
  return out;
}

}  // namespace spatula::trials
