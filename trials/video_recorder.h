#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/model_loader.h"
#include "sim/renderer.h"

namespace spatula::trials {

/// The model's side camera (sim/models/kitchen.xml), filmed beside the
/// overhead one.
inline constexpr const char* kSideCameraName = "side";

/// How a trial is filmed (VideoRecorder).
struct VideoOptions {
  int camera_width_px = 320;   ///< each camera's image, px; the video is twice as wide
  int camera_height_px = 240;  ///< px
  double frame_rate_hz = 25;   ///< frames per second of the video as played, Hz
  /// The flip's segment, and `slow_after_flip_s` after it (the burger's
  /// flight and landing), play this many times slower than real time.
  double flip_slow_motion = 4;
  double slow_after_flip_s = 0.5;  ///< s of simulated time
  int strip_frames = 8;            ///< frames of the flip in the thumbnail strip
  /// False, with the bad value and its range in `*error`, when a size,
  /// rate or count is out of range.
  bool IsValid(std::string* error) const;
};

/// What VideoRecorder::Finish wrote.
struct VideoResult {
  std::string mp4_path;    ///< the video; empty when none was written
  std::string strip_path;  ///< the flip's thumbnail strip (PNG); empty when none
  int frames = 0;          ///< frames in the video
  std::string fourcc;      ///< the codec it was written with ("avc1": H.264; "mp4v" if H.264 is missing)
  std::string error;       ///< the first failure (no EGL, no codec, unwritable); empty when none
};

/// Films a tracked trial into STEM.mp4: the side and overhead cameras side
/// by side, the running segment and the simulated time written on it, in
/// real time except through the flip (VideoOptions::flip_slow_motion); and
/// STEM_flip.png, a strip of frames of the flip. Observe() is a
/// sim::StepObserver: it renders from a copy of the state, so filming
/// never changes the run. The first failure stops the filming and is kept.
class VideoRecorder {
 public:
  explicit VideoRecorder(std::string stem, VideoOptions options = {});
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// After each simulator step: a frame when one is due. `t_s` is the
  /// trajectory time, s; `segment` the segment running.
  void Observe(const mjModel* model, const mjData* data, double t_s, const std::string& segment);
  /// Closes the video and writes the strip; call once, after the run.
  VideoResult Finish();

 private:
  bool Open(const mjModel* model);
  void WriteFrame(const mjModel* model, const std::string& segment, double t_s, bool slow);

  struct Writer;
  std::string stem_;
  VideoOptions options_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::unique_ptr<Writer> writer_;
  sim::DataPtr scratch_;
  VideoResult result_;
  bool failed_ = false;
  double next_frame_s_ = 0;
  double flip_end_s_ = -1;  // when the flip segment ended (trajectory time, s); -1 not yet
};

}  // namespace spatula::trials
