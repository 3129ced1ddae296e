#include "trials/translate_trial.h"

#include <cmath>
#include <sstream>

#include "sim/model_loader.h"
#include <limits>
#include <memory>
#include <optional>

#include "trials/believed_world.h"
#include "trials/planner_factory.h"

namespace spatula::trials {

bool TranslateTrialOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  std::string sub;
  if (waypoints.size() < 2) {
    msg << "a translate needs at least 2 waypoints, got " << waypoints.size();
  } else if (!burger_offset_S.allFinite()) {
    msg << "burger offset on the blade must be finite";
  } else if (!(friction_safety > 0 && friction_safety <= 1)) {
    msg << "friction_safety = " << friction_safety << " must be in (0, 1]";
  } else if (!(settle_s >= 0 && settle_s <= 10)) {
    msg << "settle_s = " << settle_s << " s must be in [0, 10]";
  } else if (!perturbation.IsValid(&sub)) {
    msg << "perturbation: " << sub;
  } else if (!belief.IsValid(&sub)) {
    msg << sub;
  } else if (!tracker.IsValid(&sub)) {
    msg << sub;
  }
  for (size_t k = 0; k < waypoints.size() && msg.str().empty(); ++k) {
    if (!waypoints[k].allFinite()) msg << "waypoint " << k << " must be finite";
  }
  if (error) *error = msg.str();
  return msg.str().empty();
}

double TranslateTrialResult::total_solve_time_s() const {
  double sum = 0;
  for (const PlanningReport& p : planning) sum += p.solve_time_s;
  return sum;
}

namespace {

constexpr auto kBadInput = FlipTrialResult::Status::kBadInput;
constexpr auto kPlanFailed = FlipTrialResult::Status::kPlanFailed;
// The believed grill height is unused (a translate starts on the blade): the model's.
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Plans the legs between the key points, each from the previous one's end,
// into one trajectory; every leg tried is reported in `*planning`. False with
// the failed leg named in `*error`.
bool PlanLegs(TrialPlanner* planner, const std::vector<Eigen::Vector3d>& points, const JointVec<double>& q0,
              sim::JointTrajectory* trajectory, std::vector<PlanningReport>* planning, std::string* error) {
  TranslateRequest request;
  request.q_start = q0;
  const size_t legs = points.size() - 1;
  for (size_t k = 0; k < legs; ++k) {
    request.name = "leg" + std::to_string(k + 1);
    request.p_WS_goal = points[k + 1];
    const PlannedMotionSegment leg = planner->PlanTranslate(request);
    planning->push_back(ReportOf(leg));
    if (!leg.success) {
      *error = "planning leg " + std::to_string(k + 1) + " failed: " + leg.message;
      return false;
    }
    trajectory->Append(leg.name, leg.trajectory);
    const int last = leg.trajectory.num_nodes() - 1;
    request.q_start = leg.trajectory.q.row(last).transpose();
    request.qd_start = leg.trajectory.qd.row(last).transpose();
  }
  return true;
}

// The arm at the first key point (joint angles `q0`, rad), the burger
// seated on the blade and moved by `burger_offset_S` (m, blade frame x-y).
sim::DataPtr StartOnBlade(const mjModel* model, const sim::KitchenLayout& layout, const JointVec<double>& q0,
                          const Eigen::Vector2d& burger_offset_S) {
  sim::DataPtr data = sim::MakeData(model);
  mj_resetDataKeyframe(model, data.get(), layout.home_key_id);
  for (int j = 0; j < sim::kNumArmJoints; ++j) data->qpos[layout.qpos_adr[j]] = q0[j];
  mj_forward(model, data.get());
  sim::SeatBurgerOnBlade(model, data.get(), layout, sim::BurgerFromModel(model).thickness_m);
  {
    Eigen::Vector3d p_WS;
    Eigen::Matrix3d R_WS;
    sim::ReadSitePose(data.get(), layout, &p_WS, &R_WS);
    const Eigen::Vector3d shift = R_WS * Eigen::Vector3d(burger_offset_S.x(), burger_offset_S.y(), 0);
    mjtNum* q = data->qpos + model->jnt_qposadr[layout.burger_joint_id];
    for (int i = 0; i < 3; ++i) q[i] += shift[i];
    mj_forward(model, data.get());
  }
  return data;
}

// Tracks `trajectory` (the legs between `points`) from `data`'s state and
// fills in `out`'s legs, tracking and contacts.
TranslateTrialResult TrackAndJudgeLegs(const sim::ModelPtr& model, const sim::DataPtr& data,
                                       const sim::KitchenLayout& layout, const sim::JointTrajectory& trajectory,
                                       const std::vector<Eigen::Vector3d>& points,
                                       const TranslateTrialOptions& options, TranslateTrialResult out) {
  const size_t legs = points.size() - 1;
  // Track the legs; judge each at its end (the last after settling), and
  // book every bad contact (an arm link or the handle touching the world or
  // the burger) in the leg it happens in (the settling is the last leg's),
  // which fails that leg.
  sim::Tracker tracker(model.get(), data.get(), layout, &trajectory, options.tracker);
  const sim::ContactClassifier classifier(model.get(), layout);
  sim::BadContactLog bad;
  std::vector<std::string> first_bad(legs);
  auto observe = [&](const mjData* d) {
    const double t = tracker.time_s();
    std::vector<sim::BadContact> now = classifier.Classify(d, t).bad;
    if (now.empty()) return;
    const int k = trajectory.SegmentAt(t);
    now[0].segment = trajectory.segments()[k].name;
    bad.Add(now, now[0].segment);
    if (first_bad[k].empty()) first_bad[k] = sim::DescribeBadContact(now[0]);
  };
  auto p_SB_now = [&](Eigen::Vector3d* p_WB, Eigen::Vector3d* p_WS, Eigen::Matrix3d* R_WS) {
    mj_forward(model.get(), data.get());
    sim::ReadSitePose(data.get(), layout, p_WS, R_WS);
    sim::ReadBurgerPose(data.get(), layout, p_WB, nullptr);
    return sim::BurgerInBlade(*p_WB, *p_WS, *R_WS);
  };
  Eigen::Vector3d p_WB, p_WS;
  Eigen::Matrix3d R_WS;
  Eigen::Vector3d p_SB_start = p_SB_now(&p_WB, &p_WS, &R_WS);
  for (size_t k = 0; k < legs; ++k) {
    const double end_s = trajectory.segments()[k].end_s() + (k + 1 == legs ? options.settle_s : 0.0);
    tracker.RunUntil(end_s, observe);
    const Eigen::Vector3d p_SB_end = p_SB_now(&p_WB, &p_WS, &R_WS);
    // Where the burger's centre would be had it ridden the blade from where
    // it sat at the leg's start.
    const Eigen::Vector3d target = points[k + 1] + R_WS * p_SB_start;
    TranslateLeg leg;
    leg.from_W = points[k];
    leg.to_W = points[k + 1];
    leg.verdict = sim::JudgeTranslate(p_SB_start, p_SB_end, p_WB, target);
    if (!first_bad[k].empty()) sim::FailForCollision(first_bad[k], &leg.verdict);
    if (options.on_leg_end) options.on_leg_end(trajectory.segments()[k].name, model.get(), data.get());
    out.legs_passed += leg.verdict.success ? 1 : 0;
    out.legs.push_back(leg);
    p_SB_start = p_SB_end;
  }
  out.tracking = tracker.Result();
  out.segments = trajectory.segments();
  out.bad_contacts = bad.contacts();
  for (size_t k = 0; k < legs && k < out.tracking.per_segment.size(); ++k) {
    out.legs[k].max_blade_error_m = out.tracking.per_segment[k].max_site_error_m;
    out.legs[k].rms_blade_error_m = out.tracking.per_segment[k].rms_site_error_m;
  }
  out.message = out.tracking.message;
  return out;
}

}  // namespace

