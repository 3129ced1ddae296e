#include "sim/kitchen.h"

#include <string>
#include <utility>
#include <vector>

#include "common/demand.h"
#include "common/quantities.h"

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

// Reads custom numeric `name` of exactly `size` values into `out`, or notes
// it as missing with what it should hold (and return false).
bool ReadNumeric(const mjModel* m, const char* name, int size, const char* what, double* out,
                 std::vector<std::string>* missing) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  if (id < 0 || m->numeric_size[id] != size) {
    missing->push_back(std::string("custom numeric '") + name + "' with " + std::to_string(size) + " value" +
                       (size == 1 ? "" : "s") + " (" + what + ")");
    return false;
  }
  for (int i = 0; i < size; ++i) out[i] = m->numeric_data[m->numeric_adr[id] + i];
  return true;
}

}  // namespace

BurgerSpec BurgerFromModel(const mjModel* m) {
  BurgerSpec b;
  b.diameter_m = Numeric(m, "burger_diameter", b.diameter_m);
  b.thickness_m = Numeric(m, "burger_thickness", b.thickness_m);
  b.mass_kg = Numeric(m, "burger_mass", b.mass_kg);
  return b;
}

void SetBurgerNumerics(mjModel* m, const BurgerSpec& burger) {
  auto set = [m](const char* name, double value) {
    const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
    if (id >= 0 && m->numeric_size[id] >= 1) m->numeric_data[m->numeric_adr[id]] = value;
  };
  set("burger_diameter", burger.diameter_m);
  set("burger_thickness", burger.thickness_m);
  set("burger_mass", burger.mass_kg);
}

void BurgerRangeOnGrill(const KitchenLayout& layout, double burger_radius_m, Eigen::Vector2d* x_m,
                        Eigen::Vector2d* y_m) {
  SPATULA_DEMAND(x_m != nullptr && y_m != nullptr);
  const double inset_m = burger_radius_m + layout.grill_edge_margin_m;
  *x_m = Eigen::Vector2d(layout.grill_x_m[0] + inset_m, layout.grill_x_m[1] - inset_m);
  *y_m = Eigen::Vector2d(layout.grill_y_m[0] + inset_m, layout.grill_y_m[1] - inset_m);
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
      const mjtNum* pos = m->geom_pos + 3 * g;
      const mjtNum* size = m->geom_size + 3 * g;
      out.grill_height_m = pos[2] + size[2];
      out.grill_x_m = Eigen::Vector2d(pos[0] - size[0], pos[0] + size[0]);
      out.grill_y_m = Eigen::Vector2d(pos[1] - size[1], pos[1] + size[1]);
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

  // The world's facts the planner needs: where the arm reaches a burger, how
  // far inside the grill's edge it lies, the spatula's workspace box.
  if (ReadNumeric(m, kGrillReachXNumeric, 2, "x range of a burger's centre the arm reaches, m",
                  out.grill_reach_x_m.data(), &missing) &&
      !(out.grill_reach_x_m[0] < out.grill_reach_x_m[1])) {
    missing.push_back(std::string("custom numeric '") + kGrillReachXNumeric + "' must be lower < upper");
  }
  if (ReadNumeric(m, kGrillReachYNumeric, 2, "y range of a burger's centre the arm reaches, m",
                  out.grill_reach_y_m.data(), &missing) &&
      !(out.grill_reach_y_m[0] < out.grill_reach_y_m[1])) {
    missing.push_back(std::string("custom numeric '") + kGrillReachYNumeric + "' must be lower < upper");
  }
  if (ReadNumeric(m, kGrillEdgeMarginNumeric, 1, "how far inside the grill's edge a burger's rim stays, m",
                  &out.grill_edge_margin_m, &missing) &&
      !(out.grill_edge_margin_m >= 0)) {
    missing.push_back(std::string("custom numeric '") + kGrillEdgeMarginNumeric + "' must be >= 0");
  }
  const bool lower = ReadNumeric(m, kWorkspaceLowerNumeric, 3, "lower corner of the spatula's workspace box, m",
                                 out.workspace_lower_m.data(), &missing);
  const bool upper = ReadNumeric(m, kWorkspaceUpperNumeric, 3, "upper corner of the spatula's workspace box, m",
                                 out.workspace_upper_m.data(), &missing);
  if (lower && upper && !(out.workspace_lower_m.array() < out.workspace_upper_m.array()).all()) {
    missing.push_back(std::string("custom numerics '") + kWorkspaceLowerNumeric + "' < '" + kWorkspaceUpperNumeric +
                      "' in x, y and z");
  }
  // The burger the model describes must be one spatula accepts.
  const BurgerSpec burger = BurgerFromModel(m);
  for (const auto& [quantity, value] : {std::pair{kBurgerDiameterM, burger.diameter_m},
                                        std::pair{kBurgerThicknessM, burger.thickness_m},
                                        std::pair{kBurgerMassKg, burger.mass_kg}}) {
    std::string why;
    if (!CheckInRange(quantity, value, &why)) missing.push_back("burger: " + why);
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
