#include <cmath>
#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "planner/robot_model.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "trials/planner_world.h"

namespace spatula::cli {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

int RunModel(const std::string& path) {
  std::string error;
  sim::ModelPtr model = sim::LoadModelFromFile(path, &error);
  if (!model) {
    std::fprintf(stderr, "spatula model: %s\n", error.c_str());
    return 2;
  }
  sim::KitchenLayout layout;
  if (!sim::ResolveKitchenLayout(model.get(), path, &layout, &error)) {
    std::fprintf(stderr, "spatula model: %s\n", error.c_str());
    return 2;
  }
  std::optional<planner::RobotModel> robot =
      planner::RobotModel::FromMjModel(model.get(), sim::kSpatulaSiteName, &error);
  if (!robot) {
    std::fprintf(stderr, "spatula model: %s: %s\n", path.c_str(), error.c_str());
    return 2;
  }
  const mjModel* m = model.get();
  std::printf("world %s (%s): nq %d, nv %d, nu %d, bodies %d, geoms %d, timestep %.4f s\n",
              path.c_str(), sim::ResolveRepoPath(path).c_str(), m->nq, m->nv, m->nu, m->nbody, m->ngeom, m->opt.timestep);

  std::printf("\narm joints (planner link = joint's body plus welded children):\n");
  std::printf("  %-8s %-10s %17s %17s %11s %10s %10s %9s\n", "joint", "body", "range (rad)",
              "range (deg)", "speed rad/s", "torque N m", "mass kg", "armature");
  for (int i = 0; i < sim::kNumArmJoints; ++i) {
    const planner::LinkParams& L = robot->links()[i];
    const int a = layout.actuator_id[i];
    const double torque = m->actuator_ctrllimited[a] ? m->actuator_ctrlrange[2 * a + 1] *
                                                           m->actuator_gear[6 * a]
                                                     : INFINITY;
    std::printf("  %-8s %-10s [%6.3f, %6.3f] [%6.1f, %6.1f] %11.2f %10.1f %10.3f %9.3f\n",
                L.joint_name.c_str(), L.body_name.c_str(), L.q_min_rad, L.q_max_rad,
                L.q_min_rad * kRadToDeg, L.q_max_rad * kRadToDeg,
                layout.speed_limit_rad_s[i], torque, L.mass_kg, L.armature_kgm2);
  }

  // The spatula site at the home keyframe.
  sim::DataPtr data = sim::MakeData(m);
  mj_resetDataKeyframe(m, data.get(), layout.home_key_id);
  mj_forward(m, data.get());
  const mjtNum* p = data->site_xpos + 3 * layout.site_id;
  planner::JointVec<double> q_home;
  for (int i = 0; i < sim::kNumArmJoints; ++i) q_home[i] = data->qpos[layout.qpos_adr[i]];
  Eigen::Vector3d p_WS;
  Eigen::Matrix3d R_WS;
  robot->SitePose<double>(q_home, &p_WS, &R_WS);
  const Eigen::Vector3d o = planner::EulerZYXFromRotation<double>(R_WS);
  std::printf("\nspatula site '%s': blade %.3f x %.3f x %.4f m (length x width x thickness)\n",
              sim::kSpatulaSiteName, layout.blade_length_m, layout.blade_width_m,
              layout.blade_thickness_m);
  std::printf("  at home: p_WS = (%.4f, %.4f, %.4f) m, o = (%.4f, %.4f, %.4f) rad\n", p[0],
              p[1], p[2], o[0], o[1], o[2]);
  std::printf("  home q = [");
  for (int i = 0; i < sim::kNumArmJoints; ++i) std::printf("%s%.4f", i ? ", " : "", q_home[i]);
  std::printf("] rad\n");

  std::printf("\ngrill: top face at h_g = %.4f m, x [%.3f, %.3f], y [%.3f, %.3f] m\n", layout.grill_height_m,
              layout.grill_x_m[0], layout.grill_x_m[1], layout.grill_y_m[0], layout.grill_y_m[1]);
  planner::PlannerWorld world;
  if (!trials::MakePlannerWorld(m, layout, &world, &error)) {
    std::fprintf(stderr, "spatula model: %s: %s\n", path.c_str(), error.c_str());
    return 2;
  }
  std::printf("  the planner's burger centre: x [%.3f, %.3f], y [%.3f, %.3f] m (on the grill, within %s, %s)\n",
              world.grill_x_range_m[0], world.grill_x_range_m[1], world.grill_y_range_m[0], world.grill_y_range_m[1],
              sim::kGrillReachXNumeric, sim::kGrillReachYNumeric);
  std::printf("spatula workspace (Constraint 1): (%.2f, %.2f, %.2f) .. (%.2f, %.2f, %.2f) m\n", world.site_lower_m.x(),
              world.site_lower_m.y(), world.site_lower_m.z(), world.site_upper_m.x(), world.site_upper_m.y(),
              world.site_upper_m.z());
  const int burger = layout.burger_body_id;
  std::printf("burger: body '%s', mass %.3f kg\n", sim::kBurgerBodyName, m->body_mass[burger]);

  std::printf("\ncameras:\n");
  for (int c = 0; c < m->ncam; ++c) {
    const char* name = mj_id2name(m, mjOBJ_CAMERA, c);
    const mjtNum* cp = data->cam_xpos + 3 * c;
    std::printf("  %-10s at (%.3f, %.3f, %.3f) m, fovy %.1f deg\n", name ? name : "(unnamed)",
                cp[0], cp[1], cp[2], m->cam_fovy[c]);
  }
  return 0;
}

}  // namespace

void AddModelCommand(CLI::App* app, int* exit_code) {
  CLI::App* cmd = app->add_subcommand("model", "Print the loaded world: joints, limits, masses, "
                                               "the spatula site, cameras, the grill height");
  auto path = std::make_shared<std::string>(sim::kDefaultModelPath);
  cmd->add_option("--model", *path, "MJCF world file")->capture_default_str();
  cmd->callback([path, exit_code] { *exit_code = RunModel(*path); });
}

}  // namespace spatula::cli
