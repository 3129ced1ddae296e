#include "trials/vision_bench.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

#include "common/random.h"
#include "common/stats.h"
#include "common/stopwatch.h"
#include "sim/model_loader.h"
#include "sim/perturbation.h"
#include "sim/renderer.h"
#include "sim/track_and_judge.h"
#include "trials/camera_locator.h"
#include "vision/burger_detector.h"

namespace spatula::trials {
namespace {

// The arm holding its blade over the grill near (0.62, 0.03) m (the kitchen's
// former home); joint1 turned within +- this swings it across the grill.
constexpr double kOverGrillPose[] = {0, 0.11, 0.92, 0, -1.03, 0};
constexpr double kSwingRad = 0.35;
// Tries at placing a patty partly under the blade, on the grill.
constexpr int kPlacementTries = 30;

// What one image shows: where the patty lies (bottom centre, m, world),
// which side is up, and the arm's pose.
struct Scene {
  std::string kind = "open";
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  bool seared_up = false;
};

// The nominal kitchen and what the robot knows of it.
struct Kitchen {
  sim::ModelPtr nominal, truth;
  sim::KitchenLayout layout;
  double thickness_m = 0, radius_m = 0;
  Eigen::Vector2d x_range, y_range;  // where a patty's centre may lie
  vision::CameraModel calibrated;
  vision::DetectorOptions detector;
};

bool LoadKitchen(const std::string& path, Kitchen* k, std::string* error) {
  k->nominal = sim::LoadModelFromFile(path, error);
  if (!k->nominal) return false;
  if (!sim::ResolveKitchenLayout(k->nominal.get(), path, &k->layout, error)) return false;
  const sim::BurgerSpec burger = sim::BurgerFromModel(k->nominal.get());
  k->thickness_m = burger.thickness_m;
  k->radius_m = 0.5 * burger.diameter_m;
  sim::BurgerRangeOnGrill(k->layout, k->radius_m, &k->x_range, &k->y_range);
  k->x_range = Eigen::Vector2d(std::max(k->x_range[0], k->layout.grill_reach_x_m[0]),
                               std::min(k->x_range[1], k->layout.grill_reach_x_m[1]));
  k->y_range = Eigen::Vector2d(std::max(k->y_range[0], k->layout.grill_reach_y_m[0]),
                               std::min(k->y_range[1], k->layout.grill_reach_y_m[1]));
  sim::DataPtr d = sim::MakeData(k->nominal.get());
  mj_kinematics(k->nominal.get(), d.get());
  mj_camlight(k->nominal.get(), d.get());
  const sim::RendererOptions size;
  k->calibrated = sim::MakeCameraModel(k->nominal.get(), d.get(), k->layout.overhead_camera_id, size.width,
                                       size.height);
  k->detector = GrillDetectorOptions(k->layout, k->thickness_m);
  k->truth.reset(mj_copyModel(nullptr, k->nominal.get()));
  return true;
}

// The distance from the blade's centre to its edge along the world x-y
// direction `dir`, m (the blade's tilt ignored).
double ToBladeEdge(const mjData* d, const sim::KitchenLayout& layout, const Eigen::Vector2d& dir) {
  const mjtNum* R = d->site_xmat + 9 * layout.site_id;  // row-major; columns: the site's axes
  const double along_x = std::abs(dir.x() * R[0] + dir.y() * R[3]);
  const double along_y = std::abs(dir.x() * R[1] + dir.y() * R[4]);
  const double hx = 0.5 * layout.blade_length_m, hy = 0.5 * layout.blade_width_m;
  return std::min(along_x > 1e-9 ? hx / along_x : 1e9, along_y > 1e-9 ? hy / along_y : 1e9);
}

// Swings the arm over the grill and lays the patty partly under its blade
// (the blade covering 30-80 % of its radius); false if no such place on
// the grill was found.
bool PlaceUnderBlade(const Kitchen& k, mjData* d, RandomStream* r, Scene* scene) {
  const mjModel* m = k.truth.get();
  for (int j = 0; j < sim::kNumArmJoints; ++j) d->qpos[k.layout.qpos_adr[j]] = kOverGrillPose[j];
  d->qpos[k.layout.qpos_adr[0]] = kSwingRad * (2 * r->Uniform01() - 1);
  mj_kinematics(m, d);
  const Eigen::Vector2d blade(d->site_xpos[3 * k.layout.site_id], d->site_xpos[3 * k.layout.site_id + 1]);
  for (int t = 0; t < kPlacementTries; ++t) {
    const double angle = 2 * M_PI * r->Uniform01();
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    const double s = k.radius_m * (0.2 + 0.5 * r->Uniform01());
    const Eigen::Vector2d c = blade + (ToBladeEdge(d, k.layout, dir) + s) * dir;
    if (c.x() >= k.x_range[0] && c.x() <= k.x_range[1] && c.y() >= k.y_range[0] && c.y() <= k.y_range[1]) {
      scene->p_W.head<2>() = c;
      return true;
    }
  }
  return false;
}

// Image `seed`'s scene, set into the truth (its model already perturbed).
Scene SetScene(const Kitchen& k, const VisionBenchOptions& o, const sim::KitchenLayout& truth_layout,
               double thickness_m, mjData* d, RandomStream* r) {
  const mjModel* m = k.truth.get();
  Scene scene;
  mj_resetDataKeyframe(m, d, truth_layout.home_key_id);
  const double u = r->Uniform01();
  scene.seared_up = r->Uniform01() < 0.5;
  scene.p_W = Eigen::Vector3d(r->Uniform(k.x_range[0], k.x_range[1]), r->Uniform(k.y_range[0], k.y_range[1]),
                              truth_layout.grill_height_m);
  if (u < o.empty_fraction) {
    // The patty parked behind the robot, out of view.
    scene.kind = "empty";
    scene.p_W = Eigen::Vector3d(-0.30, -0.70, 0.0);
  } else if (u < o.empty_fraction + o.occluded_fraction) {
    scene.kind = PlaceUnderBlade(k, d, r, &scene) ? "occluded" : "open";
    if (scene.kind == "open") mj_resetDataKeyframe(m, d, truth_layout.home_key_id);
  }
  sim::PlaceBurgerFlat(m, d, truth_layout, scene.p_W, thickness_m);
  if (scene.seared_up) {
    // Turned over about its x axis: the seared face up.
    mjtNum* q = d->qpos + m->jnt_qposadr[truth_layout.burger_joint_id] + 3;
    q[0] = 0;
    q[1] = 1;
    q[2] = q[3] = 0;
  }
  mj_forward(m, d);
  return scene;
}

// The nearest of `found` to `p_W` (x-y), m; -1 if none.
double Nearest(const vision::DetectionResult& found, const Eigen::Vector3d& p_W, const vision::BurgerDetection** best) {
  double e = -1;
  for (const vision::BurgerDetection& b : found.burgers) {
    const double d = (b.p_W - p_W).head<2>().norm();
    if (e < 0 || d < e) {
      e = d;
      if (best) *best = &b;
    }
  }
  return e;
}

// One image: draw, render, detect, score.
bool OneImage(Kitchen* k, sim::Renderer* renderer, const VisionBenchOptions& o, uint64_t seed, VisionBenchRecord* rec,
              std::string* error) {
  const RealismDraw draw = DrawRealism(o.profile, seed);
  RandomStream r(MixSeed(seed ^ 0x56495349304E42ull));  // the scene's own stream
  mjModel* m = k->truth.get();
  mj_copyModel(m, k->nominal.get());  // the same model, so the renderer's textures hold
  sim::WorldPerturbation truth;
  AddToTruth(draw, &truth);
  const double thickness = std::isnan(truth.burger_thickness_m) ? k->thickness_m : truth.burger_thickness_m;
  sim::KitchenLayout truth_layout = k->layout;
  if (!sim::ApplyWorldPerturbation(m, k->layout, truth, error) ||
      !sim::ResolveKitchenLayout(m, o.model_path, &truth_layout, error)) {
    return false;
  }
  sim::DataPtr d = sim::MakeData(m);
  const Scene scene = SetScene(*k, o, truth_layout, thickness, d.get(), &r);
  sim::RenderResult frame = renderer->Render(m, d.get(), sim::kOverheadCameraName);
  if (!frame.ok()) {
    *error = frame.message;
    return false;
  }
  vision::SensorNoise noise = draw.camera;
  noise.noise_grey = o.max_noise_grey * r.Uniform01();
  vision::ApplySensorNoise(noise, &frame.image);
  const vision::MarkerCalibration calibration = CalibrateOverhead(frame.image, k->calibrated, k->nominal.get());
  const vision::DetectionResult found = vision::DetectBurgers(frame.image, calibration.camera, k->detector);
  const vision::DetectionResult installed = vision::DetectBurgers(frame.image, k->calibrated, k->detector);
  const vision::DetectionResult own = vision::DetectBurgers(frame.image, frame.camera, k->detector);

  rec->seed = seed;
  rec->kind = scene.kind;
  rec->seared_up = scene.seared_up;
  rec->self_calibrated = calibration.ok;
  rec->detections = static_cast<int>(found.burgers.size());
  rec->message = found.message + "; " + calibration.message;
  for (const vision::BurgerDetection& b : found.burgers) {
    if (scene.kind == "empty" || (b.p_W - scene.p_W).head<2>().norm() > o.false_beyond_m) ++rec->false_detections;
  }
  if (scene.kind != "empty") {
    const vision::BurgerDetection* best = nullptr;
    rec->error_m = Nearest(found, scene.p_W, &best);
    rec->error_true_camera_m = Nearest(own, scene.p_W, nullptr);
    rec->error_installed_camera_m = Nearest(installed, scene.p_W, nullptr);
    rec->face_right = best != nullptr && (best->colour == "seared") == scene.seared_up;
    if (best != nullptr) rec->saturation = best->saturation;
  }
  return true;
}

void Percentiles(const std::vector<double>& e, double* p50, double* p90, double* p99, double* max) {
  if (e.empty()) return;
  *p50 = Quantile(e, 0.5);
  *p90 = Quantile(e, 0.9);
  *p99 = Quantile(e, 0.99);
  *max = Quantile(e, 1.0);
}

// One camera's figures over the patty images: how many it found within
// found_within_m, and the errors of its nearest detections within
// false_beyond_m (farther ones are false, not errors).
struct CameraTally {
  int found = 0;
  std::vector<double> errors;
  void Add(double error_m, const VisionBenchOptions& o) {
    found += error_m >= 0 && error_m <= o.found_within_m;
    if (error_m >= 0 && error_m <= o.false_beyond_m) errors.push_back(error_m);
  }
};

// Percentiles of errors, m, as the JSON's mm.
nlohmann::json ErrorsMm(double p50_m, double p90_m, double p99_m, double max_m) {
  return {{"p50", 1e3 * p50_m}, {"p90", 1e3 * p90_m}, {"p99", 1e3 * p99_m}, {"max", 1e3 * max_m}};
}

}  // namespace

bool VisionBenchOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  std::string sub;
  if (images < 1 || images > 1000000) {
    msg << "images = " << images << " must be in [1, 1000000]";
  } else if (first_seed <= kVisionTuningSeedHi) {
    msg << "seed = " << first_seed << " must exceed " << kVisionTuningSeedHi
        << " (seeds " << kVisionTuningSeedLo << "-" << kVisionTuningSeedHi << " tuned the detector)";
  } else if (std::any_of(std::begin(kVisionTuningRunSeeds), std::end(kVisionTuningRunSeeds), [&](uint64_t t) {
               return first_seed < t + kVisionTuningRunImages && t < first_seed + static_cast<uint64_t>(images);
             })) {
    msg << "seeds " << first_seed << "-" << first_seed + images - 1 << " overlap a run that tuned the detector "
        << "(from 1000000 or 2000000, 100 images each)";
  } else if (!profile.IsValid(&sub)) {
    msg << sub;
  } else if (!(max_noise_grey >= 0 && max_noise_grey <= 20)) {
    msg << "max_noise_grey = " << max_noise_grey << " must be in [0, 20] grey levels";
  } else if (!(empty_fraction >= 0 && occluded_fraction >= 0 && empty_fraction + occluded_fraction <= 1)) {
    msg << "empty_fraction and occluded_fraction must be >= 0 and sum to at most 1";
  } else if (!(found_within_m > 0 && false_beyond_m >= found_within_m)) {
    msg << "found_within_m must be > 0 and false_beyond_m >= it";
  }
  if (error) *error = msg.str();
  return msg.str().empty();
}

