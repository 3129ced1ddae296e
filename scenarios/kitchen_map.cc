// KitchenMapJson: the grill, its reachable box, the robot base and the
// overhead camera's view, for map.png.
#include "scenarios/kitchen_map.h"

#include <cmath>

#include <Eigen/Core>

#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "planner/world.h"
#include "trials/planner_world.h"

namespace spatula::scenarios {
namespace {

nlohmann::json Pair(const Eigen::Vector2d& v) { return {v[0], v[1]}; }

// Where the corners of camera `cam`'s image meet the plane z = `plane_z_m`,
// [x, y] each; null when a corner ray does not reach it (a camera looking up).
nlohmann::json Footprint(const mjModel* m, const mjData* d, int cam, double plane_z_m) {
  const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(d->cam_xpos + 3 * cam);
  const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->cam_xmat + 9 * cam);
  const double tan_y = std::tan(0.5 * m->cam_fovy[cam] * M_PI / 180);
  const double aspect = m->vis.global.offheight > 0 ? double(m->vis.global.offwidth) / m->vis.global.offheight : 1;
  const double tan_x = aspect * tan_y;
  // The camera looks along its -z axis, x to the image's right, y up.
  const double corners[4][2] = {{-tan_x, tan_y}, {tan_x, tan_y}, {tan_x, -tan_y}, {-tan_x, -tan_y}};
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : corners) {
    const Eigen::Vector3d ray = R * Eigen::Vector3d(c[0], c[1], -1);
    if (ray.z() >= -1e-9) return nullptr;
    const double t = (plane_z_m - p.z()) / ray.z();
    if (t <= 0) return nullptr;
    const Eigen::Vector3d at = p + t * ray;
    out.push_back({at.x(), at.y()});
  }
  return out;
}

}  // namespace

nlohmann::json KitchenMapJson(const std::string& model_path) {
  std::string error;
  sim::ModelPtr m = sim::LoadModelFromFile(model_path, &error);
  if (!m) return nullptr;
  sim::KitchenLayout layout;
  if (!sim::ResolveKitchenLayout(m.get(), model_path, &layout, &error)) return nullptr;
  sim::DataPtr d = sim::MakeData(m.get());
  mj_forward(m.get(), d.get());  // cameras are placed by mj_camlight, after the kinematics
  nlohmann::json k;
  k["grill"] = {{"x_m", Pair(layout.grill_x_m)}, {"y_m", Pair(layout.grill_y_m)},
                {"top_z_m", layout.grill_height_m}};
  // Where a burger can be planned for, from the model already loaded.
  planner::PlannerWorld world;
  if (trials::MakePlannerWorld(m.get(), layout, &world, &error)) {
    k["reach"] = {{"x_m", Pair(world.grill_x_range_m)}, {"y_m", Pair(world.grill_y_range_m)}};
  }
  const int base = m->jnt_bodyid[layout.joint_id[0]];
  k["robot_base_m"] = {d->xpos[3 * base], d->xpos[3 * base + 1], d->xpos[3 * base + 2]};
  const int cam = layout.overhead_camera_id;
  if (cam >= 0) {
    k["camera"] = {{"position_m", {d->cam_xpos[3 * cam], d->cam_xpos[3 * cam + 1], d->cam_xpos[3 * cam + 2]}},
                   {"footprint_m", Footprint(m.get(), d.get(), cam, layout.grill_height_m)}};
  }
  return k;
}

}  // namespace spatula::scenarios
