#include "trials/realism.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "common/random.h"

namespace spatula::trials {
namespace {

nlohmann::json Array(const JointVec<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (int j = 0; j < kNumJoints; ++j) out.push_back(v[j]);
  return out;
}

template <typename Array6>
nlohmann::json Array(const Array6& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& x : v) out.push_back(x);
  return out;
}

// The scene's look, drawn after everything else (so that the draws before
// it are those of a profile without it); a range (0, 0) keeps the model's.
void DrawSceneLook(const RealismProfile& p, RandomStream* r, sim::SceneLook* look) {
  auto draw = [r](double lo, double hi) {
    const double u = r->Uniform01();
    return lo == 0 && hi == 0 ? std::numeric_limits<double>::quiet_NaN() : lo + u * (hi - lo);
  };
  look->light_scale = draw(p.light_scale_lo, p.light_scale_hi);
  look->light_temperature_k = draw(p.light_temperature_lo_k, p.light_temperature_hi_k);
  const double tilt = draw(p.light_tilt_lo_rad, p.light_tilt_hi_rad);
  const double azimuth = 2 * M_PI * r->Uniform01();
  if (!std::isnan(tilt)) {
    look->light_dir_W = Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth),
                                        -std::cos(tilt));
  }
  look->raw_shade = draw(p.raw_shade_lo, p.raw_shade_hi);
  look->seared_shade = draw(p.seared_shade_lo, p.seared_shade_hi);
}

nlohmann::json NanOrNumber(double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); }

}  // namespace

const std::vector<RealismSetting>& RealismSettings() {
  using P = RealismProfile;
  static const std::vector<RealismSetting> kSettings = {
      {"camera_position_sigma_m", &P::camera_position_sigma_m, nullptr, &kCameraPositionSigmaM,
       "the overhead camera's position calibration error, one sigma per axis"},
      {"camera_rotation_sigma_rad", &P::camera_rotation_sigma_rad, nullptr, &kCameraRotationSigmaRad,
       "its rotation calibration error, one sigma per axis"},
      {"pixel_noise_grey", &P::pixel_noise_grey, nullptr, &kPixelNoiseGrey,
       "the camera's read noise, one sigma (of 255)"},
      {"exposure_variation", &P::exposure_variation, nullptr, &kExposureVariation,
       "the camera's gain, uniform in 1 +- this"},
      {"encoder_noise_rad", &P::encoder_noise_rad, nullptr, &kEncoderNoiseRad, "joint encoder noise, one sigma"},
      {"encoder_resolution_rad", &P::encoder_resolution_rad, nullptr, &kEncoderResolutionRad,
       "joint encoder resolution (0: exact)"},
      {"link_mass_variation", &P::link_mass_variation, nullptr, &kLinkMassVariation,
       "each link's mass, uniform in 1 +- this times the MJCF's"},
      {"link_com_offset_m", &P::link_com_offset_m, nullptr, &kLinkComSpreadM,
       "each link's centre of mass, uniform in +- this per axis"},
      {"joint_friction_scale", &P::joint_friction_scale_lo, &P::joint_friction_scale_hi, &kJointFrictionScale,
       "each joint's friction, uniform in [lo, hi] times the profile's nominal values"},
      {"burger_thickness_m", &P::burger_thickness_lo_m, &P::burger_thickness_hi_m, &kBurgerThicknessM,
       "the patty's thickness, uniform in [lo, hi] (ideal: the model's)"},
      {"light_scale", &P::light_scale_lo, &P::light_scale_hi, &kLightScale,
       "the lights' intensity times the model's, uniform in [lo, hi] ([0, 0]: the model's)"},
      {"light_temperature_k", &P::light_temperature_lo_k, &P::light_temperature_hi_k, &kLightTemperatureK,
       "the lights' colour temperature, uniform in [lo, hi] ([0, 0]: the model's white)"},
      {"light_tilt_rad", &P::light_tilt_lo_rad, &P::light_tilt_hi_rad, &kLightTiltRad,
       "the ceiling light's tilt off straight down, uniform in [lo, hi], any azimuth ([0, 0]: the model's)"},
      {"raw_shade", &P::raw_shade_lo, &P::raw_shade_hi, &kPattyShade,
       "the raw face's shade, 0 pink to 1 grey-brown, uniform in [lo, hi] ([0, 0] with seared_shade: the model's)"},
      {"seared_shade", &P::seared_shade_lo, &P::seared_shade_hi, &kPattyShade,
       "the seared face's shade, 0 golden to 1 dark brown, uniform in [lo, hi]"},
  };
  return kSettings;
}

