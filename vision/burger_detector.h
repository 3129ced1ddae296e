#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vision/camera_model.h"
#include "vision/image.h"

namespace spatula::vision {

/// A box of colours in OpenCV's 8-bit HSV: hue h in [0, 180) (degrees / 2),
/// saturation s and value v in [0, 255]. Bounds are inclusive.
struct HsvRange {
  std::string name;  ///< what the colour is, e.g. "raw"; copied into detections
  int h_min = 0;     ///< if h_min > h_max the hue range wraps through 0 (reds)
  int h_max = 179;
  int s_min = 0;
  int s_max = 255;
  int v_min = 0;
  int v_max = 255;

  /// False, with the bad bound in `*error` (if not null), if a bound is out
  /// of range or a minimum exceeds its maximum (s, v).
  bool IsValid(std::string* error) const;
};

/// The colours of a patty's top face in the kitchen (sim/models/kitchen.xml),
/// as rendered by the overhead camera under the kitchen's lights (measured
/// on llvmpipe renders, where the raw face clips at V = 255):
///  - "raw": burger_top_mark rgba 0.78 0.42 0.40, rendered H 1-3, S 94-124,
///    V 255;
///  - "seared": burger_bottom_mark rgba 0.25 0.13 0.06 (a flipped patty),
///    rendered H 11-12, S 173-193, V ~168.
/// They exclude the patty's own side and rim (rgba 0.55 0.33 0.2: H 11,
/// S 148-164, V 28-214), the grill (rgba 0.12 0.12 0.13: S < 25, V < 70), the
/// arm (rgba 0.93 0.55 0.1: H 16-23, S > 205) and the grey blade (S < 20).
/// The seared face is told from the side band by saturation alone, with a
/// margin of ~9 of 255: a change of the kitchen's colours or lights needs new
/// ranges (spatula detect --overlay shows what is found).
std::vector<HsvRange> KitchenTopFaceColours();

/// Options of DetectBurgers.
struct DetectorOptions {
  /// World z of the patty's top face, m: the grill height plus the burger
  /// thickness (the caller knows both; a patty lying on the grill). Pixels are
  /// back-projected onto this plane; projecting onto the grill plane instead
  /// would shift every point away from the optical axis by up to ~9 mm.
  double top_face_height_m = std::numeric_limits<double>::quiet_NaN();
  /// Colours of a top face; each is segmented on its own and a detection
  /// carries the name of the one that matched (which side is up).
  std::vector<HsvRange> top_face_colours = KitchenTopFaceColours();
  /// Side of a Gaussian smoothing of the image before the colours are
  /// segmented, px; odd; 1 (the default) turns it off. Read noise of 2 grey
  /// levels moves the seared face's saturation by about 3, against a margin
  /// of 4 to the side band's: the face's outline frays (circularity
  /// 0.64-0.70) unless smoothed; 3 px cuts the noise about 2.5 times. A
  /// symmetric kernel does not move a blob's centre.
  int smoothing_kernel_px = 1;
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
  /// Fraction of the outline's inside that has the colour (rejects rings).
  double min_fill = 0.80;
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
  /// Name of the HsvRange that matched, e.g. "raw" or "seared".
  std::string colour;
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
/// segments each top-face colour in HSV, opens and closes the mask, takes the
/// outer contours, drops small, cut-off, non-circular or hollow blobs, and
/// back-projects each outline onto the top-face plane to fit a circle.
/// Segmenting the top face only (not the patty's brown side band) keeps an
/// oblique view unbiased. If the image has depth, the parts of an outline
/// that are an occluder's edge (a patty partly under the spatula, seen from
/// above) are left out of the fit.
DetectionResult DetectBurgers(const Image& image, const CameraModel& camera,
                              const DetectorOptions& options);

}  // namespace spatula::vision
