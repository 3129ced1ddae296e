#include "trials/tray_spots.h"

#include <cmath>

namespace spatula::trials {

Eigen::Vector3d TraySpot(const Eigen::Vector3d& tray_W, int k) {
  const double r = tray_W.head<2>().norm(), theta = std::atan2(tray_W.y(), tray_W.x());
  const double offsets[kNumTraySpots] = {0.0, 1.0};
  const double a = theta + offsets[k] * kTraySpotSpacingM / r;
  return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), tray_W.z());
}

bool LiesOnTray(const Eigen::Vector3d& p_WB, const sim::TrayTop& tray) {
  return p_WB.z() > tray.top_z_m - 0.01 &&
         (p_WB.head<2>() - tray.centre_xy_W).cwiseAbs().maxCoeff() < tray.half_size_m.maxCoeff() + 0.05;
}

int TraySpots::FreeSpot(double t_s, int taken) const {
  int best = -1;
  for (int k = 0; k < kNumTraySpots; ++k) {
    if (k == taken) continue;
    if (free_at_s_[k] <= t_s) return k;
    if (best < 0 || free_at_s_[k] < free_at_s_[best]) best = k;
  }
  return best;
}

}  // namespace spatula::trials
