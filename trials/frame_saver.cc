#include "trials/frame_saver.h"

#include <string>
#include <utility>

#include <fmt/format.h>

#include "sim/model_loader.h"

namespace spatula::trials {

FrameSaver::FrameSaver(std::string dir) : dir_(std::move(dir)) {}
FrameSaver::~FrameSaver() = default;

void FrameSaver::Save(const std::string& segment, const mjModel* m, mjData* d) {
  if (dir_.empty()) return;
  if (!renderer_) {
    sim::RendererResult made = sim::Renderer::Create(m);
    if (!made.renderer) {
      error_ = made.message;
      dir_.clear();
      return;
    }
    renderer_ = std::move(made.renderer);
  }
  // Rendered from a copy: mj_forward and the scene update write into the
  // mjData they are given (its warm starts among them), and the run must go
  // on bit for bit as it would without frames.
  const sim::DataPtr copy(mj_copyData(nullptr, m, d));
  mj_forward(m, copy.get());
  const std::string name = fmt::format("{:02d}_after_{}", count_++, segment);
  for (const char* camera : {"side", sim::kOverheadCameraName}) {
    if (mj_name2id(m, mjOBJ_CAMERA, camera) < 0) continue;
    const sim::RenderResult frame = renderer_->Render(m, copy.get(), camera);
    if (frame.ok()) sim::WritePng(frame.image, dir_ + "/" + name + "_" + camera + ".png", &error_);
  }
}

}  // namespace spatula::trials
