#pragma once

#include <limits>
#include <string>

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "sim/kitchen.h"
#include "sim/perturbation.h"

namespace spatula::trials {

/// What the robot believes of the world it works in: the only world facts
/// the planner, the landing aim's forward model, the controller and the
/// detector are given. The simulated world (the truth) is built apart from
/// it, from a sim::WorldPerturbation, and is never shown to them. NaN: the
/// MJCF's nominal value.
struct Belief {
  double blade_friction = std::numeric_limits<double>::quiet_NaN();  ///< the planner's cone uses it
  double grill_friction = std::numeric_limits<double>::quiet_NaN();
  double burger_mass_kg = std::numeric_limits<double>::quiet_NaN();
  double burger_diameter_m = std::numeric_limits<double>::quiet_NaN();
  double burger_thickness_m = std::numeric_limits<double>::quiet_NaN();
  /// The grill's top face, m, world; NaN: the z of the location the trial
  /// is given (Table I gives it per row), else the model's.
  double grill_height_m = std::numeric_limits<double>::quiet_NaN();
  /// The servo latency the controller is told and compensates, 1 ms steps
  /// (the cell's nominal; the truth is drawn around it,
  /// JointSensing::control_delay_steps); -1: unset, resolved to 0 (a
  /// scenario fills it with its realism profile's nominal first).
  int control_delay_steps = -1;
  /// False with a message naming the field, its value and the allowed range.
  bool IsValid(std::string* error) const;
};

/// The believed world: `nominal` (a kitchen resolved into `layout`) changed
/// by `belief` with sim::ApplyWorldPerturbation, its layout resolved again
/// into `*believed_layout`, and `*resolved` filled with every value, none
/// NaN. `model_path` names the file in messages. False with a message.
bool MakeBelievedModel(mjModel* nominal, const std::string& model_path, const Belief& belief,
                       sim::KitchenLayout* believed_layout, Belief* resolved, std::string* error);

/// The belief as recorded under `belief` in a trial record (NaN and an
/// unset latency as null).
nlohmann::json BeliefToJson(const Belief& belief);

}  // namespace spatula::trials
