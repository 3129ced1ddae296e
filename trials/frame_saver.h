#pragma once

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "sim/kitchen.h"
#include "sim/renderer.h"

namespace spatula::trials {

/// Renders the `side` and overhead cameras to DIR/NN_after_SEGMENT_CAMERA.png
/// each time Save is called (an empty DIR saves nothing); the first failure
/// (no EGL, an unwritable folder) is kept in error() and stops saving. It
/// renders from a copy of `d`: saving frames never changes the simulation.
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

}  // namespace spatula::trials
