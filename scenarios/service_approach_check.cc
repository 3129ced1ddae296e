#include "scenarios/service_approach_check.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/quantities.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "trials/service.h"
#include "trials/service_scheduler.h"

namespace spatula::scenarios {
namespace {

// "burgers[2] (line 9), burgers[4] (line 11)": the others at `others` that
// come closer than `needed_m` to the footprint of `choice`.
std::string Blockers(const Scenario& s, size_t i, const std::vector<Eigen::Vector2d>& others_xy,
                     const std::vector<size_t>& others, const trials::ApproachChoice& choice,
                     const trials::ApproachGeometry& g, double needed_m) {
  std::string out;
  const Eigen::Vector2d p = s.burgers[i].location_W.head<2>();
  for (size_t k = 0; k < others.size(); ++k) {
    const double c = trials::ApproachClearance(p, choice.offset_m, {others_xy[k]}, g, choice.yaw_rad);
    if (c >= needed_m) continue;
    out += fmt::format("{}burgers[{}] (line {}, {:+.0f} mm)", out.empty() ? "" : ", ", others[k],
                       s.burgers[others[k]].line, 1000 * c);
  }
  return out;
}

}  // namespace

bool CheckServiceApproaches(const Scenario& s, std::string* error) {
  sim::ModelPtr model = sim::LoadModelFromFile(s.model, error);
  if (!model) return false;
  sim::KitchenLayout layout;
  if (!sim::ResolveKitchenLayout(model.get(), s.model, &layout, error)) return false;
  trials::ApproachGeometry g;
  g.blade_length_m = layout.blade_length_m;
  g.blade_width_m = layout.blade_width_m;
  double diameter_m = sim::BurgerFromModel(model.get()).diameter_m;
  if (s.perturb.burger_diameter_m) diameter_m = s.perturb.burger_diameter_m->hi;
  g.burger_radius_m = 0.5 * diameter_m;
  g.approach_gap_m = ScenarioPlannerOptions(s.planner).scoop_approach_m;
  g.max_yaw_rad = trials::ServiceOptions{}.max_approach_yaw_rad;
  g.reach_yaw_rad = std::max(g.max_yaw_rad, kApproachYawRad.hi);
  // At their locations: a placement offset that closes the gap is the
  // shift's to find (the planned blade's swept clearance).
  const double needed_m = 0;
  for (size_t i = 0; i < s.burgers.size(); ++i) {
    std::vector<Eigen::Vector2d> others_xy;
    std::vector<size_t> others;
    for (size_t k = 0; k < s.burgers.size(); ++k) {
      if (k == i) continue;
      others_xy.push_back(s.burgers[k].location_W.head<2>());
      others.push_back(k);
    }
    const Eigen::Vector2d p = s.burgers[i].location_W.head<2>();
    const trials::ApproachChoice best = trials::ChooseApproach(p, others_xy, g);
    if (best.clearance_m >= needed_m) continue;
    const trials::ApproachChoice straight{0, 0, trials::ApproachClearance(p, 0, others_xy, g)};
    *error = fmt::format(
        "{}:{}: burgers[{}].location: ({:g}, {:g}) m has no clear approach: the blade's path, turned up to "
        "{:.2f} rad either way off +x and shifted up to {:.0f} mm sideways, must clear the rims of the other patties "
        "(the largest drawn, {:.0f} mm across, at their locations), but the best ({:+.2f} rad, {:+.0f} mm) is "
        "blocked by {}; straight in by {}. Move those patties apart, or put them down after this one is served",
        s.file, s.burgers[i].line, i, p.x(), p.y(), g.reach_yaw_rad, 1000 * g.max_offset_m, 1000 * diameter_m,
        best.yaw_rad, 1000 * best.offset_m, Blockers(s, i, others_xy, others, best, g, needed_m),
        Blockers(s, i, others_xy, others, straight, g, needed_m));
    return false;
  }
  return true;
}

}  // namespace spatula::scenarios
