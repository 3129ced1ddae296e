// spatula render: the kitchen, rendered off-screen (EGL), to a PNG.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "cli/commands.h"
#include "cli/options.h"
#include "common/demand.h"
#include "common/stats.h"
#include "common/stopwatch.h"
#include "sim/perturbation.h"
#include "sim/renderer.h"
#include "trials/realism.h"

namespace spatula::cli {
namespace {

// Reach of a geom along its body's z axis from its centre, m, for the geom
// types a patty is built of.
double ZExtent(const mjModel* m, int g) {
  const mjtNum* q = m->geom_quat + 4 * g;
  mjtNum R[9];
  mju_quat2Mat(R, q);
  const mjtNum* s = m->geom_size + 3 * g;
  const double az = std::abs(R[8]);  // |z of the geom's own z axis|
  const double radial = std::sqrt(std::max(0.0, 1 - az * az));
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: return s[0];
    case mjGEOM_CAPSULE: return az * s[1] + s[0];
    case mjGEOM_CYLINDER: return az * s[1] + radial * s[0];
    case mjGEOM_BOX:
      return std::abs(R[6]) * s[0] + std::abs(R[7]) * s[1] + std::abs(R[8]) * s[2];
    default: return m->geom_rbound[g];
  }
}

// Top and bottom of the burger's collision geoms along its body z, from the
// body origin, m (visual marks, contype = conaffinity = 0, are paint on the
// faces and do not count).
void BurgerExtent(const mjModel* m, int body, double* top, double* bottom) {
  *top = 0;
  *bottom = 0;
  for (int g = m->body_geomadr[body]; g < m->body_geomadr[body] + m->body_geomnum[body]; ++g) {
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    *top = std::max(*top, m->geom_pos[3 * g + 2] + ZExtent(m, g));
    *bottom = std::min(*bottom, m->geom_pos[3 * g + 2] - ZExtent(m, g));
  }
}

struct RenderArgs {
  std::string model = sim::kDefaultModelPath;
  std::string camera = sim::kOverheadCameraName;
  int width = 640;
  int height = 480;
  std::array<double, 2> burger{};
  bool park = false;
  int repeat = 0;
  std::string out;
  std::string realism = "ideal";
  uint64_t seed = 1;
};

int RunRender(const RenderArgs& args, const std::array<double, 2>* burger_xy) {
  const std::string& camera = args.camera;
  const int width = args.width, height = args.height, repeat = args.repeat;
  const std::string& out = args.out;
  KitchenScene scene;
  if (const int code = LoadKitchenScene("render", args.model, burger_xy, args.park, &scene); code != 0) {
    return code;
  }
  ApplyRealismLook(args.realism, args.seed, &scene);
  const mjModel* m = scene.model.get();
  if (mj_name2id(m, mjOBJ_CAMERA, camera.c_str()) < 0) {
    std::string names;
    for (int c = 0; c < m->ncam; ++c) {
      const char* name = mj_id2name(m, mjOBJ_CAMERA, c);
      names += std::string(c ? ", " : "") + (name ? name : "(unnamed)");
    }
    std::fprintf(stderr, "spatula render: --camera %s: the world has no such camera (it has %s)\n",
                 camera.c_str(), names.c_str());
    return 2;
  }
  sim::RendererOptions options;
  options.width = width;
  options.height = height;
  std::string error;
  if (!options.IsValid(&error)) {
    std::fprintf(stderr, "spatula render: %s\n", error.c_str());
    return 2;
  }
  sim::RendererResult made = sim::Renderer::Create(m, options);
  if (!made.renderer) {
    std::fprintf(stderr, "spatula render: %s\n", made.message.c_str());
    return made.status == sim::RendererStatus::kInvalidOptions ? 2 : 1;
  }
  std::printf("%s\n", made.message.c_str());

  // The first frame pays for shader compilation; time the others.
  sim::RenderResult frame = made.renderer->Render(m, scene.data.get(), camera);
  std::vector<double> times_ms;
  for (int i = 0; i < repeat && frame.ok(); ++i) {
    const Stopwatch watch;
    frame = made.renderer->Render(m, scene.data.get(), camera);
    times_ms.push_back(1e3 * watch.ElapsedS());
  }
  if (!frame.ok()) {
    std::fprintf(stderr, "spatula render: %s\n", frame.message.c_str());
    return 1;
  }
  vision::ApplySensorNoise(scene.noise, &frame.image);
  if (!times_ms.empty()) {
    const Summary t = Summarise(times_ms);
    std::printf("render %d x %d px, camera %s: median %.1f ms over %zu frames (min %.1f, max %.1f)\n",
                width, height, camera.c_str(), t.median, t.count, Quantile(times_ms, 0.0), t.max);
  }
  if (!sim::WritePng(frame.image, out, &error)) {
    std::fprintf(stderr, "spatula render: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s (%d x %d px, camera %s)\n", out.c_str(), width, height, camera.c_str());
  return 0;
}

}  // namespace

int LoadKitchenScene(const std::string& command, const std::string& model_path,
                     const std::array<double, 2>* burger_xy, bool park, KitchenScene* scene) {
  std::string error;
  scene->model = sim::LoadModelFromFile(model_path, &error);
  if (!scene->model) {
    std::fprintf(stderr, "spatula %s: %s\n", command.c_str(), error.c_str());
    return 2;
  }
  const mjModel* m = scene->model.get();
  if (!sim::ResolveKitchenLayout(m, model_path, &scene->layout, &error)) {
    std::fprintf(stderr, "spatula %s: %s\n", command.c_str(), error.c_str());
    return 2;
  }
  scene->data = sim::MakeData(m);
  mjData* d = scene->data.get();
  mj_resetDataKeyframe(m, d, scene->layout.home_key_id);
  double bottom = 0;
  BurgerExtent(m, scene->layout.burger_body_id, &scene->burger_top_offset_m, &bottom);
  scene->burger_thickness_m = scene->burger_top_offset_m - bottom;
  if (park) {
    const int j = scene->layout.joint_id[0];
    const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
    d->qpos[scene->layout.qpos_adr[0]] = std::abs(hi - M_PI) <= std::abs(lo + M_PI) ? hi : lo;
  }

  if (burger_xy != nullptr) {
    const double x = (*burger_xy)[0], y = (*burger_xy)[1];
    // The whole burger on the grill's top face (the world's ranges).
    Eigen::Vector2d range[2];
    sim::BurgerRangeOnGrill(scene->layout, 0.5 * sim::BurgerFromModel(m).diameter_m, &range[0], &range[1]);
    for (int i = 0; i < 2; ++i) {
      if ((*burger_xy)[i] < range[i][0] || (*burger_xy)[i] > range[i][1]) {
        std::fprintf(stderr, "spatula %s: --burger %c = %.3f m is outside the grill [%.3f, %.3f] m\n",
                     command.c_str(), "xy"[i], (*burger_xy)[i], range[i][0], range[i][1]);
        return 2;
      }
    }
    // Flat on the grill: identity orientation, bottom face on the top face.
    mjtNum* q = d->qpos + m->jnt_qposadr[scene->layout.burger_joint_id];
    q[0] = x;
    q[1] = y;
    q[2] = scene->layout.grill_height_m - bottom;
    q[3] = 1;
    q[4] = q[5] = q[6] = 0;
  }
  mj_forward(m, d);
  return 0;
}

Eigen::Vector3d BurgerTopCentre(const KitchenScene& scene) {
  const int b = scene.layout.burger_body_id;
  const mjtNum* p = scene.data->xpos + 3 * b;
  const mjtNum* R = scene.data->xmat + 9 * b;  // row-major; column 2 is body z
  return Eigen::Vector3d(p[0] + scene.burger_top_offset_m * R[2],
                         p[1] + scene.burger_top_offset_m * R[5],
                         p[2] + scene.burger_top_offset_m * R[8]);
}

void ApplyRealismLook(const std::string& profile_name, uint64_t seed, KitchenScene* scene) {
  trials::RealismProfile profile;
  trials::ProfileByName(profile_name, &profile);  // the option's check admits only known names
  const trials::RealismDraw draw = trials::DrawRealism(profile, seed);
  std::string error;
  SPATULA_DEMAND(sim::ApplySceneLook(scene->model.get(), scene->layout, draw.world.look, &error));
  scene->noise = draw.camera;
  mj_forward(scene->model.get(), scene->data.get());
}

void AddRealismLookOptions(CLI::App* cmd, std::string* profile, uint64_t* seed) {
  cmd->add_option("--realism", *profile,
                  "draw the lights, the patty's colours and the camera's exposure and noise from this realism "
                  "profile: " + trials::RealismProfileNameList())
      ->check(CLI::IsMember(trials::RealismProfileNames()))
      ->capture_default_str();
  cmd->add_option("--seed", *seed, "seed of the realism draw")->capture_default_str();
}

void AddRenderCommand(CLI::App* app, int* exit_code) {
  CLI::App* cmd = app->add_subcommand(
      "render", "Render the world off-screen (EGL, home keyframe) to a PNG");
  auto args = std::make_shared<RenderArgs>();
  cmd->add_option("--model", args->model, "MJCF world file")->capture_default_str();
  cmd->add_option("--camera", args->camera, "model camera to render")->capture_default_str();
  cmd->add_option("--width", args->width, "image width, px")->capture_default_str();
  cmd->add_option("--height", args->height, "image height, px")->capture_default_str();
  CLI::Option* burger =
      AddPointOption(cmd, "--burger", &args->burger, "lay the burger flat on the grill at X,Y (m, world)");
  cmd->add_flag("--park", args->park,
                "turn the arm (joint1) behind its base, out of the overhead camera's view");
  cmd->add_option("--repeat", args->repeat,
                  "render this many more frames and print the median time per frame")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", args->out, "PNG file to write")->required();
  AddRealismLookOptions(cmd, &args->realism, &args->seed);
  cmd->callback([args, burger, exit_code] {
    *exit_code = RunRender(*args, burger->count() > 0 ? &args->burger : nullptr);
  });
}

}  // namespace spatula::cli
