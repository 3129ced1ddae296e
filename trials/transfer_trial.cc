#include "trials/transfer_trial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "planner/sequence_planner.h"
#include "sim/model_loader.h"
#include "trials/collocation_planner.h"
#include "trials/planner_world.h"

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
  sim::ModelPtr model = sim::LoadModelFromFile(model_path, &error);
  if (!model) return fail(kBadInput, error);
  sim::KitchenLayout layout;
  if (!sim::ResolveKitchenLayout(model.get(), model_path, &layout, &error)) return fail(kBadInput, error);

  // The world as the robot believes it to be (the nominal model changed by
  // the belief alone), copied before anything of the truth is applied: the
  // planner's world, its burger, the tray and the wall it plans for.
  sim::ModelPtr believed(mj_copyModel(nullptr, model.get()));
  Belief belief = options.belief;
  if (std::isnan(belief.grill_height_m)) belief.grill_height_m = options.burger_p_W.z();
  sim::KitchenLayout believed_layout;
  if (!MakeBelievedModel(believed.get(), model_path, belief, &believed_layout, &out.belief, &error)) {
    return fail(kBadInput, error);
  }
  planner::PlannerWorld world;
  if (!MakePlannerWorld(believed.get(), believed_layout, &world, &error)) return fail(kBadInput, error);
  const planner::BurgerParams burger = BurgerParamsFromModel(believed.get());
  sim::TrayTop believed_tray;
  if (!sim::TrayTopFromModel(believed.get(), &believed_tray, &error)) return fail(kBadInput, model_path + ": " + error);
  TransferRequest request;
  if (!SideWallInto(believed.get(), &request, &error)) {
    return fail(kBadInput, model_path + ": " + error);
  }

  // The truth the simulator runs, and the tray the judge looks at.
  if (!sim::ApplyWorldPerturbation(model.get(), layout, options.perturbation, &error)) return fail(kBadInput, error);
  if (!sim::ResolveKitchenLayout(model.get(), model_path, &layout, &error)) return fail(kBadInput, error);
  sim::TrayTop tray;
  if (!sim::TrayTopFromModel(model.get(), &tray, &error)) return fail(kBadInput, model_path + ": " + error);
  WallBox wall;
  {
    double y_m, top_m;
    if (!SideWallOf(model.get(), &y_m, &top_m, &error, &wall)) return fail(kBadInput, model_path + ": " + error);
  }

  if (!planner::ValidateBurgerLocation(world, options.burger_p_W, &error)) return fail(kBadInput, error);
  // The spot: all of the patty on the tray's top face.
  const Eigen::Vector2d spot_xy =
      options.tray_spot_xy_W.allFinite() ? options.tray_spot_xy_W : believed_tray.centre_xy_W;
  const Eigen::Vector2d room = believed_tray.half_size_m - Eigen::Vector2d::Constant(0.5 * burger.diameter_m);
  for (int i = 0; i < 2; ++i) {
    const double lo = believed_tray.centre_xy_W[i] - room[i], hi = believed_tray.centre_xy_W[i] + room[i];
    if (!(spot_xy[i] >= lo && spot_xy[i] <= hi)) {
      std::ostringstream msg;
      msg << "tray spot " << (i == 0 ? "x" : "y") << " = " << spot_xy[i] << " m is outside [" << lo << ", " << hi
          << "] m, where all of the patty lies on the tray's top face";
      return fail(kBadInput, msg.str());
    }
  }
  out.spot_W = Eigen::Vector3d(spot_xy.x(), spot_xy.y(), believed_tray.top_z_m);
  planner::PlannerOptions planner_options = options.planner;
  planner_options.mu = out.belief.blade_friction;
  out.planner_mu = planner_options.mu;
  if (!planner_options.IsValid(&error)) return fail(kBadInput, "planner: " + error);
  CollocationPlanner planner(world, planner_options, burger);

  // The arm at home, the patty flat at its true location, at rest.
  sim::DataPtr data = sim::MakeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), layout.home_key_id);
  const sim::BurgerSpec true_burger = sim::BurgerFromModel(model.get());
  sim::PlaceBurgerFlat(model.get(), data.get(), layout, options.burger_p_W, true_burger.thickness_m);
  mj_forward(model.get(), data.get());
  Eigen::Matrix3d R_WB_before;
  {
    Eigen::Vector3d p;
    sim::ReadBurgerPose(data.get(), layout, &p, &R_WB_before);
  }

  // Plan for the truth in x-y (no camera), the believed grill height in z.
  request.p_b_W = options.burger_p_W;
  request.p_b_W.z() = out.belief.grill_height_m;
  request.p_tray_W = out.spot_W;
  request.carry_friction_safety = options.carry_friction_safety;
  request.set_down_lead_m = options.set_down_lead_m;
  for (int j = 0; j < sim::kNumArmJoints; ++j) request.q_start[j] = data->qpos[layout.qpos_adr[j]];
  const PlannedMotion plan = planner.PlanTransfer(request);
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

  // Track and judge (sim/track_and_judge.h); each step also records where
  // the patty is as each segment ends and how it clears the side wall.
  size_t next_end = 0;
  auto after_step = [&](mjData* d, double t) {
    while (next_end < out.segments.size() && t >= out.segments[next_end].end_s() - kTimeEpsS) {
      PattyAtSegmentEnd at;
      at.segment = out.segments[next_end].name;
      Eigen::Vector3d p_WS;
      Eigen::Matrix3d R_WS;
      sim::ReadBurgerPose(d, layout, &at.p_WB, nullptr);
      sim::ReadSitePose(d, layout, &p_WS, &R_WS);
      at.p_SB = sim::BurgerInBlade(at.p_WB, p_WS, R_WS);
      out.patty_at_segment_end.push_back(at);
      if (options.on_segment_end) options.on_segment_end(at.segment, model.get(), d);
      ++next_end;
    }
    // The clearance over the side wall: of the blade's corners (flat, they
    // are its lowest points) over the wall's footprint, and of the patty's
    // bottom with its rim reaching over it. Contacts with it are booked too.
    Eigen::Vector3d p_WS, p_WB;
    Eigen::Matrix3d R_WS, R_WB;
    sim::ReadSitePose(d, layout, &p_WS, &R_WS);
    sim::ReadBurgerPose(d, layout, &p_WB, &R_WB);
    for (double sx : {-0.5, 0.5}) {
      for (double sy : {-0.5, 0.5}) {
        const Eigen::Vector3d corner_W =
            p_WS + R_WS * Eigen::Vector3d(sx * layout.blade_length_m, sy * layout.blade_width_m, 0);
        out.blade_min_over_wall_m = std::min(out.blade_min_over_wall_m, wall.HeightOver(corner_W, 0));
      }
    }
    const Eigen::Vector3d p_bottom_W = p_WB - 0.5 * true_burger.thickness_m * R_WB.col(2);
    out.patty_min_over_wall_m =
        std::min(out.patty_min_over_wall_m, wall.HeightOver(p_bottom_W, 0.5 * true_burger.diameter_m));
    for (int i = 0; i < d->ncon; ++i) {
      const int g1 = d->contact[i].geom1, g2 = d->contact[i].geom2;
      if (g1 != wall.geom_id && g2 != wall.geom_id) continue;
      const int other = g1 == wall.geom_id ? g2 : g1;
      out.blade_touched_wall |= other == layout.blade_geom_id;
      out.patty_touched_wall |= model->geom_bodyid[other] == layout.burger_body_id;
    }
    return false;
  };
  if (options.on_segment_end) options.on_segment_end("start", model.get(), data.get());
  const sim::JudgedTransfer judged = sim::TrackAndJudgeTransfer(
      model.get(), data.get(), layout, trajectory, options.tracker, R_WB_before.col(2), tray, spot_xy,
      sim::JudgeGeometryOf(layout, true_burger), options.judge, options.settle_s, options.contact_window_s,
      after_step);
  out.verdict = judged.verdict;
  out.bad_contacts = judged.bad_contacts;
  out.judged = true;
  out.p_WB_final = judged.at_end.p_WB;
  out.R_WB_final = judged.at_end.R_WB;
  out.set_down_error_W =
      judged.at_end.p_WB - 0.5 * true_burger.thickness_m * judged.at_end.R_WB.col(2) - out.spot_W;
  out.tracking = judged.tracking;
  out.status = FlipTrialResult::Status::kOk;
  out.message = out.tracking.message;
  return out;
}

}  // namespace spatula::trials
