#include "vision/camera_model.h"

#include <cmath>
#include <cstdio>

namespace spatula::vision {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
// A rotation read from single-precision sources (MuJoCo's cam_xmat is double,
// but a user may build one from floats) is orthonormal to ~1e-7.
constexpr double kRotationTolerance = 1e-6;
// Rays closer to parallel with the plane than this (|d_z| of a unit ray) would
// put the intersection kilometres away: treat them as missing it.
constexpr double kParallelTolerance = 1e-9;

std::string Format(const char* fmt, double a, double b = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), fmt, a, b);
  return buffer;
}

}  // namespace

double CameraModel::fx() const {
  return 0.5 * height / std::tan(0.5 * fovy_deg * kDegToRad);
}

Eigen::Matrix3d CameraModel::K() const {
  Eigen::Matrix3d K;
  K << fx(), 0, cx(), 0, fy(), cy(), 0, 0, 1;
  return K;
}

bool CameraModel::IsValid(std::string* error) const {
  std::string message;
  if (width <= 0 || height <= 0) {
    message = Format("camera image size %.0f x %.0f px must be positive", width, height);
  } else if (!(fovy_deg > 0 && fovy_deg < 180)) {
    message = Format("camera fovy = %g deg must be in (0, 180) deg", fovy_deg);
  } else {
    const Eigen::Matrix3d R = X_WC.linear();
    const double orthonormality = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
    if (!(orthonormality < kRotationTolerance) ||
        !(std::abs(R.determinant() - 1) < kRotationTolerance)) {
      message = Format("camera rotation R_WC is not a rotation: |R^T R - I| = %g, det = %g",
                       orthonormality, R.determinant());
    }
  }
  if (message.empty()) return true;
  if (error != nullptr) *error = message;
  return false;
}

std::optional<Eigen::Vector2d> CameraModel::Project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
  if (!(p_C.z() > 0)) return std::nullopt;
  return Eigen::Vector2d(fx() * p_C.x() / p_C.z() + cx(), fy() * p_C.y() / p_C.z() + cy());
}

Eigen::Vector3d CameraModel::RayDirection_W(const Eigen::Vector2d& uv) const {
  const Eigen::Vector3d d_C((uv.x() - cx()) / fx(), (uv.y() - cy()) / fy(), 1.0);
  return (X_WC.linear() * d_C).normalized();
}

std::optional<Eigen::Vector3d> CameraModel::BackProjectToPlaneZ(const Eigen::Vector2d& uv,
                                                                double plane_z_m) const {
  const Eigen::Vector3d p_WCo = X_WC.translation();
  const Eigen::Vector3d d_W = RayDirection_W(uv);
  if (std::abs(d_W.z()) < kParallelTolerance) return std::nullopt;
  // p_WCo + t d_W has z = plane_z_m.
  const double t = (plane_z_m - p_WCo.z()) / d_W.z();
  if (!(t > 0)) return std::nullopt;
  return Eigen::Vector3d(p_WCo + t * d_W);
}

}  // namespace spatula::vision
