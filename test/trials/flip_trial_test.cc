#include "trials/flip_trial.h"
#include "sim/track_and_judge.h"

#include <cmath>
#include <limits>
#include <memory>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/sequence_planner.h"
#include "sim/contacts.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "trials/collocation_planner.h"
#include "trials/planner_world.h"
#include "trials/trial_record.h"
#include "test/test_models.h"

namespace spatula::trials {
namespace {
using namespace spatula::sim;

using ::testing::HasSubstr;
using ::testing::StartsWith;

// Table I, row 2 (at the nominal grill height).
const Eigen::Vector3d kTableIBurger(0.75, 0.0, 0.072);

// The kitchen with the burger at kTableIBurger and one pickup-and-flip plan
// for it, shared by the tests (planning takes a few seconds).
class PlannedTrialTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string error;
    model_ = LoadModelFromFile(test::KitchenModelPath(), &error);
    ASSERT_NE(model_, nullptr) << error;
    ASSERT_TRUE(ResolveKitchenLayout(model_.get(), "kitchen.xml", &layout_, &error)) << error;
    planner::PlannerWorld world;
    ASSERT_TRUE(MakePlannerWorld(model_.get(), layout_, &world, &error)) << error;
    planner::SegmentStart start;
    start.q = world.q_home;
    plan_ = std::make_unique<planner::Plan>(planner::PlanPickupAndFlip(
        world, planner::PlannerOptions{}, BurgerParamsFromModel(model_.get()), kTableIBurger, start));
    ASSERT_TRUE(plan_->success) << plan_->message;
  }
  static void TearDownTestSuite() {
    model_.reset();
    plan_.reset();
  }

  void SetUp() override {
    ASSERT_NE(model_, nullptr);
    ASSERT_NE(plan_, nullptr);
    ASSERT_TRUE(plan_->success) << plan_->message;
    data_ = MakeData(model_.get());
    mj_resetDataKeyframe(model_.get(), data_.get(), layout_.home_key_id);
    PlaceBurgerFlat(model_.get(), data_.get(), layout_, kTableIBurger, BurgerParamsFromModel(model_.get()).thickness_m);
    mj_forward(model_.get(), data_.get());
  }

  // The plan's first `count` segments end to end.
  static JointTrajectory FirstSegments(int count) {
    JointTrajectory traj;
    for (int k = 0; k < count; ++k) traj.Append(plan_->segments[k].name, plan_->segments[k].result.trajectory);
    return traj;
  }

  inline static ModelPtr model_;
  inline static KitchenLayout layout_;
  inline static std::unique_ptr<planner::Plan> plan_;
  DataPtr data_;
};

// The burger left alone does not move: its centre stays within 1 mm.
constexpr double kUntouchedDriftM = 0.001;

// What the paper reports for this location (10/10 scoops, 9/10 pickups).
// Before the scoop was made to advance steadily tip-first, the torque-optimal
// scoop met the burger flat at 0.5-1.3 m/s and shoved it along the grill.
TEST_F(PlannedTrialTest, PlannedScoopAndPickupAtTableILocationPass) {
  const JudgedRun r = TrackAndJudge(model_.get(), data_.get(), layout_, FirstSegments(3), TrackerOptions{}, JudgeOptions{});
  EXPECT_TRUE(r.scoop.success) << r.scoop.message;
  EXPECT_TRUE(r.pickup.success) << r.pickup.message;
}

