#include "trials/transfer_trial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "planner/sequence_planner.h"
#include "sim/model_loader.h"
#include <memory>
#include <optional>

#include "trials/believed_world.h"
#include "trials/planner_factory.h"

namespace spatula::trials {

bool TransferTrialOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  std::string sub;
  const bool spot_default = tray_spot_xy_W.array().isNaN().all();
  if (!burger_p_W.allFinite()) {
    msg << "burger location must be finite";
  } else if (!spot_default && !tray_spot_xy_W.allFinite()) {
    msg << "tray spot must be finite (or both NaN: the tray's centre)";
  } else if (!(carry_friction_safety > 0 && carry_friction_safety <= 1)) {
    msg << "carry_friction_safety = " << carry_friction_safety << " must be in (0, 1]";
  } else if (!std::isnan(set_down_lead_m) && !(std::abs(set_down_lead_m) <= 0.1)) {
    msg << "set_down_lead_m = " << set_down_lead_m << " m must be in [-0.1, 0.1] (or NaN: the planner's)";
  } else if (!(settle_s >= 0 && settle_s <= 10)) {
    msg << "settle_s = " << settle_s << " s must be in [0, 10]";
  } else if (!(contact_window_s > 0 && contact_window_s <= 1)) {
    msg << "contact_window_s = " << contact_window_s << " s must be in (0, 1]";
  } else if (!perturbation.IsValid(&sub)) {
    msg << "perturbation: " << sub;
  } else if (!belief.IsValid(&sub)) {
    msg << sub;
  } else if (!planner.IsValid(&sub)) {
    msg << "planner: " << sub;
  } else if (!tracker.IsValid(&sub)) {
    msg << sub;
  } else if (!judge.IsValid(&sub)) {
    msg << sub;
  }
  if (error) *error = msg.str();
  return msg.str().empty();
}

namespace {

// Step times carry rounding; a time within this of a segment's end is at it.
constexpr double kTimeEpsS = 1e-9;
// The side wall the carry crosses (sim/models/kitchen.xml).
constexpr const char* kSideWallGeomName = "wall_right";

// The side wall's box (centre and half sizes, m, world), from `model`.
struct WallBox {
  int geom_id = -1;
  Eigen::Vector3d centre_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_size_m = Eigen::Vector3d::Zero();
  // How high above the wall's top a body at p_W (m, world) reaching
  // `reach_m` sideways passes, or +infinity when it is not over the wall.
  double HeightOver(const Eigen::Vector3d& p_W, double reach_m) const {
    const Eigen::Vector2d d = (p_W - centre_W).head<2>().cwiseAbs();
    if (d.x() > half_size_m.x() + reach_m || d.y() > half_size_m.y() + reach_m) {
      return std::numeric_limits<double>::infinity();
    }
    return p_W.z() - (centre_W.z() + half_size_m.z());
  }
};

// The side wall's middle y and top z, m, world, from `model`.
bool SideWallOf(const mjModel* model, double* y_m, double* top_z_m, std::string* error, WallBox* box = nullptr) {
  const int g = mj_name2id(model, mjOBJ_GEOM, kSideWallGeomName);
  if (g < 0 || model->geom_type[g] != mjGEOM_BOX || model->geom_bodyid[g] != 0) {
    *error = std::string("the model has no box geom \"") + kSideWallGeomName +
             "\" of the world body (the wall a transfer crosses)";
    return false;
  }
  *y_m = model->geom_pos[3 * g + 1];
  *top_z_m = model->geom_pos[3 * g + 2] + model->geom_size[3 * g + 2];
  if (box != nullptr) {
    box->geom_id = g;
    box->centre_W = Eigen::Vector3d(model->geom_pos + 3 * g);
    box->half_size_m = Eigen::Vector3d(model->geom_size + 3 * g);
  }
  return true;
}

}  // namespace

bool SideWallInto(const mjModel* model, TransferRequest* request, std::string* error) {
  return SideWallOf(model, &request->wall_y_m, &request->wall_top_z_m, error);
}

namespace {

// The spot on the believed tray (`tray_spot_xy_W`, NaN: its centre) where
// all of a patty `diameter_m` across lies on its top face, into `*spot_W`
// (bottom centre, m, world). False with the bound it breaks.
bool SpotOnTray(const Eigen::Vector2d& tray_spot_xy_W, const sim::TrayTop& tray, double diameter_m,
                Eigen::Vector3d* spot_W, std::string* error) {
  const Eigen::Vector2d spot_xy = tray_spot_xy_W.allFinite() ? tray_spot_xy_W : tray.centre_xy_W;
  const Eigen::Vector2d room = tray.half_size_m - Eigen::Vector2d::Constant(0.5 * diameter_m);
  for (int i = 0; i < 2; ++i) {
    const double lo = tray.centre_xy_W[i] - room[i], hi = tray.centre_xy_W[i] + room[i];
    if (!(spot_xy[i] >= lo && spot_xy[i] <= hi)) {
      std::ostringstream msg;
      msg << "tray spot " << (i == 0 ? "x" : "y") << " = " << spot_xy[i] << " m is outside [" << lo << ", " << hi
          << "] m, where all of the patty lies on the tray's top face";
      *error = msg.str();
      return false;
    }
  }
  *spot_W = Eigen::Vector3d(spot_xy.x(), spot_xy.y(), tray.top_z_m);
  return true;
}

// Every step of a tracked transfer: where the patty is as each segment
// ends, and how the blade and the patty clear the side wall.
class TransferWatch {
 public:
  TransferWatch(const mjModel* model, const sim::KitchenLayout& layout, const WallBox& wall,
                const sim::BurgerSpec& burger, const sim::SegmentEndHook& on_segment_end, TransferTrialResult* out)
      : model_(model), layout_(layout), wall_(wall), burger_(burger), on_segment_end_(on_segment_end), out_(out) {}

