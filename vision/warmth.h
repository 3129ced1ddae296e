#pragma once

#include <opencv2/core.hpp>

namespace spatula::vision {

/// How a warm thing (a patty, raw or seared) is told from a grill, a wall
/// and a steel blade whatever the light: a colour normalised against the
/// scene's own greys. Parameters of ComputeWarmth.
struct WarmthOptions {
  /// Side of the Gaussian smoothing of the image before anything else, px;
  /// odd; 1: none. Read noise of 10 grey levels drops to about 1.7 at 9 px
  /// (sigma 1.7 px), and a symmetric kernel does not move a blob's centre.
  int smoothing_kernel_px = 9;
  /// Grey levels added to each channel of the sum that normalises R - B:
  /// in the dark the chromaticity is mostly noise, and this damps it.
  double dark_level = 30;
  /// A pixel is warm above max(min_warmth, median + warmth_sigmas x sigma)
  /// of the region's warmth (sigma from its median absolute deviation): low
  /// enough that a grey-brown raw face under a dim lamp stays one blob; the
  /// specks of noise it lets through are far too small to be a patty.
  double min_warmth = 0.05;
  double warmth_sigmas = 4;
};

/// The outcome of ComputeWarmth.
struct WarmthMap {
  /// The smoothed image white-balanced against the region's mean colour,
  /// CV_32FC3, R G B, grey levels (may exceed 255).
  cv::Mat balanced;
  /// (R - B) / (R + G + B + 3 dark_level) of `balanced`, CV_32F, in (-1, 1):
  /// about 0 on anything grey under any light, 0.1-0.4 on a patty.
  cv::Mat warmth;
  /// 255 where warmth > threshold inside the region, CV_8U.
  cv::Mat mask;
  /// The region's warmth: median and robust sigma (1.4826 MAD), and the
  /// threshold they give.
  double median = 0, sigma = 0, threshold = 0;
  /// The white balance's gains, R G B (the region's mean grey over its mean
  /// per channel, warm pixels left out).
  cv::Vec3d gains = cv::Vec3d(1, 1, 1);
};

/// The warmth of every pixel of `rgb` (CV_8UC3, R G B), normalised against
/// `region` (CV_8U, nonzero: the background to balance against, e.g. the
/// grill; empty: the whole image): grey-world white balance over the
/// region's pixels that are neither clipped nor warm (two passes), then the
/// warmth and its threshold from the region's robust statistics.
WarmthMap ComputeWarmth(const cv::Mat& rgb, const cv::Mat& region, const WarmthOptions& options);

/// HSV saturation (max - min) / max of the balanced colour, median over the
/// pixels of `inside` (CV_8U, nonzero), in [0, 1]; 0 if `inside` is empty.
double MedianSaturation(const cv::Mat& balanced, const cv::Mat& inside);

}  // namespace spatula::vision
