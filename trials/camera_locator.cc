#include "trials/camera_locator.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "sim/model_loader.h"
#include "sim/renderer.h"
#include "vision/burger_detector.h"
#include "vision/overlay.h"

namespace spatula::trials {

vision::DetectorOptions GrillDetectorOptions(const sim::KitchenLayout& layout, double burger_thickness_m) {
  vision::DetectorOptions detector;
  detector.top_face_height_m = layout.grill_height_m + burger_thickness_m;
  detector.outline_drop_m = 0.5 * burger_thickness_m;
  // The grill's top face and a little beyond: the grey to balance against,
  // and no orange arm or white tray in it.
  constexpr double kBeyondM = 0.02;
  const double z = layout.grill_height_m;
  const Eigen::Vector2d x(layout.grill_x_m[0] - kBeyondM, layout.grill_x_m[1] + kBeyondM);
  const Eigen::Vector2d y(layout.grill_y_m[0] - kBeyondM, layout.grill_y_m[1] + kBeyondM);
  detector.region_W = {Eigen::Vector3d(x[0], y[0], z), Eigen::Vector3d(x[1], y[0], z), Eigen::Vector3d(x[1], y[1], z),
                       Eigen::Vector3d(x[0], y[1], z)};
  // The believed top face is off the true one by the patty's thickness
  // (10-22 mm against 15 believed), the grill's height (a few mm) and the
  // camera's calibration (a few mm over the grill): at the detector's 5 mm
  // a thick patty's own rim read as an occluder and hid it. The blade and
  // arm, the occluders, are centimetres above a patty when in view.
  detector.occlusion_margin_m = 0.012;
  return detector;
}

std::vector<vision::CalibrationMarker> SurveyedMarkers(const mjModel* model) {
  std::vector<vision::CalibrationMarker> markers;
  constexpr char kPrefix[] = "marker_";
  for (int g = 0; g < model->ngeom; ++g) {
    const char* name = mj_id2name(model, mjOBJ_GEOM, g);
    if (name == nullptr || std::strncmp(name, kPrefix, sizeof(kPrefix) - 1) != 0) continue;
    char* end = nullptr;
    const long id = std::strtol(name + sizeof(kPrefix) - 1, &end, 10);
    if (end == name + sizeof(kPrefix) - 1 || *end != '\0' || id < 0 || id >= 50) continue;
    if (model->geom_type[g] != mjGEOM_BOX || model->geom_bodyid[g] != 0) continue;  // a tile on the counter
    const mjtNum* size = model->geom_size + 3 * g;
    const double hx = vision::kMarkerSideFraction * size[0], hy = vision::kMarkerSideFraction * size[1];
    vision::CalibrationMarker m;
    m.id = static_cast<int>(id);
    const double corner_G[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};  // on the top face, geom frame
    for (int k = 0; k < 4; ++k) {
      const mjtNum local[3] = {corner_G[k][0], corner_G[k][1], size[2]};
      mjtNum p_W[3];
      mju_rotVecQuat(p_W, local, model->geom_quat + 4 * g);
      m.corners_W[k] = Eigen::Vector3d(p_W[0], p_W[1], p_W[2]) + Eigen::Map<const Eigen::Vector3d>(model->geom_pos + 3 * g);
    }
    markers.push_back(m);
  }
  return markers;
}

vision::MarkerCalibration CalibrateOverhead(const vision::Image& image, const vision::CameraModel& installed,
                                            const mjModel* believed) {
  return vision::CalibrateAgainstMarkers(image, installed, SurveyedMarkers(believed), vision::MarkerCalibrationOptions());
}

OverheadLook LookFromAbove(sim::Renderer* renderer, const mjModel* truth, mjData* truth_data, const mjModel* believed,
                           const sim::KitchenLayout& believed_layout, double burger_thickness_m,
                           const vision::SensorNoise& noise, bool self_calibrate) {
  OverheadLook look;
  mj_forward(truth, truth_data);
  sim::RenderResult frame = renderer->Render(truth, truth_data, sim::kOverheadCameraName);
  if (!frame.ok()) {
    look.message = frame.message;
    return look;
  }
  vision::ApplySensorNoise(noise, &frame.image);
  // The camera as calibrated: the believed world's, posed by its own
  // kinematics (the camera is fixed in the kitchen). frame.camera is where
  // the camera truly is, which the robot does not know.
  const int camera_id = mj_name2id(believed, mjOBJ_CAMERA, sim::kOverheadCameraName);
  if (camera_id < 0) {
    look.message = std::string("the believed world has no camera '") + sim::kOverheadCameraName + "'";
    return look;
  }
  sim::DataPtr calibration = sim::MakeData(believed);
  mj_kinematics(believed, calibration.get());
  mj_camlight(believed, calibration.get());
  look.camera = sim::MakeCameraModel(believed, calibration.get(), camera_id, frame.image.width, frame.image.height);
  if (self_calibrate) {
    look.calibration = CalibrateOverhead(frame.image, look.camera, believed);
    look.camera = look.calibration.camera;
  } else {
    look.calibration.camera = look.camera;
    look.calibration.message = "the installed calibration (camera_markers: false)";
  }
  const vision::DetectorOptions detector = GrillDetectorOptions(believed_layout, burger_thickness_m);
  look.found = vision::DetectBurgers(frame.image, look.camera, detector);
  look.message = look.found.message + "; " + look.calibration.message;
  look.image = std::move(frame.image);
  look.ok = true;
  return look;
}

BurgerLocator MakeCameraLocator(const std::string& frames_dir, const vision::SensorNoise& noise,
                                bool self_calibrate) {
  const std::string frames = frames_dir;
  return [frames, noise, self_calibrate](const mjModel* truth, mjData* truth_data, const mjModel* believed,
                         const sim::KitchenLayout& believed_layout, Eigen::Vector3d* p_b, std::string* message) {
    sim::RendererResult made = sim::Renderer::Create(truth);
    if (!made.renderer) {
      *message = made.message;
      return false;
    }
    const double thickness = sim::BurgerFromModel(believed).thickness_m;
    const OverheadLook look =
        LookFromAbove(made.renderer.get(), truth, truth_data, believed, believed_layout, thickness, noise, self_calibrate);
    *message = look.message;
    if (!look.ok) return false;
    if (!frames.empty()) {
      std::string error;
      std::error_code ec;
      std::filesystem::create_directories(frames, ec);
      sim::WritePng(look.image, frames + "/overhead.png", &error);
      sim::WritePng(vision::OverlayDetections(look.image, look.camera, look.found, {}), frames + "/detection.png", &error);
    }
    const vision::DetectionResult& found = look.found;
    if (found.burgers.size() != 1) {
      if (!found.burgers.empty()) *message = "expected one burger, found " + std::to_string(found.burgers.size());
      return false;
    }
    *p_b = found.burgers[0].p_W - Eigen::Vector3d(0, 0, thickness);
    return true;
  };
}

}  // namespace spatula::trials
