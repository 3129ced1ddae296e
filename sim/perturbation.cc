#include "sim/perturbation.h"

#include <cmath>
#include <string>

#include "common/demand.h"
#include "common/quantities.h"
#include "sim/model_loader.h"

namespace spatula::sim {
namespace {

// NaN (keep the model's value) or within the quantity's range.
bool NanOrInRange(const Quantity& quantity, double value, std::string* error) {
  return std::isnan(value) || CheckInRange(quantity, value, error);
}

void SetNumeric(mjModel* m, const char* name, double value) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  if (id >= 0 && m->numeric_size[id] >= 1) m->numeric_data[m->numeric_adr[id]] = value;
}

}  // namespace

bool WorldPerturbation::IsValid(std::string* error) const {
  std::string msg;
  CheckInRange(kGrillHeightOffsetM, grill_height_offset_m, &msg) &&
      NanOrInRange(kBladeFriction, blade_friction, &msg) && NanOrInRange(kGrillFriction, grill_friction, &msg) &&
      NanOrInRange(kBurgerMassKg, burger_mass_kg, &msg) && NanOrInRange(kBurgerDiameterM, burger_diameter_m, &msg);
  if (error) *error = msg;
  return msg.empty();
}

bool ApplyWorldPerturbation(mjModel* m, const KitchenLayout& layout, const WorldPerturbation& p, std::string* error) {
  SPATULA_DEMAND(m != nullptr && error != nullptr);
  if (!p.IsValid(error)) return false;
  m->geom_pos[3 * layout.grill_geom_id + 2] += p.grill_height_offset_m;
  if (!std::isnan(p.blade_friction)) m->geom_friction[3 * layout.blade_geom_id] = p.blade_friction;
  if (!std::isnan(p.grill_friction)) m->geom_friction[3 * layout.grill_geom_id] = p.grill_friction;

  const int b = layout.burger_body_id;
  const double thickness_m = BurgerFromModel(m).thickness_m;
  if (!std::isnan(p.burger_diameter_m)) {
    // The patty is a core cylinder of radius R - t/2 ringed by capsules of
    // radius t/2 on that circle: scale the circle, keep the thickness.
    const double d0 = BurgerFromModel(m).diameter_m;
    const double core0 = 0.5 * (d0 - thickness_m), core = 0.5 * (p.burger_diameter_m - thickness_m);
    if (!(core0 > 0 && core > 0)) {
      *error = "burger_diameter_m = " + std::to_string(p.burger_diameter_m) + " m must exceed the thickness";
      return false;
    }
    const double s = core / core0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != b) continue;
      mjtNum* size = m->geom_size + 3 * g;
      mjtNum* pos = m->geom_pos + 3 * g;
      if (m->geom_type[g] == mjGEOM_CYLINDER) {
        size[0] *= s;  // the core and the visual marks
        m->geom_rbound[g] = std::sqrt(size[0] * size[0] + size[1] * size[1]);
      } else if (m->geom_type[g] == mjGEOM_CAPSULE) {
        pos[0] *= s;
        pos[1] *= s;
        size[1] *= s;  // half-length: the ring stays closed
        m->geom_rbound[g] = size[0] + size[1];
      } else {
        *error = std::string("burger geom ") + (mj_id2name(m, mjOBJ_GEOM, g) ? mj_id2name(m, mjOBJ_GEOM, g) : "?") +
                 " is neither a cylinder nor a capsule; cannot rescale it";
        return false;
      }
    }
    SetNumeric(m, "burger_diameter", p.burger_diameter_m);
  }
  if (!std::isnan(p.burger_mass_kg)) {
    m->body_mass[b] = p.burger_mass_kg;
    SetNumeric(m, "burger_mass", p.burger_mass_kg);
  }
  if (!std::isnan(p.burger_mass_kg) || !std::isnan(p.burger_diameter_m)) {
    // A uniform disc of the (new) radius, thickness and mass.
    const double r = 0.5 * BurgerFromModel(m).diameter_m, h = thickness_m, mass = m->body_mass[b];
    m->body_inertia[3 * b + 0] = m->body_inertia[3 * b + 1] = mass * (3 * r * r + h * h) / 12.0;
    m->body_inertia[3 * b + 2] = 0.5 * mass * r * r;
  }
  DataPtr data = MakeData(m);
  mj_setConst(m, data.get());
  return true;
}

}  // namespace spatula::sim
