#include "trials/camera_locator.h"

#include <filesystem>

#include "sim/renderer.h"
#include "vision/burger_detector.h"
#include "vision/overlay.h"

namespace spatula::trials {

BurgerLocator MakeCameraLocator(const std::string& frames_dir) {
  const std::string frames = frames_dir;
  return [frames](const mjModel* m, mjData* d, const sim::KitchenLayout& layout,
                                     Eigen::Vector3d* p_b, std::string* message) {
      mj_forward(m, d);
      sim::RendererResult made = sim::Renderer::Create(m);
      if (!made.renderer) {
        *message = made.message;
        return false;
      }
      const sim::RenderResult frame = made.renderer->Render(m, d, sim::kOverheadCameraName);
      if (!frame.ok()) {
        *message = frame.message;
        return false;
      }
      const double thickness = sim::BurgerFromModel(m).thickness_m;
      vision::DetectorOptions detector;
      detector.top_face_height_m = layout.grill_height_m + thickness;
      const vision::DetectionResult found = vision::DetectBurgers(frame.image, frame.camera, detector);
      *message = found.message;
      if (!frames.empty()) {
        std::string error;
        std::filesystem::create_directories(frames);
        sim::WritePng(frame.image, frames + "/overhead.png", &error);
        sim::WritePng(vision::OverlayDetections(frame.image, frame.camera, found, {}), frames + "/detection.png",
                      &error);
      }
      if (found.burgers.size() != 1) {
        if (!found.burgers.empty()) *message = "expected one burger, found " + std::to_string(found.burgers.size());
        return false;
      }
      *p_b = found.burgers[0].p_W - Eigen::Vector3d(0, 0, thickness);
      return true;
    };
}

}  // namespace spatula::trials