bool RealismProfile::IsValid(std::string* error) const {
  std::ostringstream msg;
  auto in = [&](double v, double lo, double hi, const std::string& field) {
    if (msg.str().empty() && !(v >= lo && v <= hi)) {
      msg << "realism." << field << " = " << v << " must be in [" << lo << ", " << hi << "]";
    }
  };
  for (const RealismSetting& k : RealismSettings()) {
    if (k.hi == nullptr) {
      in(this->*k.lo, k.quantity->lo, k.quantity->hi, k.key);
      continue;
    }
    // A range (0, 0) is the model's value.
    if (this->*k.lo == 0 && this->*k.hi == 0) continue;
    in(this->*k.lo, k.quantity->lo, k.quantity->hi, std::string(k.key) + "[0]");
    in(this->*k.hi, this->*k.lo, k.quantity->hi, std::string(k.key) + "[1]");
  }
  in(control_delay_min_steps, 0, kMaxControlDelaySteps, "control_delay_steps[0]");
  in(control_delay_max_steps, control_delay_min_steps, kMaxControlDelaySteps, "control_delay_steps[1]");
  for (int j = 0; j < kNumJoints; ++j) {
    in(joint_viscous_nm_s_per_rad[j], 0, 20, "joint_viscous_nm_s_per_rad");
    in(joint_coulomb_nm[j], 0, 20, "joint_coulomb_nm");
  }
  if (error) *error = msg.str();
  return msg.str().empty();
}

int NominalControlDelaySteps(const RealismProfile& p) {
  return (p.control_delay_min_steps + p.control_delay_max_steps) / 2;
}

RealismProfile IdealProfile() { return RealismProfile{}; }

RealismProfile PaperProfile() {
  RealismProfile p;
  p.name = "paper";
  p.camera_position_sigma_m = 0.002;
  p.camera_rotation_sigma_rad = 0.2 * M_PI / 180;
  p.pixel_noise_grey = 2;
  p.exposure_variation = 0.15;
  p.encoder_noise_rad = 1e-5;
  p.encoder_resolution_rad = 2 * M_PI / (1 << 20);
  p.velocity_from_encoder = true;
  p.control_delay_min_steps = 1;
  p.control_delay_max_steps = 2;
  p.link_mass_variation = 0.10;
  p.link_com_offset_m = 0.005;
  p.joint_viscous_nm_s_per_rad << 2.0, 2.0, 1.0, 0.15, 0.15, 0.05;
  p.joint_coulomb_nm << 3.0, 3.0, 1.5, 0.4, 0.4, 0.2;
  p.joint_friction_scale_lo = 0.5;
  p.joint_friction_scale_hi = 1.5;
  p.burger_thickness_lo_m = 0.012;
  p.burger_thickness_hi_m = 0.018;
  // A lab's steady lights, and patties from one batch.
  p.light_scale_lo = 0.9;
  p.light_scale_hi = 1.1;
  p.light_temperature_lo_k = 5000;
  p.light_temperature_hi_k = 6500;
  p.light_tilt_lo_rad = 0;
  p.light_tilt_hi_rad = 0.15;
  p.raw_shade_lo = 0;
  p.raw_shade_hi = 0.3;
  p.seared_shade_lo = 0.2;
  p.seared_shade_hi = 0.5;
  return p;
}

RealismProfile IndustrialProfile() {
  RealismProfile p = PaperProfile();
  p.name = "industrial";
  p.camera_position_sigma_m = 0.004;
  p.camera_rotation_sigma_rad = 0.4 * M_PI / 180;
  p.pixel_noise_grey = 8;
  p.exposure_variation = 0.4;
  p.encoder_noise_rad = 5e-5;
  p.control_delay_min_steps = 2;
  p.control_delay_max_steps = 8;
  p.link_mass_variation = 0.20;
  p.link_com_offset_m = 0.010;
  p.joint_friction_scale_lo = 0.5;
  p.joint_friction_scale_hi = 2.5;
  p.burger_thickness_lo_m = 0.010;
  p.burger_thickness_hi_m = 0.022;
  // A kitchen's lights (a dim hood lamp to a bright pass; warm lamps to
  // daylight LEDs; a lamp off to one side) and every patty a kitchen grills.
  p.light_scale_lo = 0.7;
  p.light_scale_hi = 1.3;
  p.light_temperature_lo_k = 2700;
  p.light_temperature_hi_k = 6500;
  p.light_tilt_lo_rad = 0;
  p.light_tilt_hi_rad = 0.6;
  p.raw_shade_lo = 0;
  p.raw_shade_hi = 1;
  p.seared_shade_lo = 0;
  p.seared_shade_hi = 1;
  return p;
}

const std::vector<std::string>& RealismProfileNames() {
  static const std::vector<std::string> names = {"paper", "ideal", "industrial"};
  return names;
}

