#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "sim/kitchen.h"
#include "trials/trial_planner.h"

namespace spatula::trials {

/// How close a planned motion's blade comes to the patties it must not
/// touch: the blade (its bottom face, the side that
/// would land on a neighbour, a grid of points over its length and
/// width in the spatula site's frame) at sampled moments of every segment,
/// by the believed model's kinematics; a point counts where it is lower
/// than `low_z_m` (world z: a neighbour's top and a margin), and its
/// distance in x-y to a neighbour's rim is the clearance.
struct SweptClearance {
  /// Smallest distance of a low blade point to another patty's rim, m
  /// (negative: inside it; infinite: no low point near any, or no others).
  double clearance_m = std::numeric_limits<double>::infinity();
  int nearest = -1;     ///< index into the others, -1 with an infinite clearance
  std::string segment;  ///< the segment where it is smallest
  double t_s = 0;       ///< when in that segment, s
};

/// The swept clearance of `motion` (joint trajectories in the order of
/// `layout`'s arm joints) from the patties at `others_xy_W` (bottom
/// centres, m, world) of radius `burger_radius_m` (m), on `model` (the
/// believed kitchen). `samples_per_interval` moments between consecutive
/// nodes (linear in q).
SweptClearance SweptBladeClearance(const mjModel* model, const sim::KitchenLayout& layout, const PlannedMotion& motion,
                                   const std::vector<Eigen::Vector2d>& others_xy_W, double burger_radius_m,
                                   double low_z_m, int samples_per_interval = 3);

}  // namespace spatula::trials
