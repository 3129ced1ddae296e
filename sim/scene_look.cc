#include "sim/scene_look.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/demand.h"
#include "common/quantities.h"

namespace spatula::sim {
namespace {

// Tanner Helland's piecewise fit of a black body's sRGB colour, each
// channel in [0, 1].
Eigen::Vector3d HellandRgb(double kelvin) {
  const double t = kelvin / 100.0;
  double r, g, b;
  if (t <= 66) {
    r = 255;
    g = 99.4708025861 * std::log(t) - 161.1195681661;
  } else {
    r = 329.698727446 * std::pow(t - 60, -0.1332047592);
    g = 288.1221695283 * std::pow(t - 60, -0.0755148492);
  }
  if (t >= 66) {
    b = 255;
  } else if (t <= 19) {
    b = 0;
  } else {
    b = 138.5177312231 * std::log(t - 10) - 305.0447927307;
  }
  return Eigen::Vector3d(std::clamp(r, 0.0, 255.0), std::clamp(g, 0.0, 255.0), std::clamp(b, 0.0, 255.0)) / 255.0;
}

bool EndsWith(const char* name, const char* suffix) {
  if (name == nullptr) return false;
  const std::size_t n = std::strlen(name), k = std::strlen(suffix);
  return n >= k && std::strcmp(name + n - k, suffix) == 0;
}

template <typename T>
void Tint(T* rgb, double scale, const Eigen::Vector3d& colour) {
  for (int i = 0; i < 3; ++i) rgb[i] = static_cast<T>(rgb[i] * scale * colour[i]);
}

}  // namespace

bool SceneLook::IsValid(std::string* error) const {
  std::string msg;
  NanOrInRange(kLightScale, light_scale, &msg) && NanOrInRange(kLightTemperatureK, light_temperature_k, &msg) &&
      NanOrInRange(kPattyShade, raw_shade, &msg) && NanOrInRange(kPattyShade, seared_shade, &msg);
  if (msg.empty() && !light_dir_W.isZero() && !(std::abs(light_dir_W.norm() - 1) < 1e-6)) {
    msg = "light_dir_W must be a unit vector (or zero: the model's)";
  }
  if (error) *error = msg;
  return msg.empty();
}

Eigen::Vector3d LightColourRgb(double kelvin) {
  const Eigen::Vector3d rgb = HellandRgb(kelvin);
  return rgb / (0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]);
}

Eigen::Vector3d RawFaceRgb(double shade) {
  return (1 - shade) * Eigen::Vector3d(0.80, 0.50, 0.48) + shade * Eigen::Vector3d(0.55, 0.43, 0.38);
}

Eigen::Vector3d SearedFaceRgb(double shade) {
  return (1 - shade) * Eigen::Vector3d(0.70, 0.47, 0.18) + shade * Eigen::Vector3d(0.26, 0.15, 0.08);
}

bool ApplySceneLook(mjModel* m, const KitchenLayout& layout, const SceneLook& look, std::string* error) {
  SPATULA_DEMAND(m != nullptr && error != nullptr);
  if (!look.IsValid(error)) return false;
  // The lights: the same scale and tint on the headlight (the room's fill
  // seen from the camera) and on every model light.
  if (!std::isnan(look.light_scale) || !std::isnan(look.light_temperature_k)) {
    const double scale = std::isnan(look.light_scale) ? 1.0 : look.light_scale;
    const Eigen::Vector3d colour = std::isnan(look.light_temperature_k) ? Eigen::Vector3d::Ones()
                                                                        : LightColourRgb(look.light_temperature_k);
    Tint(m->vis.headlight.ambient, scale, colour);
    Tint(m->vis.headlight.diffuse, scale, colour);
    for (int l = 0; l < m->nlight; ++l) {
      Tint(m->light_ambient + 3 * l, scale, colour);
      Tint(m->light_diffuse + 3 * l, scale, colour);
    }
  }
  if (!look.light_dir_W.isZero()) {
    int ceiling = -1;
    for (int l = 0; l < m->nlight && ceiling < 0; ++l) {
      if (m->light_directional[l]) ceiling = l;
    }
    if (ceiling < 0) {
      *error = "the model has no directional light to turn";
      return false;
    }
    for (int i = 0; i < 3; ++i) m->light_dir[3 * ceiling + i] = look.light_dir_W[i];
  }
  // The patty: its faces and its side.
  if (!std::isnan(look.raw_shade) || !std::isnan(look.seared_shade)) {
    const int b = layout.burger_body_id;
    if (b < 0) {
      *error = "the model has no patty to colour";
      return false;
    }
    const Eigen::Vector3d raw = RawFaceRgb(std::isnan(look.raw_shade) ? 0.0 : look.raw_shade);
    const Eigen::Vector3d seared = SearedFaceRgb(std::isnan(look.seared_shade) ? 0.0 : look.seared_shade);
    const Eigen::Vector3d side = 0.5 * (raw + seared);
    for (int g = m->body_geomadr[b]; g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, g);
      const Eigen::Vector3d& c = EndsWith(name, "top_mark") ? raw : EndsWith(name, "bottom_mark") ? seared : side;
      for (int i = 0; i < 3; ++i) m->geom_rgba[4 * g + i] = static_cast<float>(c[i]);
    }
  }
  return true;
}

}  // namespace spatula::sim
