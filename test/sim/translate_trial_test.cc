// Translate in the simulator: with the friction cone the burger rides the
// blade to the target; a fast carry planned without it makes the burger slip.
#include <gtest/gtest.h>

#include "planner/sequence_planner.h"
#include "sim/judges.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "sim/planner_world.h"
#include "sim/tracker.h"
#include "sim/trajectory.h"
#include "sim/trial.h"
#include "test/test_models.h"

namespace spatula::sim {
namespace {

// Fig. 6-style key points over the grill, blade flat, 5 cm up.
const Eigen::Vector3d kFrom(0.65, -0.30, 0.122);
const Eigen::Vector3d kTo(0.80, -0.10, 0.122);
// Time after the plan ends for the burger to settle (or slide off), s.
constexpr double kSettleS = 0.5;

class TranslateTrialTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    model_ = LoadModelFromFile(test::KitchenModelPath(), &error);
    ASSERT_NE(model_, nullptr) << error;
    ASSERT_TRUE(ResolveKitchenLayout(model_.get(), test::KitchenModelPath(), &layout_, &error)) << error;
    ASSERT_TRUE(MakePlannerWorld(model_.get(), layout_, &world_, &error)) << error;
  }

  // Plans translate kFrom -> kTo, seats the burger on the blade, tracks, judges.
  TranslateVerdict Carry(const planner::PlannerOptions& options) {
    planner::SitePoseTarget from, to;
    from.p_WS = kFrom;
    to.p_WS = kTo;
    const planner::IkResult ik = planner::SolveInverseKinematics(world_.robot, from, world_.q_home);
    EXPECT_TRUE(ik.success) << ik.message;
    const planner::Plan plan =
        planner::PlanTranslate(world_, options, {ik.q, planner::JointVec<double>::Zero()}, to);
    EXPECT_TRUE(plan.success) << plan.message;
    JointTrajectory trajectory;
    trajectory.Append("translate", plan.segments[0].result.trajectory);
    duration_s_ = plan.segments[0].result.trajectory.T;

    DataPtr data = MakeData(model_.get());
    mj_resetDataKeyframe(model_.get(), data.get(), layout_.home_key_id);
    for (int j = 0; j < kNumArmJoints; ++j) data->qpos[layout_.qpos_adr[j]] = ik.q[j];
    mj_forward(model_.get(), data.get());
    const double thickness = BurgerParamsFromModel(model_.get()).thickness_m;
    SeatBurgerOnBlade(model_.get(), data.get(), layout_, thickness);

    Eigen::Vector3d p_WS, p_WB;
    Eigen::Matrix3d R_WS;
    ReadSitePose(data.get(), layout_, &p_WS, &R_WS);
    ReadBurgerPose(data.get(), layout_, &p_WB, nullptr);
    const Eigen::Vector3d p_SB_start = BurgerInBlade(p_WB, p_WS, R_WS);
    Tracker tracker(model_.get(), data.get(), layout_, &trajectory, TrackerOptions{});
    tracker.RunUntil(duration_s_ + kSettleS);
    ReadSitePose(data.get(), layout_, &p_WS, &R_WS);
    ReadBurgerPose(data.get(), layout_, &p_WB, nullptr);
    // Where the burger's centre sits when it rides the blade at the target.
    const Eigen::Vector3d target = kTo + R_WS.col(2) * p_SB_start.z();
    return JudgeTranslate(p_SB_start, BurgerInBlade(p_WB, p_WS, R_WS), p_WB, target);
  }

  ModelPtr model_;
  KitchenLayout layout_;
  planner::PlannerWorld world_;
  double duration_s_ = 0;
};

TEST_F(TranslateTrialTest, WithTheConeTheBurgerRidesToTheTarget) {
  // Planned at the blade's own friction 0.4 the carry rides the cone's
  // boundary and the burger creeps 17 mm in MuJoCo's soft contact; a cone
  // 12 % inside it (0.35) holds (measured: 0.35, 0.3, 0.2 all pass).
  planner::PlannerOptions options;
  options.mu = 0.35;
  const TranslateVerdict v = Carry(options);
  EXPECT_TRUE(v.success) << v.message;
  EXPECT_LT(v.slip_m, v.max_slip_m) << v.message;
}

TEST_F(TranslateTrialTest, AFastCarryWithoutTheConeMakesTheBurgerSlip) {
  planner::PlannerOptions options;
  options.translate_cone = false;
  options.time_weight = 1e6;  // as fast as the arm allows
  const TranslateVerdict v = Carry(options);
  EXPECT_FALSE(v.success) << v.message;
  EXPECT_GT(v.slip_m, v.max_slip_m) << v.message;
}

}  // namespace
}  // namespace spatula::sim
