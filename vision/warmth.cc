#include "vision/warmth.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace spatula::vision {
namespace {

// Pixels this close to 0 or 255 in a channel say nothing of the light's
// colour (black, or clipped).
constexpr float kDarkest = 4, kBrightest = 250;
// Every how many pixels (each way) the region's statistics are sampled: a
// grill holds ~10^5 pixels, and its median needs far fewer.
constexpr int kStride = 2;

// Median of `v` (reordered); 0 if empty.
double Median(std::vector<float>* v) {
  if (v->empty()) return 0;
  const auto mid = v->begin() + static_cast<std::ptrdiff_t>(v->size() / 2);
  std::nth_element(v->begin(), mid, v->end());
  return *mid;
}

// Mean colour of `smooth` over `region`'s unclipped pixels whose warmth
// (if `warmth` is not empty) is below `limit`.
cv::Vec3d MeanGrey(const cv::Mat& smooth, const cv::Mat& region, const cv::Mat& warmth, double limit) {
  cv::Vec3d sum(0, 0, 0);
  double n = 0;
  for (int v = 0; v < smooth.rows; v += kStride) {
    const cv::Vec3f* row = smooth.ptr<cv::Vec3f>(v);
    for (int u = 0; u < smooth.cols; u += kStride) {
      if (!region.empty() && region.at<std::uint8_t>(v, u) == 0) continue;
      if (!warmth.empty() && warmth.at<float>(v, u) > limit) continue;
      const cv::Vec3f& p = row[u];
      if (std::min({p[0], p[1], p[2]}) < kDarkest || std::max({p[0], p[1], p[2]}) > kBrightest) continue;
      sum += cv::Vec3d(p[0], p[1], p[2]);
      n += 1;
    }
  }
  return n > 0 ? sum / n : cv::Vec3d(1, 1, 1);
}

cv::Vec3d Gains(const cv::Vec3d& mean) {
  const double grey = (mean[0] + mean[1] + mean[2]) / 3;
  cv::Vec3d g;
  for (int c = 0; c < 3; ++c) g[c] = mean[c] > 0 ? grey / mean[c] : 1.0;
  return g;
}

// The balanced image and its warmth for `gains`.
void Balance(const cv::Mat& smooth, const cv::Vec3d& gains, double dark_level, cv::Mat* balanced, cv::Mat* warmth) {
  cv::multiply(smooth, cv::Scalar(gains[0], gains[1], gains[2]), *balanced);
  warmth->create(smooth.size(), CV_32F);
  for (int v = 0; v < smooth.rows; ++v) {
    const cv::Vec3f* b = balanced->ptr<cv::Vec3f>(v);
    float* w = warmth->ptr<float>(v);
    for (int u = 0; u < smooth.cols; ++u) {
      w[u] = static_cast<float>((b[u][0] - b[u][2]) / (b[u][0] + b[u][1] + b[u][2] + 3 * dark_level));
    }
  }
}

}  // namespace

WarmthMap ComputeWarmth(const cv::Mat& rgb, const cv::Mat& region, const WarmthOptions& options) {
  WarmthMap out;
  cv::Mat smooth;
  rgb.convertTo(smooth, CV_32FC3);
  if (options.smoothing_kernel_px > 1) {
    cv::GaussianBlur(smooth, smooth, cv::Size(options.smoothing_kernel_px, options.smoothing_kernel_px), 0);
  }
  // Grey world over the region, then again without what the first pass
  // found warm (a large patty tints the mean).
  out.gains = Gains(MeanGrey(smooth, region, cv::Mat(), 0));
  Balance(smooth, out.gains, options.dark_level, &out.balanced, &out.warmth);
  out.gains = Gains(MeanGrey(smooth, region, out.warmth, 0.5 * options.min_warmth));
  Balance(smooth, out.gains, options.dark_level, &out.balanced, &out.warmth);

  // The region's warmth: a grill is grey, a patty a few percent of it.
  std::vector<float> samples;
  samples.reserve(static_cast<std::size_t>(rgb.rows * rgb.cols / (kStride * kStride)) + 1);
  for (int v = 0; v < rgb.rows; v += kStride) {
    for (int u = 0; u < rgb.cols; u += kStride) {
      if (region.empty() || region.at<std::uint8_t>(v, u) != 0) samples.push_back(out.warmth.at<float>(v, u));
    }
  }
  out.median = Median(&samples);
  for (float& s : samples) s = static_cast<float>(std::abs(s - out.median));
  out.sigma = 1.4826 * Median(&samples);
  out.threshold = std::max(options.min_warmth, out.median + options.warmth_sigmas * out.sigma);
  cv::compare(out.warmth, out.threshold, out.mask, cv::CMP_GT);
  if (!region.empty()) cv::bitwise_and(out.mask, region, out.mask);
  return out;
}

double MedianSaturation(const cv::Mat& balanced, const cv::Mat& inside) {
  std::vector<float> s;
  for (int v = 0; v < balanced.rows; ++v) {
    const cv::Vec3f* b = balanced.ptr<cv::Vec3f>(v);
    const std::uint8_t* in = inside.ptr<std::uint8_t>(v);
    for (int u = 0; u < balanced.cols; ++u) {
      if (in[u] == 0) continue;
      const float hi = std::max({b[u][0], b[u][1], b[u][2]}), lo = std::min({b[u][0], b[u][1], b[u][2]});
      s.push_back(hi > 0 ? (hi - lo) / hi : 0.0f);
    }
  }
  return Median(&s);
}

}  // namespace spatula::vision
