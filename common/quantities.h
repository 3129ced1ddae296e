#pragma once

#include <limits>
#include <string>

namespace spatula {

/// A quantity whose value spatula validates, with the one range that every
/// layer accepts: the scenario parser, the command line and the libraries'
/// option checks all take it from here, so that the same value is rejected
/// everywhere with the same message.
struct Quantity {
  const char* name;  ///< as messages name it, e.g. "blade_friction"
  const char* unit;  ///< SI unit ("" for a plain number)
  double lo, hi;     ///< the closed range [lo, hi] allowed; hi may be infinite
  bool odd_integer = false;  ///< the value must moreover be an odd integer
};

// A success rate a scenario's `expect:` asks for (a fraction of trials).
inline constexpr Quantity kMinSuccessRate{"min_rate", "", 0.0, 1.0};

// Friction coefficients, friction[0] of the geoms the patty touches. The
// planner's friction cone uses the blade's (PlannerOptions::mu). Below 0.05
// nothing holds the patty; above 2 no kitchen surface grips.
inline constexpr Quantity kBladeFriction{"blade_friction", "", 0.05, 2.0};
inline constexpr Quantity kGrillFriction{"grill_friction", "", 0.05, 2.0};

// The patty (Section II-C): beef burgers from a slider to a large one.
inline constexpr Quantity kBurgerMassKg{"burger_mass_kg", "kg", 0.02, 0.5};
inline constexpr Quantity kBurgerDiameterM{"burger_diameter_m", "m", 0.06, 0.14};
inline constexpr Quantity kBurgerThicknessM{"burger_thickness_m", "m", 0.005, 0.03};
/// The grill height a robot may be told (trials/belief.h), m, world; a
/// scenario's is checked against the model's grill besides.
inline constexpr Quantity kBeliefGrillHeightM{"grill_height_m", "m", 0.0, 1.0};

// How a trial's world differs from the model (sim/perturbation.h). The true
// grill top moves by kGrillHeightOffsetM at most: a scenario location's z may
// differ from the model's grill height by kLocationHeightOffsetM, and each
// trial draws a further offset within +-kGrillHeightSpreadM.
inline constexpr Quantity kGrillHeightOffsetM{"grill_height_offset_m", "m", -0.01, 0.01};
// The arm and camera as built, against the MJCF and the calibration
// (sim/perturbation.h; trials/realism.h draws them).
inline constexpr Quantity kLinkMassScale{"link_mass_scale", "", 0.5, 1.5};
inline constexpr Quantity kLinkComOffsetM{"link_com_offset_m", "m", 0.0, 0.05};  // its length
inline constexpr Quantity kJointViscous{"joint_viscous_nm_s_per_rad", "N m s/rad", 0.0, 100.0};
inline constexpr Quantity kJointCoulomb{"joint_coulomb_nm", "N m", 0.0, 50.0};
inline constexpr Quantity kCameraOffsetM{"camera_offset_m", "m", 0.0, 0.05};           // its length
inline constexpr Quantity kCameraRotationRad{"camera_rotation_rad", "rad", 0.0, 0.05};  // its angle
inline constexpr Quantity kLocationHeightOffsetM{"location_height_offset_m", "m", -0.005, 0.005};
inline constexpr Quantity kGrillHeightSpreadM{"grill_height_spread_m", "m", 0.0, 0.005};
static_assert(kLocationHeightOffsetM.hi + kGrillHeightSpreadM.hi <= kGrillHeightOffsetM.hi &&
                  kLocationHeightOffsetM.lo - kGrillHeightSpreadM.hi >= kGrillHeightOffsetM.lo,
              "a location's height offset plus the drawn spread must be a valid grill height offset");
// A realism profile's distributions (trials/realism.h): how far a cell is
// from the ideal world, each a sigma, a spread or a [lo, hi] scale.
inline constexpr Quantity kCameraPositionSigmaM{"camera_position_sigma_m", "m", 0.0, 0.01};
inline constexpr Quantity kCameraRotationSigmaRad{"camera_rotation_sigma_rad", "rad", 0.0, 0.01};
inline constexpr Quantity kPixelNoiseGrey{"pixel_noise_grey", "grey levels", 0.0, 20.0};
inline constexpr Quantity kExposureVariation{"exposure_variation", "", 0.0, 0.5};
inline constexpr Quantity kEncoderNoiseRad{"encoder_noise_rad", "rad", 0.0, 0.001};
inline constexpr Quantity kEncoderResolutionRad{"encoder_resolution_rad", "rad", 0.0, 0.001};
inline constexpr Quantity kLinkMassVariation{"link_mass_variation", "", 0.0, 0.3};
/// Each link's centre of mass drawn uniformly in +- this per axis.
inline constexpr Quantity kLinkComSpreadM{"link_com_offset_m", "m", 0.0, 0.02};
inline constexpr Quantity kJointFrictionScale{"joint_friction_scale", "", 0.0, 3.0};
/// The servo loop's delay, 1 ms steps.
inline constexpr Quantity kControlDelaySteps{"control_delay_steps", "", 0, 10};
/// Placement: a trial's burger lies uniformly within this radius of its location.
inline constexpr Quantity kPlacementRadiusM{"placement_radius_m", "m", 0.0, 0.05};

// Planner options (planner/world.h PlannerOptions).
/// N + 1 collocation nodes; N even for Hermite-Simpson intervals (Fig. 5: 21).
inline constexpr Quantity kNumNodes{"num_nodes", "", 5, 61, /*odd_integer=*/true};
/// Constraint 7's output convergence rate epsilon.
inline constexpr Quantity kOutputRate{"epsilon", "1/s", 0.1, 100.0};
/// Cost weight on T besides sum u^2 (0: the paper's eq. (6)).
inline constexpr Quantity kTimeWeight{"time_weight", "", 0.0, std::numeric_limits<double>::infinity()};
/// Cost weight on joint speed squared besides sum u^2 (0: the paper's eq. (6)).
inline constexpr Quantity kVelocityWeight{"velocity_weight", "", 0.0, 1e6};
/// o*_y of Constraint 10.
inline constexpr Quantity kScoopPitchRad{"scoop_pitch_rad", "rad", 0.05, 1.2};
inline constexpr Quantity kScoopMaxDurationS{"scoop_max_duration_s", "s", 0.25, 2.0};
inline constexpr Quantity kScoopApproachM{"scoop_approach_m", "m", 0.0, 0.05};
inline constexpr Quantity kScoopPressM{"scoop_press_m", "m", 0.0, 0.005};
/// Yaw of the scoop's approach off world +x: the flip's blade-direction bound
/// (Constraint 14, its x component >= 0.6) leaves room up to about 0.9 rad.
inline constexpr Quantity kApproachYawRad{"approach_yaw_rad", "rad", -0.6, 0.6};
/// go_to's descent band across the approach line (infinite: none).
inline constexpr Quantity kApproachLineBandM{"approach_line_band_m", "m", 0.001, 0.1};
/// Share of the flip's nodes that keep the cone (Constraint 14: 0.6).
inline constexpr Quantity kFlipContactFraction{"flip_contact_fraction", "", 0.3, 1.0};
/// Cap on the blade's height above the grill in the flip; an infinite cap
/// (no cap) is allowed besides this range.
inline constexpr Quantity kFlipMaxHeightM{"flip_max_height_m", "m", 0.15, 1.0};

// Scenario files (scenarios/scenario.h).
inline constexpr Quantity kTrialsPerLocation{"trials", "", 1, 1000};
inline constexpr Quantity kSeed{"seed", "", 0, 9007199254740992.0};  // 2^53: exact in a double
/// A location's or waypoint's coordinate, m, world: the kitchen's scale.
inline constexpr Quantity kPointCoordinateM{"coordinate", "m", -2.0, 2.0};
/// Points along one axis of a `locations: {grid: ...}`.
inline constexpr Quantity kGridPointsPerAxis{"grid points", "", 1, 100};
/// Points of a `locations: {random: ...}` (the total points limit applies besides).
inline constexpr Quantity kRandomLocationCount{"count", "", 1, 10000};
/// Flip judge: landing margin in x and y (the paper: 5 cm).
inline constexpr Quantity kLandingMarginM{"landing_margin_m", "m", 0.005, 0.5};
inline constexpr Quantity kTrialTimeoutS{"trial_timeout_s", "s", 1.0, 3600.0};
// Service scenarios (a shift of several patties; trials/service.h).
/// Independent shifts of one service scenario.
inline constexpr Quantity kShifts{"shifts", "", 1, 100};
/// Cooking time of one side of a patty: a thin smash patty to a thick one.
inline constexpr Quantity kCookTimeS{"cook_s", "s", 5.0, 600.0};
/// When a patty is put down, shift time: within an hour's shift.
inline constexpr Quantity kPutDownTimeS{"at_s", "s", 0.0, 3600.0};
/// The planning time a task costs on a shift's clock (0: the measured wall time).
inline constexpr Quantity kPlanningChargeS{"planning_charge_s", "s", 0.0, 60.0};
/// How long a shift runs past the last patty's due transfer at the latest.
inline constexpr Quantity kOverrunS{"overrun_s", "s", 0.0, 600.0};
/// How far a service's scoop may turn its approach to clear a neighbour:
/// up to the planner's approach yaw bound.
inline constexpr Quantity kMaxApproachYawRad{"max_approach_yaw_rad", "rad", 0.0, kApproachYawRad.hi};
/// Wall-time limit of one shift's process (a shift plans and simulates many tasks).
inline constexpr Quantity kShiftTimeoutS{"shift_timeout_s", "s", 1.0, 86400.0};

/// "[0.05, 2]", or "[0, 0.005] m" for a quantity with a unit.
std::string RangeText(const Quantity& quantity);

/// True when `value` is finite, within [lo, hi] and (if asked) an odd
/// integer. Otherwise false and `*error` (if not null) names the quantity,
/// the value and the range: "blade_friction = 5 is out of range [0.05, 2]",
/// "scoop_press_m = 0.01 m is out of range [0, 0.005] m",
/// "blade_friction = nan is not a finite number; allowed: [0.05, 2]",
/// "num_nodes = 20 is not odd; allowed: odd integers in [5, 61]".
bool CheckInRange(const Quantity& quantity, double value, std::string* error);
/// NaN (an optional value left unset: "the model's") or CheckInRange.
bool NanOrInRange(const Quantity& quantity, double value, std::string* error);

}  // namespace spatula
