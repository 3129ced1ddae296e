#include "sim/contacts.h"

#include <cstdio>
#include <cstring>

namespace spatula::sim {
namespace {

bool NameIs(const mjModel* m, int type, int id, const char* name) {
  const char* n = mj_id2name(m, type, id);
  return n != nullptr && std::strcmp(n, name) == 0;
}

std::string GeomName(const mjModel* m, int g) {
  const char* n = mj_id2name(m, mjOBJ_GEOM, g);
  return n ? n : "geom " + std::to_string(g);
}

// Robot geoms that must touch nothing.
bool IsGuarded(GeomRole r) { return r == GeomRole::kRobotLink || r == GeomRole::kHandle; }
bool IsRobot(GeomRole r) { return IsGuarded(r) || r == GeomRole::kBlade; }

}  // namespace

ContactClassifier::ContactClassifier(const mjModel* model, const KitchenLayout& layout)
    : model_(model), roles_(model->ngeom, GeomRole::kOther),
      tray_geom_id_(mj_name2id(model, mjOBJ_GEOM, kTrayGeomName)) {
  for (int g = 0; g < model->ngeom; ++g) {
    const int body = model->geom_bodyid[g];
    if (g == layout.blade_geom_id) {
      roles_[g] = GeomRole::kBlade;
    } else if (g == layout.grill_geom_id) {
      roles_[g] = GeomRole::kGrill;
    } else if (body == layout.burger_body_id) {
      roles_[g] = GeomRole::kBurger;
    } else if (NameIs(model, mjOBJ_BODY, body, "spatula")) {
      roles_[g] = GeomRole::kHandle;
    } else if (body == 0) {
      roles_[g] = GeomRole::kEnvironment;
    } else {
      // The arm: link1..link6 (any body between the world and the spatula).
      for (int b = 1; b <= 6; ++b) {
        if (NameIs(model, mjOBJ_BODY, body, ("link" + std::to_string(b)).c_str())) roles_[g] = GeomRole::kRobotLink;
      }
    }
  }
}

ContactState ContactClassifier::Classify(const mjData* data, double t_s) const {
  ContactState out;
  for (int i = 0; i < data->ncon; ++i) {
    const mjContact& c = data->contact[i];
    if (c.exclude != 0) continue;  // not active in the solver
    int g1 = c.geom1, g2 = c.geom2;
    GeomRole r1 = roles_[g1], r2 = roles_[g2];
    if (r2 == GeomRole::kBurger) {
      std::swap(g1, g2);
      std::swap(r1, r2);
    }
    if (r1 == GeomRole::kBurger) {
      out.burger_blade |= r2 == GeomRole::kBlade;
      out.burger_grill |= r2 == GeomRole::kGrill;
      out.burger_handle |= r2 == GeomRole::kHandle;
      out.burger_environment |= r2 == GeomRole::kEnvironment;
      out.burger_tray |= g2 == tray_geom_id_ && tray_geom_id_ >= 0;
    }
    // A link or the handle touching anything it can collide with (the
    // world or the burger); only the blade may. Robot geoms never collide
    // with each other (collision bits, sim/models/kitchen.xml).
    if (IsGuarded(r2)) {
      std::swap(g1, g2);
      std::swap(r1, r2);
    }
    if (IsGuarded(r1) && !IsRobot(r2)) out.bad.push_back({t_s, GeomName(model_, g1), GeomName(model_, g2), ""});
  }
  return out;
}

std::string DescribeBadContact(const BadContact& c) {
  char t[32];
  std::snprintf(t, sizeof t, "%.3f", c.t_s);
  return c.robot_geom + " touches " + c.other_geom + " at t = " + t + " s" +
         (c.segment.empty() ? "" : " (" + c.segment + ")");
}

void BadContactLog::Add(const std::vector<BadContact>& contacts, const std::string& segment) {
  for (BadContact c : contacts) {
    c.segment = segment;
    bool seen = false;
    for (const BadContact& s : contacts_) {
      seen |= s.robot_geom == c.robot_geom && s.other_geom == c.other_geom && s.segment == c.segment;
    }
    if (!seen) contacts_.push_back(c);
  }
}

void BurgerContactWindow::Add(const ContactState& contacts, double t_s) {
  if (contacts.burger_blade) last_blade_s_ = t_s;
  if (contacts.burger_grill) last_grill_s_ = t_s;
  if (contacts.burger_tray) last_tray_s_ = t_s;
}

bool BurgerContactWindow::Within(double last_s, double t_s, double window_s) {
  // The window is (t - w, t]; step times carry rounding, hence the 1 ns.
  constexpr double kTimeEpsS = 1e-9;
  return last_s > t_s - window_s && last_s <= t_s + kTimeEpsS;
}

}  // namespace spatula::sim
