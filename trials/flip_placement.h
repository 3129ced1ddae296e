#pragma once

#include <string>

#include <Eigen/Core>

#include "trials/flip_trial.h"

namespace spatula::trials {

/// Places a flip trial's burger at a location given as p_b (bottom centre,
/// m, world) whose z is the grill height there, as Table I lists it (0.072
/// or 0.073 m): the true grill stands at that z, moved by the offset already
/// drawn in options->perturbation.grill_height_offset_m; the burger lies at
/// the location moved by `offset_W` (m, world x-y) on that true grill; and
/// the robot is told z itself (options->belief.grill_height_m, unless set). Reads the grill height of the model at
/// `model_path`; false with `*error` if it cannot.
bool PlaceBurgerAtLocation(const std::string& model_path, const Eigen::Vector3d& location_W,
                           const Eigen::Vector2d& offset_W, FlipTrialOptions* options, std::string* error);

}  // namespace spatula::trials
