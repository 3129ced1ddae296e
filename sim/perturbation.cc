#include "sim/perturbation.h"

#include <cmath>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "common/demand.h"
#include "common/quantities.h"
#include "sim/model_loader.h"

namespace spatula::sim {
namespace {

// The patty is a core cylinder of radius R - t/2 and half-height t/2, ringed
// by capsules of radius t/2 on that circle, with visual marks just inside its
// faces: scale the circle and the thickness to the drawn diameter and
// thickness, and its mass and inertia as a uniform disc.
bool RescaleBurger(mjModel* m, const KitchenLayout& layout, const WorldPerturbation& p, std::string* error) {
  const int b = layout.burger_body_id;
  const BurgerSpec nominal = BurgerFromModel(m);
  const double d = std::isnan(p.burger_diameter_m) ? nominal.diameter_m : p.burger_diameter_m;
  const double t = std::isnan(p.burger_thickness_m) ? nominal.thickness_m : p.burger_thickness_m;
  if (!std::isnan(p.burger_diameter_m) || !std::isnan(p.burger_thickness_m)) {
    const double core0 = 0.5 * (nominal.diameter_m - nominal.thickness_m), core = 0.5 * (d - t);
    if (!(core0 > 0 && core > 0)) {
      *error = "burger_diameter_m = " + std::to_string(d) + " m must exceed the thickness " + std::to_string(t) + " m";
      return false;
    }
    const double s = core / core0, h = t / nominal.thickness_m;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != b) continue;
      mjtNum* size = m->geom_size + 3 * g;
      mjtNum* pos = m->geom_pos + 3 * g;
      if (m->geom_type[g] == mjGEOM_CYLINDER) {
        // The core, and the marks whose faces sit just inside the patty's.
        const double inset = 0.5 * nominal.thickness_m - std::abs(pos[2]);
        size[0] *= s;
        if (std::abs(pos[2]) > 0) {
          pos[2] = std::copysign(0.5 * t - inset, pos[2]);
        } else {
          size[1] *= h;
        }
        m->geom_rbound[g] = std::sqrt(size[0] * size[0] + size[1] * size[1]);
      } else if (m->geom_type[g] == mjGEOM_CAPSULE) {
        pos[0] *= s;
        pos[1] *= s;
        size[0] *= h;  // radius: half the thickness
        size[1] *= s;  // half-length: the ring stays closed
        m->geom_rbound[g] = size[0] + size[1];
      } else {
        *error = std::string("burger geom ") + (mj_id2name(m, mjOBJ_GEOM, g) ? mj_id2name(m, mjOBJ_GEOM, g) : "?") +
                 " is neither a cylinder nor a capsule; cannot rescale it";
        return false;
      }
    }
  }
  if (!std::isnan(p.burger_mass_kg)) m->body_mass[b] = p.burger_mass_kg;
  // The numerics the judges read: the patty as it now is.
  BurgerSpec now = nominal;
  now.diameter_m = d;
  now.thickness_m = t;
  if (!std::isnan(p.burger_mass_kg)) now.mass_kg = p.burger_mass_kg;
  SetBurgerNumerics(m, now);
  if (!std::isnan(p.burger_mass_kg) || !std::isnan(p.burger_diameter_m) || !std::isnan(p.burger_thickness_m)) {
    const double r = 0.5 * d, mass = m->body_mass[b];
    m->body_inertia[3 * b + 0] = m->body_inertia[3 * b + 1] = mass * (3 * r * r + t * t) / 12.0;
    m->body_inertia[3 * b + 2] = 0.5 * mass * r * r;
  }
  return true;
}

