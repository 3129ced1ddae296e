#include "trials/belief.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/quantities.h"

namespace spatula::trials {
namespace {

nlohmann::json Number(double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); }

}  // namespace

bool Belief::IsValid(std::string* error) const {
  std::string why;
  const bool ok = NanOrInRange(kBladeFriction, blade_friction, &why) &&
                  NanOrInRange(kGrillFriction, grill_friction, &why) &&
                  NanOrInRange(kBurgerMassKg, burger_mass_kg, &why) &&
                  NanOrInRange(kBurgerDiameterM, burger_diameter_m, &why) &&
                  NanOrInRange(kBurgerThicknessM, burger_thickness_m, &why) &&
                  NanOrInRange(kBeliefGrillHeightM, grill_height_m, &why) &&
                  (control_delay_steps < 0 ||
                   NanOrInRange(kControlDelaySteps, static_cast<double>(control_delay_steps), &why));
  if (error) *error = ok ? std::string() : "belief: " + why;
  return ok;
}

bool MakeBelievedModel(mjModel* nominal, const std::string& model_path, const Belief& belief,
                       sim::KitchenLayout* believed_layout, Belief* resolved, std::string* error) {
  if (!belief.IsValid(error)) return false;
  sim::KitchenLayout layout;
  if (!sim::ResolveKitchenLayout(nominal, model_path, &layout, error)) return false;
  sim::WorldPerturbation p;
  p.blade_friction = belief.blade_friction;
  p.grill_friction = belief.grill_friction;
  p.burger_mass_kg = belief.burger_mass_kg;
  p.burger_diameter_m = belief.burger_diameter_m;
  p.burger_thickness_m = belief.burger_thickness_m;
  if (!std::isnan(belief.grill_height_m)) p.grill_height_offset_m = belief.grill_height_m - layout.grill_height_m;
  if (!sim::ApplyWorldPerturbation(nominal, layout, p, error)) return false;
  if (!sim::ResolveKitchenLayout(nominal, model_path, believed_layout, error)) return false;
  const sim::BurgerSpec burger = sim::BurgerFromModel(nominal);
  resolved->blade_friction = nominal->geom_friction[3 * believed_layout->blade_geom_id];
  resolved->grill_friction = nominal->geom_friction[3 * believed_layout->grill_geom_id];
  resolved->burger_mass_kg = burger.mass_kg;
  resolved->burger_diameter_m = burger.diameter_m;
  resolved->burger_thickness_m = burger.thickness_m;
  resolved->grill_height_m = believed_layout->grill_height_m;
  resolved->control_delay_steps = std::max(0, belief.control_delay_steps);
  return true;
}

nlohmann::json BeliefToJson(const Belief& b) {
  return {{"blade_friction", Number(b.blade_friction)},       {"grill_friction", Number(b.grill_friction)},
          {"burger_mass_kg", Number(b.burger_mass_kg)},       {"burger_diameter_m", Number(b.burger_diameter_m)},
          {"burger_thickness_m", Number(b.burger_thickness_m)}, {"grill_height_m", Number(b.grill_height_m)},
          {"control_delay_steps", b.control_delay_steps < 0 ? nlohmann::json() : nlohmann::json(b.control_delay_steps)}};
}

}  // namespace spatula::trials
