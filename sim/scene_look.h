#pragma once

#include <limits>
#include <string>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "common/quantities.h"
#include "sim/kitchen.h"

namespace spatula {

// The scene the overhead camera sees (trials/realism.h draws it): the
// lights' intensity against the model's (a dim hood lamp to a bright
// pass), their colour temperature (a candle's 1500 K to an overcast sky's
// 10000 K), the ceiling light's tilt off straight down, and a patty's shade
// (0: a fresh raw or golden face, 1: grey-brown or dark brown).
inline constexpr Quantity kLightScale{"light_scale", "", 0.2, 2.0};
inline constexpr Quantity kLightTemperatureK{"light_temperature_k", "K", 1500.0, 10000.0};
inline constexpr Quantity kLightTiltRad{"light_tilt_rad", "rad", 0.0, 1.2};
inline constexpr Quantity kPattyShade{"patty_shade", "", 0.0, 1.0};

}  // namespace spatula

namespace spatula::sim {

/// How the kitchen looks to the overhead camera in one trial, against the
/// model: its lights (intensity, colour temperature, the ceiling light's
/// direction) and its patties' colours. NaN (or a zero direction) keeps the
/// model's. Only the true world is given one; the detector is told none of
/// it.
struct SceneLook {
  /// The headlight's and every model light's ambient and diffuse colour
  /// times this (kLightScale above).
  double light_scale = std::numeric_limits<double>::quiet_NaN();
  /// Their colour: a black body at this temperature, K (kLightTemperatureK),
  /// at the model's luminance (LightColourRgb).
  double light_temperature_k = std::numeric_limits<double>::quiet_NaN();
  /// Where the ceiling light (the model's first directional light) points,
  /// world, unit (zero: the model's).
  Eigen::Vector3d light_dir_W = Eigen::Vector3d::Zero();
  /// The raw face's shade, 0 (pink) to 1 (grey-brown), and the seared
  /// face's, 0 (golden) to 1 (dark brown) (kPattyShade); the patty's side
  /// is between the two. Both NaN: the model's colours; one NaN: shade 0.
  double raw_shade = std::numeric_limits<double>::quiet_NaN();
  double seared_shade = std::numeric_limits<double>::quiet_NaN();

  /// False with the field, its value and the allowed range.
  bool IsValid(std::string* error) const;
};

/// A black body's colour at `kelvin` (Tanner Helland's fit of the CIE
/// curves, good to a few percent over 1000-40000 K), linear RGB scaled to
/// unit luminance (0.2126 R + 0.7152 G + 0.0722 B = 1): 6500 K is about
/// white, 2700 K (a warm lamp) about (1.39, 0.91, 0.47).
Eigen::Vector3d LightColourRgb(double kelvin);
/// A patty's raw face at `shade` in [0, 1]: pink (0.80, 0.50, 0.48) to
/// grey-brown (0.55, 0.43, 0.38), linear in RGB.
Eigen::Vector3d RawFaceRgb(double shade);
/// Its seared face: golden (0.70, 0.47, 0.18) to dark brown (0.26, 0.15,
/// 0.08).
Eigen::Vector3d SearedFaceRgb(double shade);

/// Applies `look` to `model`: scales and tints the headlight and the lights,
/// turns the ceiling light, and colours the patty of `layout` (its geoms
/// named *top_mark: raw; *bottom_mark: seared; the rest: its side). Call
/// mj_forward (or mj_kinematics and mj_camlight) before rendering. False
/// with a message on bad input.
bool ApplySceneLook(mjModel* model, const KitchenLayout& layout, const SceneLook& look, std::string* error);

}  // namespace spatula::sim
