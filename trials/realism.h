#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/joints.h"
#include "common/quantities.h"
#include "sim/perturbation.h"
#include "sim/tracker.h"
#include "vision/sensor_noise.h"

namespace spatula::trials {

/// How far a cell is from the ideal world the planner assumes: the
/// imperfections every real cell has, as distributions each trial draws from.
/// The robot is never told a draw: the simulated world and sensors are built
/// from it, the planner, the landing aim, the controller's model and the
/// detector keep the nominal values.
struct RealismProfile {
  std::string name = "ideal";
  // The overhead camera's calibration error (extrinsics), one sigma per axis.
  double camera_position_sigma_m = 0;
  double camera_rotation_sigma_rad = 0;
  // Its sensor: read noise (one sigma) and exposure, uniform in 1 +- this.
  double pixel_noise_grey = 0;
  double exposure_variation = 0;
  // Joint sensing and the servo loop.
  double encoder_noise_rad = 0;
  double encoder_resolution_rad = 0;
  bool velocity_from_encoder = false;
  int control_delay_min_steps = 0, control_delay_max_steps = 0;  ///< uniform integer, 1 ms steps
  // The arm as built: each link's mass uniform in 1 +- this, its centre of
  // mass uniform in +- this per axis (m); joint friction per joint, each
  // drawn uniform in [lo, hi] times these nominal values.
  double link_mass_variation = 0;
  double link_com_offset_m = 0;
  JointVec<double> joint_viscous_nm_s_per_rad = JointVec<double>::Zero();
  JointVec<double> joint_coulomb_nm = JointVec<double>::Zero();
  double joint_friction_scale_lo = 1, joint_friction_scale_hi = 1;
  // The patty's thickness, uniform in [lo, hi], m (0, 0: the model's).
  double burger_thickness_lo_m = 0, burger_thickness_hi_m = 0;
  // The scene the overhead camera sees (sim/scene_look.h), each uniform in
  // [lo, hi]; (0, 0): the model's. The lights' intensity times the model's,
  // their colour temperature, K, and the ceiling light's tilt off straight
  // down, rad (its azimuth uniform all round); the patty's raw face shade
  // (0 pink, 1 grey-brown) and seared face shade (0 golden, 1 dark brown).
  double light_scale_lo = 0, light_scale_hi = 0;
  double light_temperature_lo_k = 0, light_temperature_hi_k = 0;
  double light_tilt_lo_rad = 0, light_tilt_hi_rad = 0;
  double raw_shade_lo = 0, raw_shade_hi = 0;
  double seared_shade_lo = 0, seared_shade_hi = 0;

  bool IsValid(std::string* error) const;
};

// The servo latency the robot is told: a cell is sold with a nominal
// latency and its servo's true one lies around it.
/// The nominal servo latency of a cell of `profile`, 1 ms steps: the middle
/// of control_delay_steps, rounded down (ideal 0, paper 1-2 ms: 1,
/// industrial 2-8 ms: 5). The robot is told it unless a scenario's
/// belief.control_delay_steps says otherwise. Down, because the predictor
/// told less than the truth degrades more gently than told more
/// (sim/servo_controller.h).
int NominalControlDelaySteps(const RealismProfile& profile);

/// One number (or [lo, hi] range) of a profile that a scenario's `realism:`
/// mapping may set, with its allowed range; RealismProfile::IsValid checks
/// the same table. The integer delay and the velocity switch are set apart
/// (control_delay_steps, velocity_from_encoder).
struct RealismSetting {
  const char* key;
  double RealismProfile::*lo;
  double RealismProfile::*hi;  ///< nullptr: one number; else a range [lo, hi]
  const Quantity* quantity;    ///< allowed values and unit (common/quantities.h)
  const char* doc;             ///< one line, for the scenario reference
};
const std::vector<RealismSetting>& RealismSettings();
/// The allowed control delay, 1 ms steps.
inline constexpr int kMaxControlDelaySteps = static_cast<int>(kControlDelaySteps.hi);

/// The perfect world: exact sensing, no delay, the arm and camera as drawn.
RealismProfile IdealProfile();
/// A calibrated industrial cell (values and their reasons in
/// scenarios/README.md, "Realism profiles").
RealismProfile PaperProfile();
/// An ordinary cell, about twice as imperfect as `paper`: a servo streaming
/// at several milliseconds, a camera calibrated once and left, changing
/// light, the arm's masses and friction less well known (values and their
/// reasons in scenarios/README.md, "Realism profiles").
RealismProfile IndustrialProfile();
/// The profiles' names, in the order messages list them: "paper", "ideal",
/// "industrial".
const std::vector<std::string>& RealismProfileNames();
/// RealismProfileNames() joined by ", " (for messages and the reference).
std::string RealismProfileNameList();
/// The profile named `name` (one of RealismProfileNames); false if there is none.
bool ProfileByName(const std::string& name, RealismProfile* profile);

/// One trial's draw from a profile.
struct RealismDraw {
  /// The arm, camera and burger-thickness parts of the true world (the rest
  /// of sim::WorldPerturbation is left at its defaults).
  sim::WorldPerturbation world;
  sim::JointSensing sensing;
  vision::SensorNoise camera;
};

/// Draws from `profile` with `seed`: the same seed gives the same draw.
RealismDraw DrawRealism(const RealismProfile& profile, uint64_t seed);

/// Adds the draw's part of the true world (the arm as built, the camera
/// where it truly is, the patty's thickness when drawn) to `*truth`, leaving
/// its other fields (placement, frictions, mass, diameter, grill) as they are.
void AddToTruth(const RealismDraw& draw, sim::WorldPerturbation* truth);

/// The profile's settings and the draw, as recorded under `realism` in a
/// trial record.
nlohmann::json RealismToJson(const RealismProfile& profile, const RealismDraw& draw);

}  // namespace spatula::trials
