#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/renderer.h"
#include "sim/trial.h"

namespace spatula::scenarios {

/// The camera in the loop: renders the overhead camera, detects the burger
/// and returns its bottom centre (x-y from the image, z from the believed
/// grill height); writes overhead.png and detection.png to `frames_dir`
/// unless it is empty.
decltype(sim::TrialOptions::locate_burger) MakeCameraLocator(const std::string& frames_dir);

/// Renders the `side` and overhead cameras to DIR/NN_after_SEGMENT_CAMERA.png
/// each time Save is called (an empty DIR saves nothing); the first failure
/// (no EGL, an unwritable folder) is kept in error() and stops saving.
class FrameSaver {
 public:
  explicit FrameSaver(std::string dir);
  ~FrameSaver();
  void Save(const std::string& segment, const mjModel* m, mjData* d);
  const std::string& error() const { return error_; }

 private:
  std::string dir_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::string error_;
  int count_ = 0;
};

/// Everything a trial measured, as JSON (the fields of `spatula trial --json`
/// and of a trials.jsonl line).
nlohmann::json TrialResultToJson(const sim::TrialResult& r);

/// The recorded run (every 10 ms) as CSV: header and one line per record.
std::string TrackRecordsCsv(const sim::TrialResult& r);

/// Runs `python3 scenarios/plots/SCRIPT ARGS...` (the repository's copy);
/// false with the script's output when it fails (no python3, no matplotlib).
bool RunPlotScript(const std::string& script, const std::vector<std::string>& args, std::string* error);

/// Writes `text` to `path` atomically: a temporary file beside it, then
/// rename. False with a message naming the path on failure.
bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error);

}  // namespace spatula::scenarios