  bool AfterStep(mjData* d, double t) {
    RecordSegmentEnds(d, t);
    // The clearance over the side wall: of the blade's corners (flat, they
    // are its lowest points) over the wall's footprint, and of the patty's
    // bottom with its rim reaching over it. Contacts with it are booked too.
    Eigen::Vector3d p_WS, p_WB;
    Eigen::Matrix3d R_WS, R_WB;
    sim::ReadSitePose(d, layout_, &p_WS, &R_WS);
    sim::ReadBurgerPose(d, layout_, &p_WB, &R_WB);
    for (double sx : {-0.5, 0.5}) {
      for (double sy : {-0.5, 0.5}) {
        const Eigen::Vector3d corner_W =
            p_WS + R_WS * Eigen::Vector3d(sx * layout_.blade_length_m, sy * layout_.blade_width_m, 0);
        out_->blade_min_over_wall_m = std::min(out_->blade_min_over_wall_m, wall_.HeightOver(corner_W, 0));
      }
    }
    const Eigen::Vector3d p_bottom_W = p_WB - 0.5 * burger_.thickness_m * R_WB.col(2);
    out_->patty_min_over_wall_m =
        std::min(out_->patty_min_over_wall_m, wall_.HeightOver(p_bottom_W, 0.5 * burger_.diameter_m));
    for (int i = 0; i < d->ncon; ++i) {
      const int g1 = d->contact[i].geom1, g2 = d->contact[i].geom2;
      if (g1 != wall_.geom_id && g2 != wall_.geom_id) continue;
      const int other = g1 == wall_.geom_id ? g2 : g1;
      out_->blade_touched_wall |= other == layout_.blade_geom_id;
      out_->patty_touched_wall |= model_->geom_bodyid[other] == layout_.burger_body_id;
    }
    return false;
  }

 private:
  void RecordSegmentEnds(mjData* d, double t) {
    while (next_end_ < out_->segments.size() && t >= out_->segments[next_end_].end_s() - kTimeEpsS) {
      PattyAtSegmentEnd at;
      at.segment = out_->segments[next_end_].name;
      Eigen::Vector3d p_WS;
      Eigen::Matrix3d R_WS;
      sim::ReadBurgerPose(d, layout_, &at.p_WB, nullptr);
      sim::ReadSitePose(d, layout_, &p_WS, &R_WS);
      at.p_SB = sim::BurgerInBlade(at.p_WB, p_WS, R_WS);
      out_->patty_at_segment_end.push_back(at);
      if (on_segment_end_) on_segment_end_(at.segment, model_, d);
      ++next_end_;
    }
  }

  const mjModel* model_;
  const sim::KitchenLayout& layout_;
  const WallBox& wall_;
  const sim::BurgerSpec& burger_;
  const sim::SegmentEndHook& on_segment_end_;
  TransferTrialResult* out_;
  size_t next_end_ = 0;
};

// Tracks `trajectory` from `data`'s state and judges the patty on the
// `tray` at `spot_xy` (sim::TrackAndJudgeTransfer) into `*out`.
void TrackAndJudgeOnTray(const mjModel* model, mjData* data, const sim::KitchenLayout& layout,
                           const sim::JointTrajectory& trajectory, const sim::TrayTop& tray, const WallBox& wall,
                           const TransferTrialOptions& options, TransferTrialResult* out) {
  const sim::BurgerSpec burger = sim::BurgerFromModel(model);
  Eigen::Matrix3d R_WB_before;
  {
    Eigen::Vector3d p;
    sim::ReadBurgerPose(data, layout, &p, &R_WB_before);
  }
  TransferWatch watch(model, layout, wall, burger, options.on_segment_end, out);
  if (options.on_segment_end) options.on_segment_end("start", model, data);
  const sim::JudgedTransfer judged = sim::TrackAndJudgeTransfer(
      model, data, layout, trajectory, options.tracker, R_WB_before.col(2), tray, out->spot_W.head<2>(),
      sim::JudgeGeometryOf(layout, burger), options.judge, options.settle_s, options.contact_window_s,
      [&watch](mjData* d, double t) { return watch.AfterStep(d, t); });
  out->verdict = judged.verdict;
  out->bad_contacts = judged.bad_contacts;
  out->judged = true;
  out->p_WB_final = judged.at_end.p_WB;
  out->R_WB_final = judged.at_end.R_WB;
  out->set_down_error_W = judged.at_end.p_WB - 0.5 * burger.thickness_m * judged.at_end.R_WB.col(2) - out->spot_W;
  out->tracking = judged.tracking;
  out->status = FlipTrialResult::Status::kOk;
  out->message = out->tracking.message;
}

}  // namespace

