#include "taskspace/arm_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace spatula::taskspace {
namespace {

// What ClearanceAt says when no link geom is over the grill, m.
constexpr double kFarAboveM = 1e3;

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// The lowest z of geom `g`'s shape at its current pose (geom_xpos and the
// row-major geom_xmat of `data`), m: exact for spheres, capsules, cylinders
// and boxes, the bounding box of an ellipsoid, the bounding sphere of
// anything else (meshes, planes are not on the arm).
double LowestZ(const mjModel* m, const mjData* d, int g) {
  const double z = d->geom_xpos[3 * g + 2];
  const double* R = d->geom_xmat + 9 * g;  // row 2 (R[6..8]): the z components of the local axes
  const double* size = m->geom_size + 3 * g;
  const double a_z = std::abs(R[8]);  // the local z axis' z component
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      return z - size[0];
    case mjGEOM_CAPSULE:
      return z - size[1] * a_z - size[0];
    case mjGEOM_CYLINDER:
      return z - size[1] * a_z - size[0] * std::sqrt(std::max(0.0, 1 - a_z * a_z));
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID:
      return z - size[0] * std::abs(R[6]) - size[1] * std::abs(R[7]) - size[2] * a_z;
    default:
      return z - m->geom_rbound[g];
  }
}

}  // namespace

bool ArmClearanceOptions::IsValid(std::string* error) const {
  if (!(margin_m >= 0)) {
    *error = fmt::format("arm clearance margin_m = {} m must be >= 0", margin_m);
    return false;
  }
  if (sample_stride < 1) {
    *error = fmt::format("arm clearance sample_stride = {} must be >= 1", sample_stride);
    return false;
  }
  return true;
}

std::optional<ArmClearance> ArmClearance::FromMjModel(const mjModel* model, const planner::RobotModel& robot,
                                                      const std::string& grill_geom,
                                                      const ArmClearanceOptions& options, std::string* error) {
  if (!options.IsValid(error)) return std::nullopt;
  ArmClearance out;
  out.options_ = options;
  out.model_ = std::shared_ptr<const mjModel>(mj_copyModel(nullptr, model), [](const mjModel* m) {
    mj_deleteModel(const_cast<mjModel*>(m));
  });
  const mjModel* m = out.model_.get();
  // The arm's collidable geoms: those of the six link bodies themselves.
  for (int j = 0; j < kNumJoints; ++j) {
    const planner::LinkParams& link = robot.links()[j];
    const int body = mj_name2id(m, mjOBJ_BODY, link.body_name.c_str());
    if (body < 0) {
      *error = fmt::format("arm clearance: link body '{}' is not in the model", link.body_name);
      return std::nullopt;
    }
    out.qpos_adr_[j] = link.qpos_adr;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] == body && (m->geom_contype[g] || m->geom_conaffinity[g])) out.link_geoms_.push_back(g);
    }
  }
  // The grill's top face and footprint, from its box at the model's rest pose.
  const int grill = mj_name2id(m, mjOBJ_GEOM, grill_geom.c_str());
  if (grill < 0 || m->geom_type[grill] != mjGEOM_BOX) {
    *error = fmt::format("arm clearance: the model has no box geom '{}' for the grill", grill_geom);
    return std::nullopt;
  }
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  mj_kinematics(m, data.get());
  const double* R = data->geom_xmat + 9 * grill;
  const double* size = m->geom_size + 3 * grill;
  const double* p = data->geom_xpos + 3 * grill;
  Eigen::Vector3d half_extent_W;
  for (int i = 0; i < 3; ++i) {
    half_extent_W[i] = size[0] * std::abs(R[3 * i]) + size[1] * std::abs(R[3 * i + 1]) + size[2] * std::abs(R[3 * i + 2]);
  }
  out.grill_top_z_m_ = p[2] + half_extent_W.z();
  out.grill_x_range_m_ = Eigen::Vector2d(p[0] - half_extent_W.x(), p[0] + half_extent_W.x());
  out.grill_y_range_m_ = Eigen::Vector2d(p[1] - half_extent_W.y(), p[1] + half_extent_W.y());
  return out;
}

