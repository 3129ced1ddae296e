// What a robustness map draws of the kitchen, from its model. Used by the
// reports only (not a public header of the library).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace spatula::scenarios {

/// report.json's `kitchen` object, all in m, world (x forward from the
/// robot, y to its left): `grill` {x_m: [lo, hi], y_m: [lo, hi], top_z_m},
/// the grill geom's top face; `reach` {x_m, y_m}, where a burger can be
/// planned for (trials::FindBurgerRegion); `robot_base_m` [x, y, z], the
/// first arm link's origin; `camera` {position_m, footprint_m}, the
/// overhead camera and the four corners [x, y] of its view on the grill's
/// top plane (the image's top-left, top-right, bottom-right, bottom-left).
/// Null when the model does not load or lacks the kitchen's names.
nlohmann::json KitchenMapJson(const std::string& model_path);

}  // namespace spatula::scenarios
