#pragma once

#include <array>

#include <Eigen/Core>

#include "sim/judges.h"

namespace spatula::trials {

/// Where a service's finished patties go: kNumTraySpots spots on the arc
/// about the robot's base through the tray's centre, kTraySpotSpacingM
/// apart along it, the second toward the base's +y side. The blade sets a
/// patty down pointing away from the base and withdraws toward it, so the
/// neighbour on the tray is beside it: the blade's edge (6 cm from its
/// centre line) and its rim (5 cm) clear by 4 cm. At 13 cm (2 cm to spare)
/// the blade touched the patty on the other spot as it came down onto the
/// tray in 2 of 10 shifts of a layout whose patties came from elsewhere on
/// the grill than service.yaml's (it does not come down pointing exactly
/// away from the base). A third spot on the arc, at (0.59, 0.48), is one
/// the arm cannot set down on: stretched out low, its shoulder saturates and
/// the blade leaves the plan by 11 cm (the tray's far half is the same).
inline constexpr int kNumTraySpots = 2;
inline constexpr double kTraySpotSpacingM = 0.15;
/// A patty is taken from the tray (served) this long after it is set down,
/// s, and its spot is free again; transfers come 7 s apart at the busiest
/// in scenarios/service.yaml.
inline constexpr double kServedAfterS = 8.0;

/// Spot `k` (0 <= k < kNumTraySpots) for a tray whose top face's centre is
/// `tray_W`: a patty's bottom centre, m, world (z the tray's top).
Eigen::Vector3d TraySpot(const Eigen::Vector3d& tray_W, int k);

/// Whether a patty whose centre is at `p_WB` (m, world) lies on `tray`: no
/// lower than 1 cm under its top, within 5 cm of its footprint (a patty
/// there is served; one elsewhere is left where it is).
bool LiesOnTray(const Eigen::Vector3d& p_WB, const sim::TrayTop& tray);

/// The robot's plan of the tray's spots: when each is free again, shift
/// time, s (every spot free at the start).
class TraySpots {
 public:
  /// The first spot free by `t_s` other than `taken` (the one a running
  /// transfer uses; -1: none), else the one free soonest.
  int FreeSpot(double t_s, int taken = -1) const;
  /// Whether spot `k` is free by `t_s`.
  bool FreeBy(int k, double t_s) const { return free_at_s_[k] <= t_s; }
  /// Spot `k` holds a patty until `t_s`.
  void TakeUntil(int k, double t_s) { free_at_s_[k] = t_s; }

 private:
  std::array<double, kNumTraySpots> free_at_s_ = {};
};

}  // namespace spatula::trials