// Each link's mass and inertia scaled together (the same shape, denser or
// lighter), its centre of mass moved in its body frame; joint friction added.
void PerturbArm(mjModel* m, const KitchenLayout& layout, const WorldPerturbation& p) {
  for (int j = 0; j < kNumArmJoints; ++j) {
    const int body = m->jnt_bodyid[layout.joint_id[j]];
    m->body_mass[body] *= p.link_mass_scale[j];
    for (int i = 0; i < 3; ++i) {
      m->body_inertia[3 * body + i] *= p.link_mass_scale[j];
      m->body_ipos[3 * body + i] += p.link_com_offset_m[j][i];
    }
    m->dof_damping[layout.dof_adr[j]] += p.joint_viscous_nm_s_per_rad[j];
    m->dof_frictionloss[layout.dof_adr[j]] += p.joint_coulomb_nm[j];
  }
}

// The overhead camera moved and turned (its rotation in its own frame).
bool MoveOverheadCamera(mjModel* m, const KitchenLayout& layout, const WorldPerturbation& p, std::string* error) {
  if (p.camera_offset_m.isZero() && p.camera_rotation_rad.isZero()) return true;
  const int c = layout.overhead_camera_id;
  if (c < 0) {
    *error = "the model has no overhead camera to move";
    return false;
  }
  for (int i = 0; i < 3; ++i) m->cam_pos[3 * c + i] += p.camera_offset_m[i];
  mjtNum* q = m->cam_quat + 4 * c;
  const Eigen::Quaterniond q0(q[0], q[1], q[2], q[3]);
  const double angle = p.camera_rotation_rad.norm();
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(angle, angle > 0 ? Eigen::Vector3d(p.camera_rotation_rad / angle)
                                                                    : Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond q1 = (q0 * turn).normalized();
  q[0] = q1.w();
  q[1] = q1.x();
  q[2] = q1.y();
  q[3] = q1.z();
  return true;
}

}  // namespace

bool WorldPerturbation::IsValid(std::string* error) const {
  std::string msg;
  CheckInRange(kGrillHeightOffsetM, grill_height_offset_m, &msg) &&
      NanOrInRange(kBladeFriction, blade_friction, &msg) && NanOrInRange(kGrillFriction, grill_friction, &msg) &&
      NanOrInRange(kBurgerMassKg, burger_mass_kg, &msg) && NanOrInRange(kBurgerDiameterM, burger_diameter_m, &msg) &&
      NanOrInRange(kBurgerThicknessM, burger_thickness_m, &msg);
  // The arm, per link and joint; the error names the index.
  for (int j = 0; j < kNumArmJoints && msg.empty(); ++j) {
    CheckInRange(kLinkMassScale, link_mass_scale[j], &msg) &&
        CheckInRange(kLinkComOffsetM, link_com_offset_m[j].norm(), &msg) &&
        CheckInRange(kJointViscous, joint_viscous_nm_s_per_rad[j], &msg) &&
        CheckInRange(kJointCoulomb, joint_coulomb_nm[j], &msg);
    if (!msg.empty()) msg = "link/joint " + std::to_string(j + 1) + ": " + msg;
  }
  if (msg.empty()) {
    CheckInRange(kCameraOffsetM, camera_offset_m.norm(), &msg) &&
        CheckInRange(kCameraRotationRad, camera_rotation_rad.norm(), &msg);
  }
  if (msg.empty()) look.IsValid(&msg);
  if (error) *error = msg;
  return msg.empty();
}

bool ApplyWorldPerturbation(mjModel* m, const KitchenLayout& layout, const WorldPerturbation& p, std::string* error) {
  SPATULA_DEMAND(m != nullptr && error != nullptr);
  if (!p.IsValid(error)) return false;
  m->geom_pos[3 * layout.grill_geom_id + 2] += p.grill_height_offset_m;
  if (!std::isnan(p.blade_friction)) m->geom_friction[3 * layout.blade_geom_id] = p.blade_friction;
  if (!std::isnan(p.grill_friction)) m->geom_friction[3 * layout.grill_geom_id] = p.grill_friction;

  if (!RescaleBurger(m, layout, p, error)) return false;
  PerturbArm(m, layout, p);
  if (!MoveOverheadCamera(m, layout, p, error)) return false;
  if (!ApplySceneLook(m, layout, p.look, error)) return false;
  DataPtr data = MakeData(m);
  mj_setConst(m, data.get());
  return true;
}

}  // namespace spatula::sim
