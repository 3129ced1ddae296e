#pragma once

#include <limits>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/kitchen.h"

namespace spatula::sim {

/// What a geom is, for contact bookkeeping.
enum class GeomRole {
  kBlade,        ///< the spatula's blade: the one robot geom that may touch the world and the burger
  kHandle,       ///< the spatula's other geoms (handle_shank, handle_leg): must touch nothing
  kRobotLink,    ///< geoms of link1..link6: must touch nothing
  kBurger,       ///< any geom of the burger body
  kGrill,
  kEnvironment,  ///< walls, tray, counter and anything else of the world body
  kOther,
};

/// A contact of a robot geom other than the blade (an arm link or the
/// spatula's handle) with the world (grill, walls, tray, counter) or the
/// burger. It fails the stage it happens in, and the trial.
struct BadContact {
  double t_s = 0;          ///< first time seen, s
  std::string robot_geom;  ///< name of the link or handle geom
  std::string other_geom;  ///< name of what it touched
  std::string segment;     ///< the trajectory segment it was seen in ("hold" after the end); empty if unknown
};

/// One line: "handle_leg touches grill at t = 2.345 s (scoop)".
std::string DescribeBadContact(const BadContact& contact);

/// The burger's contacts in one simulator state.
struct ContactState {
  bool burger_blade = false;   ///< a burger geom touches the blade
  bool burger_grill = false;   ///< a burger geom touches the grill
  bool burger_handle = false;  ///< a burger geom touches the shank or leg
  bool burger_environment = false;  ///< a burger geom touches a wall, the tray or the counter
  bool burger_tray = false;  ///< a burger geom touches the tray (kTrayGeomName; burger_environment too)
  std::vector<BadContact> bad;
};

/// The side tray finished burgers go on (optional in a kitchen model).
inline constexpr const char* kTrayGeomName = "tray";

/// Classifies the kitchen's geoms once and then each state's contact list.
class ContactClassifier {
 public:
  ContactClassifier(const mjModel* model, const KitchenLayout& layout);
  GeomRole role(int geom_id) const { return roles_[geom_id]; }
  /// Reads `data->contact` (after a step or mj_forward). `t_s` stamps bad contacts.
  ContactState Classify(const mjData* data, double t_s) const;

 private:
  const mjModel* model_;
  std::vector<GeomRole> roles_;
  int tray_geom_id_ = -1;  ///< -1: the model has no tray
};

/// Accumulates bad contacts over a run, one entry per distinct geom pair and
/// segment (the first time it was seen in that segment).
class BadContactLog {
 public:
  /// Books `contacts`, seen in `segment`.
  void Add(const std::vector<BadContact>& contacts, const std::string& segment = "");
  const std::vector<BadContact>& contacts() const { return contacts_; }

 private:
  std::vector<BadContact> contacts_;
};

/// The burger's contacts over a sliding window: a body resting on another
/// sits at the contact's zero distance and loses and regains its contacts
/// from step to step, so "it touches" means "it touched in the last moment".
class BurgerContactWindow {
 public:
  /// Books the contacts of the state at time `t_s`.
  void Add(const ContactState& contacts, double t_s);
  /// Whether the burger touched the blade (the grill) in (t_s - window_s, t_s].
  bool TouchedBlade(double t_s, double window_s) const { return Within(last_blade_s_, t_s, window_s); }
  bool TouchedGrill(double t_s, double window_s) const { return Within(last_grill_s_, t_s, window_s); }
  bool TouchedTray(double t_s, double window_s) const { return Within(last_tray_s_, t_s, window_s); }

 private:
  static bool Within(double last_s, double t_s, double window_s);
  double last_blade_s_ = -std::numeric_limits<double>::infinity();  ///< never yet
  double last_grill_s_ = -std::numeric_limits<double>::infinity();
  double last_tray_s_ = -std::numeric_limits<double>::infinity();
};

}  // namespace spatula::sim
