#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

namespace spatula::vision {

/// A pinhole camera without distortion: intrinsics from the image size and the
/// vertical field of view, extrinsics as the pose of the camera frame C in the
/// world W. Eigen only, so that vision/ needs no MuJoCo and sim/ no OpenCV.
///
/// Camera frame C is OpenCV's: origin at the optical centre, +z forward along
/// the optical axis, +x to the right of the image, +y down the image. (A
/// MuJoCo camera looks along its own -z with +y up; sim::Renderer converts:
/// R_WC = R_W,mj * diag(1, -1, -1).)
///
/// Pixel coordinates (u, v) are OpenCV's too: u to the right, v down, and the
/// centre of the top-left pixel is (0, 0), so the image spans
/// [-0.5, width - 0.5] x [-0.5, height - 0.5]. Hence the principal point is
/// cx = (width - 1) / 2, cy = (height - 1) / 2 (not width / 2: that would
/// shift every back-projected point by half a pixel, ~1 mm on the grill).
/// Square pixels: fx = fy = (height / 2) / tan(fovy / 2).
struct CameraModel {
  int width = 0;        ///< image width, px
  int height = 0;       ///< image height, px
  double fovy_deg = 0;  ///< full vertical field of view, degrees, in (0, 180)
  /// Pose of camera frame C (see above) in world W, m.
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();

  /// Focal lengths and principal point, px.
  double fx() const;
  double fy() const { return fx(); }
  double cx() const { return 0.5 * (width - 1); }
  double cy() const { return 0.5 * (height - 1); }
  /// The 3x3 intrinsic matrix [fx 0 cx; 0 fy cy; 0 0 1], px.
  Eigen::Matrix3d K() const;

  /// True if the size is positive, the field of view is in (0, 180) degrees
  /// and the rotation of X_WC is orthonormal with determinant +1; otherwise
  /// false with the offending value in `*error` (if not null).
  bool IsValid(std::string* error) const;

  /// Pixel (u, v) of world point `p_W` (m). Empty if the point is not in front
  /// of the camera (z_C <= 0). The pixel may lie outside the image.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_W) const;

  /// Unit direction, in world W, of the ray through pixel (u, v).
  Eigen::Vector3d RayDirection_W(const Eigen::Vector2d& uv) const;

  /// Where the ray through pixel (u, v) meets the horizontal plane
  /// z_W = `plane_z_m` (m, world). Empty if the ray is parallel to the plane
  /// or meets it behind the camera.
  std::optional<Eigen::Vector3d> BackProjectToPlaneZ(const Eigen::Vector2d& uv,
                                                     double plane_z_m) const;
};

}  // namespace spatula::vision