TEST_F(PlannedTrialTest, PlannedScoopIsJudgedAndTrackedClosely) {
  const JudgedRun r = TrackAndJudge(model_.get(), data_.get(), layout_, FirstSegments(3), TrackerOptions{}, JudgeOptions{});
  ASSERT_TRUE(r.judged_scoop && r.judged_pickup);
  EXPECT_FALSE(r.judged_flip);
  // Scooped onto the blade and lifted lying flat on it: measured within
  // 0.1 mm of the blade's top face and 0.1 degree of its normal.
  constexpr double kLyingOnTheBladeM = 0.001, kSeatedDeg = 2;
  EXPECT_TRUE(r.scoop.touches_blade) << r.scoop.message;
  EXPECT_GT(r.scoop.overlap_fraction, 0.5) << r.scoop.message;
  EXPECT_NEAR(r.scoop.gap_above_blade_m, 0.0, kLyingOnTheBladeM) << r.scoop.message;
  EXPECT_LT(r.pickup.tilt_deg, kSeatedDeg) << r.pickup.message;
  EXPECT_FALSE(r.scoop.collision || r.pickup.collision);
  // Measured 2.8 mm in go_to (free motion, from home parked out of the
  // camera's view: 0.8 mm from the earlier home over the grill) and 3.2 mm
  // over the three segments, where the blade presses on the grill and hits
  // the burger; 3.5 and 4 mm bound them.
  constexpr double kFreeMotionTolM = 0.0035, kContactTolM = 0.004;
  EXPECT_LT(r.tracking.per_segment[0].max_site_error_m, kFreeMotionTolM) << r.tracking.message;
  EXPECT_LT(r.tracking.overall.max_site_error_m, kContactTolM) << r.tracking.message;
  EXPECT_EQ(r.tracking.overall.saturated_steps, 0);
  EXPECT_TRUE(r.bad_contacts.empty());
}

TEST_F(PlannedTrialTest, ScoopStoppedShortLeavesTheBurgerOnTheGrill) {
  JointTrajectory traj = FirstSegments(3);
  const TrajectorySegment& scoop = traj.segments()[traj.FindSegment("scoop")];
  traj.HoldFrom(scoop.start_s + 0.3 * scoop.duration_s);
  const JudgedRun r = TrackAndJudge(model_.get(), data_.get(), layout_, traj, TrackerOptions{}, JudgeOptions{});
  ASSERT_TRUE(r.judged_scoop);
  EXPECT_FALSE(r.scoop.success);
  EXPECT_LT(r.scoop.overlap_fraction, 0.5) << r.scoop.message;
  EXPECT_FALSE(r.pickup.success);
  EXPECT_TRUE(r.pickup.touches_grill);
  // At 30 % the tip has just slid under the rim (the scoop advances from the
  // burger's edge): the burger is nudged but stays on the grill, in place,
  // its rim propped on the tip (measured 2.0 mm up with the 0.35 s scoop).
  constexpr double kNudgeM = 0.02;
  Eigen::Vector3d p_WB;
  ReadBurgerPose(data_.get(), layout_, &p_WB, nullptr);
  EXPECT_NEAR(p_WB.x(), kTableIBurger.x(), kNudgeM);
  EXPECT_NEAR(p_WB.y(), kTableIBurger.y(), kNudgeM);
  EXPECT_NEAR(p_WB.z(), kTableIBurger.z() + 0.0075, 0.003);  // on the grill
}

// From `q0`, a smooth 1.5 s move that lowers the wrist into the grill's
// front edge (link5 ends 0.14 m deep in the grill if nothing stopped it).
NodeTrajectory WristIntoTheGrill(const JointVec<double>& q0) {
  NodeTrajectory n;
  constexpr int kNodes = 11;
  n.T = 1.5;
  n.q.resize(kNodes, 6);
  n.qd.resize(kNodes, 6);
  n.qdd.setZero(kNodes, 6);
  n.u.setZero(kNodes, 6);
  JointVec<double> q1;
  q1 << 0, 1.1, 0.3, 0, 2.0, 0;
  for (int i = 0; i < kNodes; ++i) {
    const double s = static_cast<double>(i) / (kNodes - 1);
    const double p = 3 * s * s - 2 * s * s * s, dp = (6 * s - 6 * s * s) / n.T;
    n.q.row(i) = (q0 + p * (q1 - q0)).transpose();
    n.qd.row(i) = (dp * (q1 - q0)).transpose();
  }
  return n;
}

using test::Hold;

TEST_F(PlannedTrialTest, LinkDrivenIntoTheGrillIsReportedWithItsGeomNames) {
  JointVec<double> q0;
  for (int j = 0; j < 6; ++j) q0[j] = data_->qpos[layout_.qpos_adr[j]];
  JointTrajectory traj;
  traj.Append("go_to", WristIntoTheGrill(q0));
  const JudgedRun r = TrackAndJudge(model_.get(), data_.get(), layout_, traj, TrackerOptions{}, JudgeOptions{});
  ASSERT_FALSE(r.bad_contacts.empty());
  bool link_on_grill = false;
  for (const BadContact& c : r.bad_contacts) {
    EXPECT_THAT(c.robot_geom, StartsWith("link"));
    link_on_grill |= c.other_geom == "grill";
  }
  EXPECT_TRUE(link_on_grill) << r.bad_contacts[0].robot_geom << " touches " << r.bad_contacts[0].other_geom;
  EXPECT_EQ(r.bad_contacts[0].segment, "go_to");
}