std::string RealismProfileNameList() {
  std::string out;
  for (const std::string& name : RealismProfileNames()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

bool ProfileByName(const std::string& name, RealismProfile* profile) {
  if (name == "ideal") {
    *profile = IdealProfile();
  } else if (name == "paper") {
    *profile = PaperProfile();
  } else if (name == "industrial") {
    *profile = IndustrialProfile();
  } else {
    return false;
  }
  return true;
}

RealismDraw DrawRealism(const RealismProfile& p, uint64_t seed) {
  RandomStream r(MixSeed(seed ^ 0x5245414C49534Dull));  // its own stream, apart from the scenario's draws
  RealismDraw d;
  // Every value is drawn whatever the profile, so that one setting changed
  // leaves the others' draws as they were.
  for (int i = 0; i < 3; ++i) d.world.camera_offset_m[i] = p.camera_position_sigma_m * r.Normal();
  for (int i = 0; i < 3; ++i) d.world.camera_rotation_rad[i] = p.camera_rotation_sigma_rad * r.Normal();
  d.camera.exposure_gain = 1 + p.exposure_variation * (2 * r.Uniform01() - 1);
  d.camera.noise_grey = p.pixel_noise_grey;
  d.camera.seed = MixSeed(seed + 1);
  d.sensing.encoder_noise_rad = p.encoder_noise_rad;
  d.sensing.encoder_resolution_rad = p.encoder_resolution_rad;
  d.sensing.velocity_from_encoder = p.velocity_from_encoder;
  const int span = p.control_delay_max_steps - p.control_delay_min_steps + 1;
  d.sensing.control_delay_steps = p.control_delay_min_steps + std::min(span - 1, static_cast<int>(span * r.Uniform01()));
  d.sensing.seed = MixSeed(seed + 2);
  for (int j = 0; j < kNumJoints; ++j) {
    d.world.link_mass_scale[j] = 1 + p.link_mass_variation * (2 * r.Uniform01() - 1);
    for (int i = 0; i < 3; ++i) d.world.link_com_offset_m[j][i] = p.link_com_offset_m * (2 * r.Uniform01() - 1);
    const double scale = r.Uniform(p.joint_friction_scale_lo, p.joint_friction_scale_hi);
    d.world.joint_viscous_nm_s_per_rad[j] = scale * p.joint_viscous_nm_s_per_rad[j];
    d.world.joint_coulomb_nm[j] = scale * p.joint_coulomb_nm[j];
  }
  const double u = r.Uniform01();
  if (p.burger_thickness_hi_m > 0) d.world.burger_thickness_m = p.burger_thickness_lo_m + u * (p.burger_thickness_hi_m - p.burger_thickness_lo_m);
  DrawSceneLook(p, &r, &d.world.look);
  return d;
}

void AddToTruth(const RealismDraw& draw, sim::WorldPerturbation* truth) {
  const sim::WorldPerturbation& w = draw.world;
  truth->link_mass_scale = w.link_mass_scale;
  truth->link_com_offset_m = w.link_com_offset_m;
  truth->joint_viscous_nm_s_per_rad = w.joint_viscous_nm_s_per_rad;
  truth->joint_coulomb_nm = w.joint_coulomb_nm;
  truth->camera_offset_m = w.camera_offset_m;
  truth->camera_rotation_rad = w.camera_rotation_rad;
  if (!std::isnan(w.burger_thickness_m)) truth->burger_thickness_m = w.burger_thickness_m;
  truth->look = w.look;
}

nlohmann::json RealismToJson(const RealismProfile& p, const RealismDraw& d) {
  const sim::WorldPerturbation& w = d.world;
  nlohmann::json com = nlohmann::json::array();
  for (const Eigen::Vector3d& c : w.link_com_offset_m) com.push_back({c.x(), c.y(), c.z()});
  return {{"profile", p.name},
          {"camera_offset_m", {w.camera_offset_m.x(), w.camera_offset_m.y(), w.camera_offset_m.z()}},
          {"camera_rotation_rad", {w.camera_rotation_rad.x(), w.camera_rotation_rad.y(), w.camera_rotation_rad.z()}},
          {"exposure_gain", d.camera.exposure_gain},
          {"pixel_noise_grey", d.camera.noise_grey},
          {"encoder_noise_rad", d.sensing.encoder_noise_rad},
          {"encoder_resolution_rad", d.sensing.encoder_resolution_rad},
          {"velocity_from_encoder", d.sensing.velocity_from_encoder},
          {"control_delay_steps", d.sensing.control_delay_steps},
          {"link_mass_scale", Array(w.link_mass_scale)},
          {"link_com_offset_m", com},
          {"joint_viscous_nm_s_per_rad", Array(w.joint_viscous_nm_s_per_rad)},
          {"joint_coulomb_nm", Array(w.joint_coulomb_nm)},
          {"burger_thickness_m", std::isnan(w.burger_thickness_m) ? nlohmann::json() : nlohmann::json(w.burger_thickness_m)},
          {"light_scale", NanOrNumber(w.look.light_scale)},
          {"light_temperature_k", NanOrNumber(w.look.light_temperature_k)},
          {"light_dir_W", w.look.light_dir_W.isZero() ? nlohmann::json()
                                                     : nlohmann::json({w.look.light_dir_W.x(), w.look.light_dir_W.y(),
                                                                       w.look.light_dir_W.z()})},
          {"raw_shade", NanOrNumber(w.look.raw_shade)},
          {"seared_shade", NanOrNumber(w.look.seared_shade)}};
}

}  // namespace spatula::trials
