#include "trials/frame_saver.h"

#include <string>
#include <utility>

#include <fmt/format.h>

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
  mj_forward(m, d);
  const std::string name = fmt::format("{:02d}_after_{}", count_++, segment);
  for (const char* camera : {"side", sim::kOverheadCameraName}) {
    if (mj_name2id(m, mjOBJ_CAMERA, camera) < 0) continue;
    const sim::RenderResult frame = renderer_->Render(m, d, camera);
    if (frame.ok()) sim::WritePng(frame.image, dir_ + "/" + name + "_" + camera + ".png", &error_);
  }
}

}  // namespace spatula::trials