// The same wrist motion as the "scoop": the scoop's verdict fails as a
// collision whatever the burger did, and the trial's failed stage is
// "collision", named in its record.
TEST_F(PlannedTrialTest, WristDrivenIntoTheGrillInTheScoopFailsItAsACollision) {
  JointVec<double> q0;
  for (int j = 0; j < 6; ++j) q0[j] = data_->qpos[layout_.qpos_adr[j]];
  JointTrajectory traj;
  traj.Append("go_to", Hold(q0, 0.2));
  traj.Append("scoop", WristIntoTheGrill(q0));
  FlipTrialResult r;
  static_cast<JudgedRun&>(r) =
      TrackAndJudge(model_.get(), data_.get(), layout_, traj, TrackerOptions{}, JudgeOptions{});
  ASSERT_TRUE(r.judged_scoop);
  ASSERT_FALSE(r.bad_contacts.empty());
  EXPECT_EQ(r.bad_contacts[0].segment, "scoop");
  EXPECT_TRUE(r.scoop.collision);
  EXPECT_FALSE(r.scoop.success);
  EXPECT_THAT(r.scoop.message, HasSubstr("collision: link"));
  const nlohmann::json j = TrialResultToJson(r);
  EXPECT_EQ(j["failed_stage"], "collision");
  EXPECT_THAT(j["failure"].get<std::string>(), HasSubstr("in the scoop: link"));
  EXPECT_EQ(j["scoop"]["collision"], true);
  EXPECT_EQ(j["chain"]["scoop"], false);
  EXPECT_EQ(j["bad_contacts"][0]["segment"], "scoop");
}

// The arm posed by hand with the blade flat and sunk 20 mm into the grill:
// the handle's leg (it stops 3 mm above the blade) is in the grill too, the
// flange is not. The leg's contact is bad; the blade's is not.
TEST_F(PlannedTrialTest, HandleSunkIntoTheGrillIsABadContactNamingTheHandle) {
  std::string error;
  planner::PlannerWorld world;
  ASSERT_TRUE(MakePlannerWorld(model_.get(), layout_, &world, &error)) << error;
  const CollocationPlanner planner(world, planner::PlannerOptions{}, BurgerParamsFromModel(model_.get()));
  JointVec<double> q;
  constexpr double kSunkM = 0.02;
  const Eigen::Vector3d p_WS(0.70, -0.25, layout_.grill_height_m - kSunkM);
  ASSERT_TRUE(planner.FlatBladeAt(p_WS, &q, &error)) << error;
  for (int j = 0; j < 6; ++j) data_->qpos[layout_.qpos_adr[j]] = q[j];
  mj_forward(model_.get(), data_.get());
  const ContactState c = ContactClassifier(model_.get(), layout_).Classify(data_.get(), 0);
  ASSERT_FALSE(c.bad.empty());
  bool leg_on_grill = false;
  for (const BadContact& b : c.bad) {
    EXPECT_THAT(b.robot_geom, StartsWith("handle_"));  // no link reaches the grill
    leg_on_grill |= b.robot_geom == "handle_leg" && b.other_geom == "grill";
  }
  EXPECT_TRUE(leg_on_grill) << c.bad[0].robot_geom << " touches " << c.bad[0].other_geom;
}