TransferTrialResult RunTransferTrial(const std::string& model_path, const TransferTrialOptions& options) {
  TransferTrialResult out;
  std::string error;
  auto fail = [&](FlipTrialResult::Status status, const std::string& why) {
    out.status = status;
    out.message = why;
    return out;
  };
  constexpr auto kBadInput = FlipTrialResult::Status::kBadInput;
  constexpr auto kPlanFailed = FlipTrialResult::Status::kPlanFailed;
  if (!options.IsValid(&error)) return fail(kBadInput, error);
  // The world as the robot believes it to be (the planner's world, its
  // burger, the tray and the wall it plans for) and the truth.
  sim::ModelPtr model;
  sim::KitchenLayout layout;
  std::optional<BelievedWorld> believed;
  if (!LoadTrialWorlds(model_path, options.perturbation, options.belief, options.burger_p_W.z(), options.tracker,
                       &model, &layout, &believed, &error)) {
    if (believed) out.belief = believed->belief;
    return fail(kBadInput, error);
  }
  out.belief = believed->belief;
  sim::TrayTop believed_tray, tray;
  TransferRequest request;
  WallBox wall;
  double wall_y_m, wall_top_m;
  if (!sim::TrayTopFromModel(believed->model.get(), &believed_tray, &error) ||
      !SideWallInto(believed->model.get(), &request, &error) || !sim::TrayTopFromModel(model.get(), &tray, &error) ||
      !SideWallOf(model.get(), &wall_y_m, &wall_top_m, &error, &wall)) {
    return fail(kBadInput, model_path + ": " + error);
  }
  if (!planner::ValidateBurgerLocation(believed->planner_world, options.burger_p_W, &error)) {
    return fail(kBadInput, error);
  }
  if (!SpotOnTray(options.tray_spot_xy_W, believed_tray, believed->burger.diameter_m, &out.spot_W, &error)) {
    return fail(kBadInput, error);
  }
  PlannerChoice choice{options.planner_kind, options.planner, nullptr};
  choice.options.mu = out.planner_mu = out.belief.blade_friction;
  if (!choice.options.IsValid(&error)) return fail(kBadInput, "planner: " + error);
  const std::unique_ptr<TrialPlanner> planner = MakeTrialPlanner(choice, *believed, &error);
  if (!planner) return fail(kBadInput, "planner: " + error);

  // The arm at home, the patty flat at its true location, at rest; the
  // plan for the truth in x-y (no camera), the believed grill height in z.
  sim::DataPtr data = sim::MakeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), layout.home_key_id);
  sim::PlaceBurgerFlat(model.get(), data.get(), layout, options.burger_p_W,
                       sim::BurgerFromModel(model.get()).thickness_m);
  mj_forward(model.get(), data.get());
  request.p_b_W = options.burger_p_W;
  request.p_b_W.z() = out.belief.grill_height_m;
  request.p_tray_W = out.spot_W;
  request.carry_friction_safety = options.carry_friction_safety;
  request.set_down_lead_m = options.set_down_lead_m;
  for (int j = 0; j < sim::kNumArmJoints; ++j) request.q_start[j] = data->qpos[layout.qpos_adr[j]];
  const PlannedMotion plan = planner->PlanTransfer(request);
  for (const PlannedMotionSegment& s : plan.segments) out.planning.push_back(ReportOf(s));
  out.plan_solve_time_s = plan.solve_time_s();
  if (!plan.success) return fail(kPlanFailed, "planning failed: " + plan.message);

  sim::JointTrajectory trajectory;
  const int last = options.truncate_after.empty() ? static_cast<int>(plan.segments.size()) - 1
                                                  : plan.Find(options.truncate_after);
  if (last < 0) return fail(kBadInput, "truncate_after: the plan has no segment \"" + options.truncate_after + "\"");
  for (int k = 0; k <= last; ++k) trajectory.Append(plan.segments[k].name, plan.segments[k].trajectory);
  out.motion_time_s = trajectory.duration_s();
  out.segments = trajectory.segments();
  // The controller compensates the latency the robot is told.
  TransferTrialOptions told = options;
  told.tracker = CellController(options.tracker, out.belief);
  TrackAndJudgeOnTray(model.get(), data.get(), layout, trajectory, tray, wall, told, &out);
  return out;
}

}  // namespace spatula::trials
