#include "sim/judges.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/contacts.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "sim/kitchen.h"
#include "sim/tracker.h"
#include "sim/track_and_judge.h"
#include "test/test_models.h"

namespace spatula::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kBurgerD = 0.10, kBladeL = 0.14, kBladeW = 0.12;
// A 100 x 100 grid on the disc (~7850 samples) resolves the area to about
// the share of cells the boundary crosses: well under 1 %.
constexpr double kGridAreaTol = 0.01;

// Area share of a disc of radius r on the near side of a line at distance c
// from its centre (c > 0: centre on the near side).
double DiscShareInsideHalfPlane(double r, double c) {
  const double segment = r * r * std::acos(c / r) - c * std::sqrt(r * r - c * c);
  return 1 - segment / (M_PI * r * r);
}

TEST(ScoopJudgeTest, BurgerCentredOnTheBladeIsWhollyOver) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  EXPECT_NEAR(BurgerOverBladeFraction(Eigen::Vector3d(0.5, 0, 0.01), I, kBurgerD, Eigen::Vector3d(0.5, 0, 0), I,
                                      kBladeL, kBladeW),
              1.0, 1e-12);
}

TEST(ScoopJudgeTest, OverlapMatchesTheCircularSegmentArea) {
  // Blade yawed by 0.7 rad and pitched by 0.3 rad, burger lying in the blade's
  // plane, its centre 2 cm inside the tip edge.
  const Eigen::Matrix3d R_WS =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY())).matrix();
  const Eigen::Vector3d p_WS(0.7, -0.1, 0.1);
  const double c = 0.02;
  const Eigen::Vector3d p_WB = p_WS + R_WS * Eigen::Vector3d(kBladeL / 2 - c, 0, 0.008);
  const double share = BurgerOverBladeFraction(p_WB, R_WS, kBurgerD, p_WS, R_WS, kBladeL, kBladeW);
  EXPECT_NEAR(share, DiscShareInsideHalfPlane(kBurgerD / 2, c), kGridAreaTol);
  // Centre exactly on the edge: exactly half, by the grid's symmetry.
  const Eigen::Vector3d on_edge = p_WS + R_WS * Eigen::Vector3d(kBladeL / 2, 0, 0.008);
  EXPECT_NEAR(BurgerOverBladeFraction(on_edge, R_WS, kBurgerD, p_WS, R_WS, kBladeL, kBladeW), 0.5, 1e-12);
}

TEST(ScoopJudgeTest, VerdictNeedsHalfTheBurgerOverTheBlade) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d p_WS(0.6, 0, 0.072);
  const ScoopVerdict short_scoop =
      JudgeScoop(p_WS + Eigen::Vector3d(0.11, 0, 0.008), I, kBurgerD, p_WS, I, kBladeL, kBladeW);
  EXPECT_FALSE(short_scoop.success);
  EXPECT_LT(short_scoop.overlap_fraction, 0.5);
  EXPECT_THAT(short_scoop.message, HasSubstr("(needs 50 %)"));
  const ScoopVerdict full = JudgeScoop(p_WS + Eigen::Vector3d(0.01, 0, 0.008), I, kBurgerD, p_WS, I, kBladeL, kBladeW);
  EXPECT_TRUE(full.success);
  EXPECT_NEAR(full.p_SB.x(), 0.01, 1e-12);
}

TEST(PickupJudgeTest, SucceedsOnlyOnTheBladeAndOffTheGrill) {
  EXPECT_TRUE(JudgePickup(true, false, 0.12, 0.072, 0.015).success);
  const PickupVerdict on_grill = JudgePickup(true, true, 0.0795, 0.072, 0.015);
  EXPECT_FALSE(on_grill.success);
  EXPECT_THAT(on_grill.message, HasSubstr("touches the grill"));
  EXPECT_NEAR(on_grill.bottom_above_grill_m, 0.0, 1e-12);
  EXPECT_FALSE(JudgePickup(false, false, 0.3, 0.072, 0.015).success);  // dropped in the air
}

TEST(TranslateJudgeTest, LimitsSlipOnTheBladeAndTheTargetError) {
  const Eigen::Vector3d start(0.01, 0, 0.008);
  EXPECT_TRUE(JudgeTranslate(start, start + Eigen::Vector3d(0.005, 0, 0), Eigen::Vector3d(0.5, 0.5, 0.2),
                             Eigen::Vector3d(0.5, 0.51, 0.2))
                  .success);
  const TranslateVerdict slipped = JudgeTranslate(start, start + Eigen::Vector3d(0.02, 0, 0),
                                                  Eigen::Vector3d(0.5, 0.5, 0.2), Eigen::Vector3d(0.5, 0.5, 0.2));
  EXPECT_FALSE(slipped.success);
  EXPECT_NEAR(slipped.slip_m, 0.02, 1e-12);
  EXPECT_THAT(slipped.message, HasSubstr("slipped 20.0 mm"));
  EXPECT_FALSE(JudgeTranslate(start, start, Eigen::Vector3d(0.5, 0.5, 0.2), Eigen::Vector3d(0.5, 0.53, 0.2)).success);
}

TEST(FlipJudgeTest, PaperVerdictAlsoNeedsSixtyPercentContact) {
  const Eigen::Matrix3d down = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix();
  const FlipVerdict v = JudgeFlip(Eigen::Vector3d(0.75, 0, 0.08), down, Eigen::Vector2d(0.75, 0), 0.5, 0);
  EXPECT_TRUE(v.success);
  EXPECT_FALSE(v.paper_success);
  EXPECT_THAT(v.paper_message, HasSubstr("50 % of the flip (needs 60 %)"));
  EXPECT_TRUE(JudgeFlip(Eigen::Vector3d(0.75, 0, 0.08), down, Eigen::Vector2d(0.75, 0), 0.7, 0).paper_success);
}