VisionBenchResult RunVisionBench(const VisionBenchOptions& o) {
  VisionBenchResult out;
  if (!o.IsValid(&out.message)) return out;
  const Stopwatch watch;
  Kitchen k;
  if (!LoadKitchen(o.model_path, &k, &out.message)) return out;
  sim::RendererResult made = sim::Renderer::Create(k.truth.get());
  if (!made.renderer) {
    out.message = made.message;
    return out;
  }
  int found_open = 0, open = 0, found_occluded = 0, face_right = 0;
  CameraTally calibrated, true_camera, installed;
  for (int i = 0; i < o.images; ++i) {
    VisionBenchRecord rec;
    if (!OneImage(&k, made.renderer.get(), o, o.first_seed + i, &rec, &out.message)) return out;
    ++out.images;
    out.self_calibrated += rec.self_calibrated;
    out.false_detections += rec.false_detections;
    if (rec.kind == "empty") {
      ++out.empty_images;
      out.false_on_empty += rec.false_detections;
    } else {
      ++out.patty_images;
      const bool hit = rec.error_m >= 0 && rec.error_m <= o.found_within_m;
      calibrated.Add(rec.error_m, o);
      true_camera.Add(rec.error_true_camera_m, o);
      installed.Add(rec.error_installed_camera_m, o);
      face_right += hit && rec.face_right;
      if (rec.kind == "occluded") {
        ++out.occluded_images;
        found_occluded += hit;
      } else {
        ++open;
        found_open += hit;
      }
    }
    if (o.keep_records) out.records.push_back(rec);
  }
  out.detected = WilsonInterval(calibrated.found, out.patty_images);
  out.detected_open = WilsonInterval(found_open, open);
  out.detected_occluded = WilsonInterval(found_occluded, out.occluded_images);
  out.face_right = WilsonInterval(face_right, calibrated.found);
  out.detected_true_camera = WilsonInterval(true_camera.found, out.patty_images);
  out.detected_installed_camera = WilsonInterval(installed.found, out.patty_images);
  Percentiles(calibrated.errors, &out.error_p50_m, &out.error_p90_m, &out.error_p99_m, &out.error_max_m);
  Percentiles(true_camera.errors, &out.true_camera_p50_m, &out.true_camera_p90_m, &out.true_camera_p99_m,
              &out.true_camera_max_m);
  Percentiles(installed.errors, &out.installed_camera_p50_m, &out.installed_camera_p90_m,
              &out.installed_camera_p99_m, &out.installed_camera_max_m);
  out.seconds = watch.ElapsedS();
  out.ok = true;
  return out;
}