// The flip judged on its own: the burger laid on the blade as the flip
// starts. Asserts what the judge measures, not that the planned flip lands.
TEST_F(PlannedTrialTest, SeatedFlipReportsContactReleaseAndLanding) {
  JudgeOptions judge;
  judge.seat_burger_before_flip = true;
  const JudgedRun r = TrackAndJudge(model_.get(), data_.get(), layout_, FirstSegments(5), TrackerOptions{}, judge);
  ASSERT_TRUE(r.judged_flip && r.burger_seated);
  // Seated on the blade, it rides the first part of the flip at least.
  EXPECT_GT(r.flip.contact_fraction, 0.3) << r.flip.paper_message;
  EXPECT_GT(r.flip_events.last_blade_contact_s, 0.0);
  EXPECT_GT(r.flip_events.landing_s, r.flip_events.last_blade_contact_s);
  EXPECT_GT(r.flip_events.max_height_m, layout_.grill_height_m);
  // The offsets are those of where the burger lies now, from its start.
  Eigen::Vector3d p_WB;
  ReadBurgerPose(data_.get(), layout_, &p_WB, nullptr);
  EXPECT_NEAR(r.flip.offset_x_m, p_WB.x() - kTableIBurger.x(), kUntouchedDriftM);
  EXPECT_NEAR(r.flip.offset_y_m, p_WB.y() - kTableIBurger.y(), kUntouchedDriftM);
  EXPECT_LT(r.flip.speed_m_s, JudgeOptions{}.settled_speed_m_s + 1e-12);
  EXPECT_EQ(r.flip.paper_success, r.flip.success && r.flip.contact_fraction >= 0.6);
  EXPECT_TRUE(r.bad_contacts.empty());
}

TEST(TrialTest, FullTrialAtTableILocationReportsEveryVerdict) {
  FlipTrialOptions options;
  options.burger_p_W = kTableIBurger;
  const FlipTrialResult r = RunFlipTrial(test::KitchenModelPath(), options);
  ASSERT_EQ(r.status, FlipTrialResult::Status::kOk) << r.message;
  ASSERT_EQ(r.planning.size(), 5u);
  EXPECT_EQ(r.planning[3].name, "flip");
  EXPECT_TRUE(r.judged_scoop && r.judged_pickup && r.judged_flip);
  EXPECT_EQ(r.segments.size(), 5u);
  // The trial passes every stage, as a person watching would judge it.
  EXPECT_TRUE(r.scoop.success) << r.scoop.message;
  EXPECT_TRUE(r.pickup.success) << r.pickup.message;
  EXPECT_TRUE(r.flip.success) << r.flip.message;
  EXPECT_TRUE(r.flip.paper_success) << r.flip.paper_message;
  EXPECT_TRUE(r.flip.resting && r.flip.still_there_1s) << r.flip.message;
  EXPECT_TRUE(r.bad_contacts.empty());
  const nlohmann::json j = TrialResultToJson(r);
  EXPECT_TRUE(j["failed_stage"].is_null()) << j["failure"];
  EXPECT_EQ(j["chain"], nlohmann::json({{"scoop", true}, {"pickup", true}, {"flip", true}, {"flip_paper", true}}));
}

// The perturbed world the planner does not know: a less sticky grill, a
// greasier blade (the planner's cone uses it), a bigger, heavier patty
// (0.72 / 0.35: the paper's scoop from rest slid under it only while the
// grill gripped the patty about twice as hard as the blade did).
TEST(TrialTest, PerturbedTrialScoopsPicksUpAndFlips) {
  FlipTrialOptions options;
  options.burger_p_W = Eigen::Vector3d(0.73, -0.18, 0.072);
  options.perturbation.grill_friction = 0.72;
  options.perturbation.blade_friction = 0.35;
  // The robot is told the greasiest blade the cell expects, as a scenario's
  // default belief is the low end of its friction range; the rest it
  // believes nominal.
  options.belief.blade_friction = 0.35;
  options.perturbation.burger_mass_kg = 0.12;
  options.perturbation.burger_diameter_m = 0.102;
  const FlipTrialResult r = RunFlipTrial(test::KitchenModelPath(), options);
  ASSERT_EQ(r.status, FlipTrialResult::Status::kOk) << r.message;
  EXPECT_TRUE(r.scoop.success) << r.scoop.message;
  EXPECT_TRUE(r.pickup.success) << r.pickup.message;
  EXPECT_TRUE(r.flip.success) << r.flip.message;
  EXPECT_LT(std::abs(r.flip.offset_x_m), 0.05);
  EXPECT_LT(std::abs(r.flip.offset_y_m), 0.05);
}

