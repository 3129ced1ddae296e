#include "sim/kitchen.h"

#include <vector>

#include "common/demand.h"

namespace spatula::sim {
namespace {

int Find(const mjModel* m, mjtObj type, const char* name, const char* what,
         std::vector<std::string>* missing) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) missing->push_back(std::string(what) + " '" + name + "'");
  return id;
}

double Numeric(const mjModel* m, const char* name, double fallback) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  return (id >= 0 && m->numeric_size[id] >= 1) ? m->numeric_data[m->numeric_adr[id]] : fallback;
}

}  // namespace

BurgerSpec BurgerFromModel(const mjModel* m) {
  BurgerSpec b;
  b.diameter_m = Numeric(m, "burger_diameter", b.diameter_m);
  b.thickness_m = Numeric(m, "burger_thickness", b.thickness_m);
  b.mass_kg = Numeric(m, "burger_mass", b.mass_kg);
  return b;
}

bool ResolveKitchenLayout(const mjModel* m, const std::string& file,
                          KitchenLayout* layout, std::string* error) {
  SPATULA_DEMAND(m != nullptr && layout != nullptr && error != nullptr);
  std::vector<std::string> missing;
  KitchenLayout out;

  for (int i = 0; i < kNumArmJoints; ++i) {
    out.joint_id[i] = Find(m, mjOBJ_JOINT, kJointNames[i], "joint", &missing);
    if (out.joint_id[i] >= 0) {
      if (m->jnt_type[out.joint_id[i]] != mjJNT_HINGE) {
        missing.push_back(std::string("joint '") + kJointNames[i] +
                          "' must be a hinge");
      }
      out.qpos_adr[i] = m->jnt_qposadr[out.joint_id[i]];
      out.dof_adr[i] = m->jnt_dofadr[out.joint_id[i]];
    }
    out.actuator_id[i] = Find(m, mjOBJ_ACTUATOR, kMotorNames[i], "actuator", &missing);
    if (out.actuator_id[i] >= 0 && out.joint_id[i] >= 0 &&
        (m->actuator_trntype[out.actuator_id[i]] != mjTRN_JOINT ||
         m->actuator_trnid[2 * out.actuator_id[i]] != out.joint_id[i])) {
      missing.push_back(std::string("actuator '") + kMotorNames[i] +
                        "' must drive joint '" + kJointNames[i] + "'");
    }
  }
  out.site_id = Find(m, mjOBJ_SITE, kSpatulaSiteName, "site", &missing);
  out.blade_geom_id = Find(m, mjOBJ_GEOM, kBladeGeomName, "geom", &missing);
  out.grill_geom_id = Find(m, mjOBJ_GEOM, kGrillGeomName, "geom", &missing);
  out.burger_body_id = Find(m, mjOBJ_BODY, kBurgerBodyName, "body", &missing);
  out.burger_joint_id = Find(m, mjOBJ_JOINT, kBurgerJointName, "joint", &missing);
  out.overhead_camera_id = Find(m, mjOBJ_CAMERA, kOverheadCameraName, "camera", &missing);
  out.home_key_id = Find(m, mjOBJ_KEY, kHomeKeyName, "keyframe", &missing);

  if (out.grill_geom_id >= 0) {
    const int g = out.grill_geom_id;
    if (m->geom_type[g] != mjGEOM_BOX || m->geom_bodyid[g] != 0) {
      missing.push_back("geom 'grill' must be a box in the worldbody");
    } else {
      // Top face of an axis-aligned box (the grill is not rotated).
      out.grill_height_m = m->geom_pos[3 * g + 2] + m->geom_size[3 * g + 2];
    }
  }
  if (out.blade_geom_id >= 0) {
    const int b = out.blade_geom_id;
    if (m->geom_type[b] != mjGEOM_BOX) {
      missing.push_back("geom 'blade' must be a box");
    } else {
      out.blade_length_m = 2 * m->geom_size[3 * b + 0];
      out.blade_width_m = 2 * m->geom_size[3 * b + 1];
      out.blade_thickness_m = 2 * m->geom_size[3 * b + 2];
    }
  }
  if (out.burger_joint_id >= 0 && m->jnt_type[out.burger_joint_id] != mjJNT_FREE) {
    missing.push_back("joint 'burger_free' must be a free joint");
  }
  const int speed = mj_name2id(m, mjOBJ_NUMERIC, kSpeedLimitsNumeric);
  if (speed < 0 || m->numeric_size[speed] != kNumArmJoints) {
    missing.push_back(std::string("custom numeric '") + kSpeedLimitsNumeric +
                      "' with 6 values (joint speed limits, rad/s)");
  } else {
    for (int i = 0; i < kNumArmJoints; ++i) {
      out.speed_limit_rad_s[i] = m->numeric_data[m->numeric_adr[speed] + i];
    }
  }

  if (!missing.empty()) {
    std::string msg = "model " + file + " is not a spatula kitchen world; missing or wrong:";
    for (const std::string& s : missing) msg += "\n  - " + s;
    *error = msg;
    return false;
  }
  *layout = out;
  return true;
}

}  // namespace spatula::sim