nlohmann::json VisionBenchToJson(const VisionBenchOptions& o, const VisionBenchResult& r) {
  auto rate = [](const Proportion& p) {
    return nlohmann::json{{"successes", p.successes}, {"trials", p.trials},
                          {"rate", std::isnan(p.rate) ? nlohmann::json() : nlohmann::json(p.rate)},
                          {"lo", p.lo}, {"hi", p.hi}};
  };
  nlohmann::json j = {
      {"options",
       {{"images", o.images}, {"first_seed", o.first_seed}, {"profile", o.profile.name},
        {"max_noise_grey", o.max_noise_grey}, {"empty_fraction", o.empty_fraction},
        {"occluded_fraction", o.occluded_fraction}, {"found_within_m", o.found_within_m},
        {"false_beyond_m", o.false_beyond_m},
        {"tuning_seeds", {kVisionTuningSeedLo, kVisionTuningSeedHi}}}},
      {"ok", r.ok},
      {"message", r.message},
      {"images", r.images},
      {"patty_images", r.patty_images},
      {"empty_images", r.empty_images},
      {"occluded_images", r.occluded_images},
      {"detection_rate", rate(r.detected)},
      {"detection_rate_open", rate(r.detected_open)},
      {"detection_rate_occluded", rate(r.detected_occluded)},
      {"detection_rate_true_camera", rate(r.detected_true_camera)},
      {"detection_rate_installed_camera", rate(r.detected_installed_camera)},
      {"self_calibrated_images", r.self_calibrated},
      {"face_right_rate", rate(r.face_right)},
      {"false_detections", r.false_detections},
      {"false_detections_on_empty", r.false_on_empty},
      {"false_detections_per_empty_image",
       r.empty_images > 0 ? nlohmann::json(static_cast<double>(r.false_on_empty) / r.empty_images) : nlohmann::json()},
      {"position_error_mm", ErrorsMm(r.error_p50_m, r.error_p90_m, r.error_p99_m, r.error_max_m)},
      {"position_error_true_camera_mm",
       ErrorsMm(r.true_camera_p50_m, r.true_camera_p90_m, r.true_camera_p99_m, r.true_camera_max_m)},
      {"position_error_installed_camera_mm", ErrorsMm(r.installed_camera_p50_m, r.installed_camera_p90_m,
                                                      r.installed_camera_p99_m, r.installed_camera_max_m)},
      {"seconds", r.seconds}};
  if (!r.records.empty()) {
    nlohmann::json recs = nlohmann::json::array();
    for (const VisionBenchRecord& x : r.records) {
      recs.push_back({{"seed", x.seed}, {"kind", x.kind}, {"seared_up", x.seared_up}, {"detections", x.detections},
                      {"false_detections", x.false_detections},
                      {"error_mm", x.error_m < 0 ? nlohmann::json() : nlohmann::json(1e3 * x.error_m)},
                      {"error_true_camera_mm",
                       x.error_true_camera_m < 0 ? nlohmann::json() : nlohmann::json(1e3 * x.error_true_camera_m)},
                      {"error_installed_camera_mm",
                       x.error_installed_camera_m < 0 ? nlohmann::json() : nlohmann::json(1e3 * x.error_installed_camera_m)},
                      {"self_calibrated", x.self_calibrated},
                      {"face_right", x.face_right}, {"saturation", x.saturation}, {"message", x.message}});
    }
    j["records"] = recs;
  }
  return j;
}

}  // namespace spatula::trials
