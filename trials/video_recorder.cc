#include "trials/video_recorder.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "sim/kitchen.h"

namespace spatula::trials {
namespace {

// Step times carry rounding; a frame due within this is due now.
constexpr double kTimeEpsS = 1e-9;

// The codecs tried, in order: H.264 (browsers play it; Debian's ffmpeg has
// libx264 and openh264), then MPEG-4 Part 2, which OpenCV always has.
constexpr const char* kFourccs[] = {"avc1", "mp4v"};

cv::Mat ToBgr(const vision::Image& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

void Label(cv::Mat* image, const std::string& text, cv::Point at, double scale) {
  // A dark outline under the white text, so that it reads on the bright grill.
  cv::putText(*image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(*image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

}  // namespace

struct VideoRecorder::Writer {
  cv::VideoWriter video;
  std::vector<cv::Mat> flip_frames;  // the side camera through the flip, for the strip
};

bool VideoOptions::IsValid(std::string* error) const {
  std::string why;
  if (camera_width_px < 16 || camera_width_px > 640 || camera_height_px < 16 || camera_height_px > 480) {
    why = fmt::format("video camera size {}x{} px is out of range [16, 640] x [16, 480] px", camera_width_px,
                      camera_height_px);
  } else if (!(frame_rate_hz >= 1 && frame_rate_hz <= 120)) {
    why = fmt::format("video frame_rate_hz = {} is out of range [1, 120] Hz", frame_rate_hz);
  } else if (!(flip_slow_motion >= 1 && flip_slow_motion <= 32)) {
    why = fmt::format("video flip_slow_motion = {} is out of range [1, 32]", flip_slow_motion);
  } else if (!(slow_after_flip_s >= 0 && slow_after_flip_s <= 10)) {
    why = fmt::format("video slow_after_flip_s = {} s is out of range [0, 10] s", slow_after_flip_s);
  } else if (strip_frames < 0 || strip_frames > 32) {
    why = fmt::format("video strip_frames = {} is out of range [0, 32]", strip_frames);
  }
  if (error) *error = why;
  return why.empty();
}

VideoRecorder::VideoRecorder(std::string stem, VideoOptions options)
    : stem_(std::move(stem)), options_(options), writer_(std::make_unique<Writer>()) {
  std::string why;
  if (!options_.IsValid(&why)) {
    result_.error = why;
    failed_ = true;
  }
}

VideoRecorder::~VideoRecorder() = default;

bool VideoRecorder::Open(const mjModel* model) {
  sim::RendererOptions r;
  r.width = options_.camera_width_px;
  r.height = options_.camera_height_px;
  r.read_depth = false;
  sim::RendererResult made = sim::Renderer::Create(model, r);
  if (!made.renderer) {
    result_.error = "no video: " + made.message;
    return false;
  }
  renderer_ = std::move(made.renderer);
  scratch_ = sim::MakeData(model);
  const cv::Size size(2 * options_.camera_width_px, options_.camera_height_px);
  const std::string path = stem_ + ".mp4";
  for (const char* code : kFourccs) {
    if (writer_->video.open(path, cv::VideoWriter::fourcc(code[0], code[1], code[2], code[3]), options_.frame_rate_hz,
                            size)) {
      result_.fourcc = code;
      result_.mp4_path = path;
      return true;
    }
  }
  result_.error = "no video: OpenCV could open " + path + " with none of the codecs avc1, mp4v";
  return false;
}

void VideoRecorder::Observe(const mjModel* model, const mjData* data, double t_s, const std::string& segment) {
  if (failed_ || stem_.empty()) return;
  if (segment == "flip") {
    flip_end_s_ = -1;
  } else if (flip_end_s_ < 0 && !writer_->flip_frames.empty()) {
    flip_end_s_ = t_s;
  }
  const bool slow = segment == "flip" || (flip_end_s_ >= 0 && t_s < flip_end_s_ + options_.slow_after_flip_s);
  if (t_s + kTimeEpsS < next_frame_s_) return;
  if (!renderer_ && !Open(model)) {
    failed_ = true;
    return;
  }
  // Rendered from a copy: mj_forward and the scene update write into the
  // mjData they are given, and the run must go on as it would unfilmed.
  mj_copyData(scratch_.get(), model, data);
  mj_forward(model, scratch_.get());
  WriteFrame(model, segment, t_s, slow);
  next_frame_s_ = t_s + 1.0 / (options_.frame_rate_hz * (slow ? options_.flip_slow_motion : 1.0));
}

void VideoRecorder::WriteFrame(const mjModel* model, const std::string& segment, double t_s, bool slow) {
  std::vector<cv::Mat> views;
  for (const char* camera : {kSideCameraName, sim::kOverheadCameraName}) {
    const sim::RenderResult frame = renderer_->Render(model, scratch_.get(), camera);
    if (!frame.ok()) {
      result_.error = "no video: camera " + std::string(camera) + ": " + frame.message;
      failed_ = true;
      return;
    }
    views.push_back(ToBgr(frame.image));
  }
  if (slow && writer_->flip_frames.size() < 4096) writer_->flip_frames.push_back(views[0].clone());
  cv::Mat both;
  cv::hconcat(views, both);
  const double scale = options_.camera_height_px / 480.0;
  Label(&both, fmt::format("{}  t = {:.2f} s{}", segment, t_s,
                           slow ? fmt::format("  ({:g}x slow)", options_.flip_slow_motion) : ""),
        cv::Point(8, static_cast<int>(8 + 40 * scale)), std::max(0.4, 1.2 * scale));
  writer_->video.write(both);
  ++result_.frames;
}

VideoResult VideoRecorder::Finish() {
  if (writer_->video.isOpened()) writer_->video.release();
  // The strip: frames evenly spaced over the slowed flip, in a row.
  const std::vector<cv::Mat>& flip = writer_->flip_frames;
  const int n = std::min<int>(options_.strip_frames, static_cast<int>(flip.size()));
  if (n > 0) {
    std::vector<cv::Mat> picked;
    for (int i = 0; i < n; ++i) {
      const size_t k = n == 1 ? 0 : static_cast<size_t>(std::lround(i * (flip.size() - 1.0) / (n - 1)));
      cv::Mat small;
      cv::resize(flip[k], small, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
      picked.push_back(small);
    }
    cv::Mat strip;
    cv::hconcat(picked, strip);
    const std::string path = stem_ + "_flip.png";
    if (cv::imwrite(path, strip)) {
      result_.strip_path = path;
    } else if (result_.error.empty()) {
      result_.error = "cannot write " + path;
    }
  }
  writer_->flip_frames.clear();
  return result_;
}

}  // namespace spatula::trials
