#include "trials/flip_placement.h"

#include <cmath>

#include "common/demand.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"

namespace spatula::trials {

bool PlaceBurgerAtLocation(const std::string& model_path, const Eigen::Vector3d& location_W,
                           const Eigen::Vector2d& offset_W, FlipTrialOptions* options, std::string* error) {
  SPATULA_DEMAND(options != nullptr && error != nullptr);
  sim::ModelPtr model = sim::LoadModelFromFile(model_path, error);
  sim::KitchenLayout layout;
  if (!model || !sim::ResolveKitchenLayout(model.get(), model_path, &layout, error)) return false;
  const Eigen::Vector3d& loc = location_W;
  options->perturbation.grill_height_offset_m += loc.z() - layout.grill_height_m;
  options->burger_p_W = Eigen::Vector3d(loc.x() + offset_W.x(), loc.y() + offset_W.y(),
                                        layout.grill_height_m + options->perturbation.grill_height_offset_m);
  // The robot is told the location's grill height, not the drawn one.
  if (std::isnan(options->belief.grill_height_m)) options->belief.grill_height_m = loc.z();
  return true;
}

}  // namespace spatula::trials