TranslateTrialResult RunTranslateTrial(const std::string& model_path, const TranslateTrialOptions& options) {
  TranslateTrialResult out;
  std::string error;
  auto fail = [&](FlipTrialResult::Status status, const std::string& why) {
    out.status = status;
    out.message = why;
    return out;
  };
  // The planner's world from the belief, the simulator's from the truth.
  if (!options.IsValid(&error)) return fail(kBadInput, error);
  sim::ModelPtr model;
  sim::KitchenLayout layout;
  std::optional<BelievedWorld> believed;
  if (!LoadTrialWorlds(model_path, options.perturbation, options.belief, kNaN, options.tracker, &model, &layout,
                       &believed, &error)) {
    if (believed) out.belief = believed->belief;
    return fail(kBadInput, error);
  }
  out.belief = believed->belief;
  // The cone takes a share of the blade's believed friction (friction_safety).
  PlannerChoice choice{options.planner_kind, options.planner, nullptr};
  choice.options.mu = options.friction_safety * out.belief.blade_friction;
  out.planner_mu = choice.options.mu;
  if (!choice.options.IsValid(&error)) return fail(kBadInput, error);
  const std::unique_ptr<TrialPlanner> made = MakeTrialPlanner(choice, *believed, &error);
  if (!made) return fail(kBadInput, error);
  TrialPlanner& planner = *made;

  const std::vector<Eigen::Vector3d>& points = options.waypoints;
  JointVec<double> q0;
  if (!planner.FlatBladeAt(points[0], &q0, &error)) {
    return fail(kPlanFailed, "no inverse kinematics for waypoint 0: " + error);
  }

  // Plan the legs, each from the previous one's end.
  sim::JointTrajectory trajectory;
  if (!PlanLegs(&planner, points, q0, &trajectory, &out.planning, &error)) return fail(kPlanFailed, error);

  // The arm at the first key point, the burger on the blade (offset drawn).
  sim::DataPtr data = StartOnBlade(model.get(), layout, q0, options.burger_offset_S);
  if (options.on_leg_end) options.on_leg_end("start", model.get(), data.get());

  // Track the legs and judge each, the controller compensating the latency
  // the robot is told.
  TranslateTrialOptions told = options;
  told.tracker = CellController(options.tracker, out.belief);
  return TrackAndJudgeLegs(model, data, layout, trajectory, points, told, std::move(out));
}

}  // namespace spatula::trials
