#pragma once

#include <cmath>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace spatula::scenarios {

/// A point or vector as a JSON array [x, y, z], in its own frame and unit.
inline nlohmann::json Vec3Json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// `v`, or JSON null when not finite (a value left to the model, a side not reached).
inline nlohmann::json NumberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace spatula::scenarios
