#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/kitchen.h"

namespace spatula::sim {

/// What a geom is, for contact bookkeeping.
enum class GeomRole {
  kBlade,        ///< the spatula's blade
  kHandle,       ///< the spatula's other geoms (shank, leg)
  kRobotLink,    ///< geoms of link1..link6: must touch nothing
  kBurger,       ///< any geom of the burger body
  kGrill,
  kEnvironment,  ///< walls, tray, counter and anything else of the world body
  kOther,
};

/// A contact of a robot link with the world or the burger (fails a trial).
struct BadContact {
  double t_s = 0;          ///< first time seen, s
  std::string robot_geom;  ///< name of the link geom
  std::string other_geom;  ///< name of what it touched
};

/// The burger's contacts in one simulator state.
struct ContactState {
  bool burger_blade = false;   ///< a burger geom touches the blade
  bool burger_grill = false;   ///< a burger geom touches the grill
  bool burger_handle = false;  ///< a burger geom touches the shank or leg
  bool burger_environment = false;  ///< a burger geom touches a wall, the tray or the counter
  std::vector<BadContact> bad;
};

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
};

/// Accumulates bad contacts over a run, one entry per distinct geom pair
/// (the first time it was seen).
class BadContactLog {
 public:
  void Add(const std::vector<BadContact>& contacts);
  const std::vector<BadContact>& contacts() const { return contacts_; }

 private:
  std::vector<BadContact> contacts_;
};

}  // namespace spatula::sim
