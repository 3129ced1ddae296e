#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vision/camera_model.h"
#include "vision/image.h"
#include "vision/warmth.h"

namespace spatula::vision {

/// Options of DetectBurgers.
struct DetectorOptions {
  /// World z of the patty's top face, m: the grill height plus the burger
  /// thickness (the caller knows both; a patty lying on the grill). Pixels are
  /// back-projected onto this plane; projecting onto the grill plane instead
  /// would shift every point away from the optical axis by up to ~9 mm.
  double top_face_height_m = std::numeric_limits<double>::quiet_NaN();
  /// How far below the top face the patty's outline seen from above lies,
  /// m: its rounded rim is widest at mid-height, half the thickness (the
  /// kitchen's nominal 15 mm). The outline is back-projected onto that plane.
  double outline_drop_m = 0.0075;
  /// Where to look, world (e.g. the grill's top face corners, m), a convex
  /// polygon of at least 3 points projected through the camera; empty: the
  /// whole image. Its pixels are the grey the colours are balanced against.
  std::vector<Eigen::Vector3d> region_W;
  /// Telling a patty from the grill: smoothing, white balance and the warmth
  /// threshold (vision/warmth.h).
  WarmthOptions warmth;
  /// A face whose balanced colour has a median HSV saturation at or above
  /// this is "seared", below it "raw": as drawn (sim/scene_look.h) a raw face
  /// (pink to grey-brown) has 0.31-0.48 and a seared one (golden to dark
  /// brown) 0.69-0.74, but rendered, clipped and smoothed they came out at
  /// up to 0.46 and from 0.49 on the tuning seeds: a narrow margin.
  double seared_min_saturation = 0.475;
  /// Side of the square structuring element of the opening (removes specks)
  /// and closing (fills pinholes) of each mask, px; odd; 1 turns them off.
  int morphology_kernel_px = 3;
  /// Blobs smaller than this are noise, not patties, px.
  double min_area_px = 30;
  /// Radius of the fitted top-face circle in the plane, m: a patty top is
  /// 0.040-0.050 m.
  double min_radius_m = 0.025;
  double max_radius_m = 0.070;
  /// 4 pi area / perimeter^2 of the blob's outline back-projected onto the
  /// plane (1 for a circle; a pixel staircase gives ~0.85-0.9).
  double min_circularity = 0.70;
  /// Root-mean-square distance of the outline from the fitted circle, as a
  /// fraction of its radius: two touching patties or a patty cut by the
  /// spatula fit badly.
  double max_fit_rms_ratio = 0.08;
  /// Fraction of the outline's inside that is warm (rejects rings): a
  /// grey-brown raw face is barely warmer than the grill, its rim (the
  /// cooked side) much warmer, and it fills no more than ~45 % at the
  /// envelope's dim corner.
  double min_fill = 0.30;
  /// Reject blobs touching the image border: a cut-off patty would bias the
  /// centre.
  bool reject_at_border = true;
  /// With a depth map (Image::depth_m): outline points next to a pixel nearer
  /// to the camera than the top-face plane by more than this, m, are the edge
  /// of an occluder (spatula, arm) and are left out of the circle fit.
  double occlusion_margin_m = 0.005;
  /// Blobs with a larger fraction of their outline occluded are rejected: the
  /// visible arc would be too short to place the circle.
  double max_occluded_fraction = 0.5;

  /// False, with the bad value, its limit and how to fix it in `*error` (if
  /// not null).
  bool IsValid(std::string* error) const;
};

/// One patty seen from above.
struct BurgerDetection {
  /// Centre of the patty's top face, m, world: the centre of a circle fitted
  /// to the blob's outline back-projected onto z = top_face_height_m (exact
  /// under perspective, for any camera tilt); z = top_face_height_m.
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  /// Radius of the top face's coloured disc, m (the outline runs through the
  /// centres of the outermost pixels; half a pixel is added back).
  double radius_m = 0;
  /// Centroid (image moments) of the blob, px (u right, v down).
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero();
  /// Centre of the ellipse fitted to the outline in the image (cv::fitEllipse), px.
  Eigen::Vector2d ellipse_center_px = Eigen::Vector2d::Zero();
  /// Blob area, px.
  double area_px = 0;
  /// 4 pi area / perimeter^2 of the outline in the plane, 1 for a circle.
  double circularity = 0;
  /// RMS distance of the outline from the fitted circle, m.
  double fit_rms_m = 0;
  /// Fraction of the outline left out of the fit as an occluder's edge (0
  /// without a depth map or when nothing is in front).
  double occluded_fraction = 0;
  /// Which face is up: "raw" or "seared" (DetectorOptions::seared_min_saturation).
  std::string colour;
  /// The face's median balanced HSV saturation, in [0, 1], that decided it.
  double saturation = 0;
};

/// The outcome of DetectBurgers.
struct DetectionResult {
  /// Every patty found, largest blob first; empty if none.
  std::vector<BurgerDetection> burgers;
  /// "found N burger(s)", or "no burger found" followed by why candidate
  /// blobs were rejected, or why the input was invalid.
  std::string message;
};

/// Finds patties lying flat in `image` (RGB, rows top-down) seen by `camera`:
/// smooths the image, balances its colours against the region's greys and
/// segments what is warm (ComputeWarmth: no fixed colour, so any shade under
/// any light), opens and closes the mask, takes the outer contours, drops
/// small, cut-off, non-circular or hollow blobs, and back-projects each
/// outline onto the plane of the patty's widest point to fit a circle. If
/// the image has depth, the parts of an outline that are an occluder's edge
/// (a patty partly under the spatula, seen from above) are left out of the
/// fit. Each patty's face is told raw or seared by its saturation.
DetectionResult DetectBurgers(const Image& image, const CameraModel& camera,
                              const DetectorOptions& options);

}  // namespace spatula::vision