// Scoops the patty at `p_b` on a grill and blade of the given frictions with
// two planner options, `slides` and `shoves`, and expects the first to slide
// under it (and pick it up) and the second to shove it further out along the
// blade, off it by the judge's measure, by at least `min_shove_m` more.
void ExpectScoopSlidesUnderWithOneAndShovesWithTheOther(const Eigen::Vector3d& p_b, double grill_friction,
                                                        double blade_friction,
                                                        const planner::PlannerOptions& slides,
                                                        const planner::PlannerOptions& shoves, double min_shove_m) {
  FlipTrialOptions options;
  options.burger_p_W = p_b;
  options.perturbation.grill_friction = grill_friction;
  options.perturbation.blade_friction = blade_friction;
  options.landing_aim.enabled = false;
  options.planner = slides;
  const FlipTrialResult under = RunFlipTrial(test::KitchenModelPath(), options);
  ASSERT_EQ(under.status, FlipTrialResult::Status::kOk) << under.message;
  EXPECT_TRUE(under.scoop.success) << under.scoop.message;
  EXPECT_TRUE(under.pickup.success) << under.pickup.message;

  options.planner = shoves;
  const FlipTrialResult shoved = RunFlipTrial(test::KitchenModelPath(), options);
  ASSERT_EQ(shoved.status, FlipTrialResult::Status::kOk) << shoved.message;
  EXPECT_FALSE(shoved.scoop.success) << shoved.scoop.message;
  EXPECT_GT(shoved.scoop.p_SB.x(), under.scoop.p_SB.x() + min_shove_m);
}

// A quick scoop (PlannerOptions::scoop_max_duration_s, 0.5 s), from the tip
// at the patty's edge as Constraint 10 has it, meets the patty faster and
// shoves it less: on a greasy blade (0.48) and a slippery grill (0.70), the
// hardest corner of Table I's draws, it slides under where the 0.8 s scoop of
// the earlier default leaves the patty mostly off the blade.
// Both without the cost's time term, so that each scoop lasts its
// scoop_max_duration_s (a time term would shorten the slow one).
TEST(TrialTest, QuickScoopSlidesUnderWhereASlowOneShoves) {
  planner::PlannerOptions quick;
  quick.time_weight = 0;
  ASSERT_LE(quick.scoop_max_duration_s, 0.5);
  ASSERT_EQ(quick.scoop_approach_m, 0.0);
  planner::PlannerOptions slow = quick;
  slow.scoop_max_duration_s = 0.8;
  ExpectScoopSlidesUnderWithOneAndShovesWithTheOther(Eigen::Vector3d(0.64, -0.33, 0.072), 0.70, 0.48, quick, slow,
                                                     0.01);
}

// The scoop's running start (PlannerOptions::scoop_approach_m) on the slow
// scoop of the earlier default (0.8 s): the paper's scoop, tip at the patty's
// edge, pushes it from rest and shoves it along a grill that grips it less
// than twice as hard as the blade (0.75 / 0.40 here); starting 2 cm short,
// the blade meets it already moving and slides under.
TEST(TrialTest, SlowScoopWithARunningStartSlidesUnderWhereOneFromRestShoves) {
  planner::PlannerOptions running;
  running.time_weight = 0;  // the scoop lasts its 0.8 s
  // The speed term of the earlier default: under today's (50) even the slow
  // scoop from rest slides under here, so there is nothing to compare.
  running.velocity_weight = 5;
  running.scoop_max_duration_s = 0.8;
  running.scoop_approach_m = 0.02;
  planner::PlannerOptions from_rest = running;
  from_rest.scoop_approach_m = 0;
  ExpectScoopSlidesUnderWithOneAndShovesWithTheOther(Eigen::Vector3d(0.73, -0.18, 0.072), 0.75, 0.40, running,
                                                     from_rest, 0.0);
}

TEST(TrialTest, BadInputIsAResultNamingTheValueAndTheBound) {
  FlipTrialOptions options;
  options.burger_p_W = Eigen::Vector3d(1.9, 0, 0.072);
  FlipTrialResult r = RunFlipTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kBadInput);
  EXPECT_THAT(r.message, HasSubstr("x = 1.9 m is outside the grill"));

  options.burger_p_W = Eigen::Vector3d(0.75, std::numeric_limits<double>::quiet_NaN(), 0.072);
  r = RunFlipTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kBadInput);
  EXPECT_THAT(r.message, HasSubstr("y = nan is not a finite number"));

  options.burger_p_W = kTableIBurger;
  options.perturbation.blade_friction = -1;
  r = RunFlipTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kBadInput);
  EXPECT_THAT(r.message, HasSubstr("blade_friction = -1 is out of range [0.05, 2]"));
}

}  // namespace
}  // namespace spatula::trials