// The kitchen with the arm held at home by its motors and the burger laid
// on the grill by hand (qpos), simulated until at rest.
class HandPlacedBurgerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    model_ = LoadModelFromFile(test::KitchenModelPath(), &error);
    ASSERT_NE(model_, nullptr) << error;
    ASSERT_TRUE(ResolveKitchenLayout(model_.get(), "kitchen.xml", &layout_, &error)) << error;
    data_ = MakeData(model_.get());
    mj_resetDataKeyframe(model_.get(), data_.get(), layout_.home_key_id);
  }

  // Lays the burger at (x, y), upside down or not, and settles it for 0.5 s.
  void PlaceAndSettle(double x, double y, bool upside_down) {
    PlaceBurgerFlat(model_.get(), data_.get(), layout_, Eigen::Vector3d(x, y, layout_.grill_height_m),
                    BurgerFromModel(model_.get()).thickness_m);
    if (upside_down) {
      mjtNum* quat = data_->qpos + model_->jnt_qposadr[layout_.burger_joint_id] + 3;
      quat[0] = 0;
      quat[1] = 1;  // half a turn about world x
      quat[2] = quat[3] = 0;
    }
    NodeTrajectory hold;
    hold.T = 0.5;
    hold.q.resize(2, 6);
    for (int j = 0; j < 6; ++j) hold.q.col(j).setConstant(data_->qpos[layout_.qpos_adr[j]]);
    hold.qd.setZero(2, 6);
    hold.qdd.setZero(2, 6);
    // Gravity torques as feed-forward, from MuJoCo at rest.
    mj_forward(model_.get(), data_.get());
    hold.u.resize(2, 6);
    for (int j = 0; j < 6; ++j) hold.u.col(j).setConstant(data_->qfrc_bias[layout_.dof_adr[j]]);
    traj_.Append("hold", hold);
    Tracker tracker(model_.get(), data_.get(), layout_, &traj_, TrackerOptions{});
    const ContactClassifier classifier(model_.get(), layout_);
    tracker.RunUntil(0.5, [&](const mjData* d) { contacts_ = classifier.Classify(d, tracker.time_s()); });
    ReadBurgerPose(data_.get(), layout_, &p_WB_, &R_WB_);
    const mjtNum* v = data_->qvel + model_->jnt_dofadr[layout_.burger_joint_id];
    speed_ = Eigen::Vector3d(v[0], v[1], v[2]).norm();
  }

  ModelPtr model_;
  DataPtr data_;
  KitchenLayout layout_;
  JointTrajectory traj_;
  ContactState contacts_;
  Eigen::Vector3d p_WB_;
  Eigen::Matrix3d R_WB_;
  double speed_ = 0;
};

// A burger at rest has settled to well under the 1 cm/s of the judge.
constexpr double kAtRestSpeedMS = 0.01;
// It sinks into the soft contact by a fraction of a millimetre and does not
// slide: its centre stays within 1 mm of where it was put.
constexpr double kRestingDriftM = 0.001;

TEST_F(HandPlacedBurgerTest, UpsideDownBurgerInTheAreaIsJudgedFlipped) {
  PlaceAndSettle(0.78, 0.02, /*upside_down=*/true);
  EXPECT_TRUE(contacts_.burger_grill);
  EXPECT_FALSE(contacts_.burger_blade);
  EXPECT_TRUE(contacts_.bad.empty());
  EXPECT_LT(speed_, kAtRestSpeedMS);
  const FlipVerdict v = JudgeFlip(p_WB_, R_WB_, Eigen::Vector2d(0.75, 0.0), 0.8, speed_);
  EXPECT_TRUE(v.success) << v.message;
  EXPECT_TRUE(v.paper_success) << v.paper_message;
  EXPECT_NEAR(v.top_face_z, -1.0, 1e-3);
  EXPECT_NEAR(v.offset_x_m, 0.03, kRestingDriftM);
  EXPECT_NEAR(v.offset_y_m, 0.02, kRestingDriftM);
  EXPECT_THAT(v.message, HasSubstr("upside down"));
}

TEST_F(HandPlacedBurgerTest, RightSideUpBurgerIsNotFlipped) {
  PlaceAndSettle(0.75, 0.0, /*upside_down=*/false);
  const FlipVerdict v = JudgeFlip(p_WB_, R_WB_, Eigen::Vector2d(0.75, 0.0), 1.0, speed_);
  EXPECT_FALSE(v.success);
  EXPECT_FALSE(v.paper_success);
  EXPECT_NEAR(v.top_face_z, 1.0, 1e-3);
  EXPECT_THAT(v.message, HasSubstr("not flipped"));
}

TEST_F(HandPlacedBurgerTest, UpsideDownBurgerOutsideTheMarginIsNotASuccess) {
  PlaceAndSettle(0.82, -0.01, /*upside_down=*/true);
  const FlipVerdict v = JudgeFlip(p_WB_, R_WB_, Eigen::Vector2d(0.75, 0.0), 1.0, speed_);
  EXPECT_FALSE(v.success);
  EXPECT_NEAR(v.offset_x_m, 0.07, kRestingDriftM);
  EXPECT_THAT(v.message, HasSubstr("outside"));
}

}  // namespace
}  // namespace spatula::sim