double ArmClearance::ClearanceAt(const JointVec<double>& q, mjData* data, int* geom) const {
  const mjModel* m = model_.get();
  for (int j = 0; j < kNumJoints; ++j) data->qpos[qpos_adr_[j]] = q[j];
  mj_kinematics(m, data);
  double lowest = kFarAboveM;
  *geom = -1;
  for (int g : link_geoms_) {
    // Only where the geom's bounding circle overlaps the grill's footprint:
    // beside the grill a link may go lower than its top.
    const double x = data->geom_xpos[3 * g], y = data->geom_xpos[3 * g + 1], r = m->geom_rbound[g];
    const double dx = std::max({grill_x_range_m_[0] - x, 0.0, x - grill_x_range_m_[1]});
    const double dy = std::max({grill_y_range_m_[0] - y, 0.0, y - grill_y_range_m_[1]});
    if (dx * dx + dy * dy > r * r) continue;
    const double clearance = LowestZ(m, data, g) - grill_top_z_m_;
    if (clearance < lowest) {
      lowest = clearance;
      *geom = g;
    }
  }
  return lowest;
}

double ArmClearance::ClearanceAt(const JointVec<double>& q, std::string* geom) const {
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(model_.get()));
  int g = -1;
  const double clearance = ClearanceAt(q, data.get(), &g);
  if (geom) *geom = g >= 0 ? mj_id2name(model_.get(), mjOBJ_GEOM, g) : "";
  return clearance;
}

std::vector<BladeFixedBall> ArmClearance::BladeFixedBalls(const planner::RobotModel& robot) const {
  // A geom's centre in the blade frame at three postures that differ in
  // every joint: those that do not move are fixed in it.
  constexpr double kFixedToleranceM = 1e-9;
  const mjModel* m = model_.get();
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  std::vector<std::vector<Eigen::Vector3d>> centres_S(link_geoms_.size());
  for (double angle : {0.0, 0.7, -1.9}) {
    const JointVec<double> q = JointVec<double>::Constant(angle);
    for (int j = 0; j < kNumJoints; ++j) data->qpos[qpos_adr_[j]] = q[j];
    mj_kinematics(m, data.get());
    Eigen::Vector3d p_WS;
    Eigen::Matrix3d R_WS;
    robot.SitePose(q, &p_WS, &R_WS);
    for (size_t i = 0; i < link_geoms_.size(); ++i) {
      const Eigen::Vector3d p_WG = Eigen::Map<const Eigen::Vector3d>(data->geom_xpos + 3 * link_geoms_[i]);
      centres_S[i].push_back(R_WS.transpose() * (p_WG - p_WS));
    }
  }
  std::vector<BladeFixedBall> out;
  for (size_t i = 0; i < link_geoms_.size(); ++i) {
    const std::vector<Eigen::Vector3d>& c = centres_S[i];
    if ((c[1] - c[0]).norm() > kFixedToleranceM || (c[2] - c[0]).norm() > kFixedToleranceM) continue;
    out.push_back({c[0], m->geom_rbound[link_geoms_[i]]});
  }
  return out;
}

ArmClearanceCheck ArmClearance::Check(const NodeTrajectory& samples, const std::string& name) const {
  ArmClearanceCheck out;
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(model_.get()));
  const int n = samples.num_nodes();
  const int intervals = std::max(1, n - 1);
  for (int k = 0; k < n; k = (k == n - 1) ? n : std::min(k + options_.sample_stride, n - 1)) {
    int g = -1;
    const double clearance = ClearanceAt(samples.q.row(k).transpose(), data.get(), &g);
    if (g < 0 || clearance >= options_.margin_m) continue;
    out.ok = false;
    out.sample = k;
    out.t_s = samples.T * k / intervals;
    out.geom = mj_id2name(model_.get(), mjOBJ_GEOM, g);
    out.clearance_m = clearance;
    const std::string where = fmt::format("at sample {} (t={:.3f} s, {})", k, out.t_s, name);
    out.message = clearance < 0 ? fmt::format("{} comes {:.0f} mm into the grill {}", out.geom, -1e3 * clearance, where)
                                : fmt::format("{} comes within {:.0f} mm of the grill (margin {:.0f} mm) {}", out.geom,
                                              1e3 * clearance, 1e3 * options_.margin_m, where);
    return out;
  }
  return out;
}

}  // namespace spatula::taskspace
