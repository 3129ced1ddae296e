#include "sim/judges.h"

#include <cmath>
#include <memory>

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/contacts.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "sim/tracker.h"
#include "sim/track_and_judge.h"
#include "test/test_models.h"

namespace spatula::sim {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double kBurgerD = 0.10, kBladeL = 0.14, kBladeW = 0.12;
// A 100 x 100 grid on the disc (~7850 samples) resolves the area to about
// the share of cells the boundary crosses: well under 1 %.
constexpr double kGridAreaTol = 0.01;

// The kitchen's sizes, for the judges' pure tests.
JudgeGeometry KitchenGeometry() {
  JudgeGeometry g;
  g.burger_diameter_m = kBurgerD;
  g.burger_thickness_m = 0.015;
  g.blade_length_m = kBladeL;
  g.blade_width_m = kBladeW;
  g.blade_thickness_m = 0.001;
  g.grill_height_m = 0.072;
  return g;
}

// Centre height of a burger lying flat on the kitchen's grill, m.
constexpr double kRestZ = 0.072 + 0.0075;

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

// A flat blade at the grill and a flat burger at `p_SB` in its frame.
BurgerAndBlade FlatOnBlade(const Eigen::Vector3d& p_SB, bool touches_blade) {
  BurgerAndBlade m;
  m.p_WS = Eigen::Vector3d(0.6, 0, 0.0725);
  m.p_WB = m.p_WS + p_SB;
  m.touches_blade = touches_blade;
  return m;
}

TEST(ScoopJudgeTest, VerdictNeedsHalfTheBurgerOverTheBladeAndRestingOnIt) {
  // Lying on the blade: its centre half the blade's and half its own
  // thickness above the blade's mid-plane.
  const double on = 0.0005 + 0.0075;
  const ScoopVerdict short_scoop = JudgeScoop(FlatOnBlade({0.11, 0, on}, true), KitchenGeometry());
  EXPECT_FALSE(short_scoop.success);
  EXPECT_LT(short_scoop.overlap_fraction, 0.5);
  EXPECT_THAT(short_scoop.message, HasSubstr("(needs 50 %)"));
  const ScoopVerdict full = JudgeScoop(FlatOnBlade({0.01, 0, on}, true), KitchenGeometry());
  EXPECT_TRUE(full.success) << full.message;
  EXPECT_NEAR(full.p_SB.x(), 0.01, 1e-12);
  EXPECT_NEAR(full.gap_above_blade_m, 0.0, 1e-12);
  EXPECT_THAT(full.message, HasSubstr("resting on the blade"));
  // Wholly over the blade but 5 mm above it (say, shoved along on another
  // patty), or touching it only with a corner while lying 5 mm into it.
  const ScoopVerdict above = JudgeScoop(FlatOnBlade({0.01, 0, on + 0.005}, true), KitchenGeometry());
  EXPECT_FALSE(above.success);
  EXPECT_NEAR(above.gap_above_blade_m, 0.005, 1e-12);
  EXPECT_THAT(above.message, HasSubstr("not resting on the blade"));
  EXPECT_FALSE(JudgeScoop(FlatOnBlade({0.01, 0, on - 0.005}, true), KitchenGeometry()).success);
  // In place but not touching.
  const ScoopVerdict untouched = JudgeScoop(FlatOnBlade({0.01, 0, on}, false), KitchenGeometry());
  EXPECT_FALSE(untouched.success);
  EXPECT_THAT(untouched.message, HasSubstr("does not touch the blade"));
}

TEST(PickupJudgeTest, SucceedsOnlyOnTheBladeOffTheGrillAndSeated) {
  BurgerAndBlade lifted = FlatOnBlade({0.01, 0, 0.008}, true);
  lifted.p_WS.z() += 0.05;
  lifted.p_WB.z() += 0.05;
  const PickupVerdict ok = JudgePickup(lifted, KitchenGeometry());
  EXPECT_TRUE(ok.success) << ok.message;
  EXPECT_NEAR(ok.tilt_deg, 0.0, 1e-6);
  EXPECT_NEAR(ok.bottom_above_grill_m, 0.0725 + 0.05 + 0.008 - kRestZ, 1e-12);

  BurgerAndBlade on_grill = FlatOnBlade({0.01, 0, 0.008}, true);
  on_grill.touches_grill = true;
  const PickupVerdict still_on_grill = JudgePickup(on_grill, KitchenGeometry());
  EXPECT_FALSE(still_on_grill.success);
  EXPECT_THAT(still_on_grill.message, HasSubstr("touches the grill"));

  BurgerAndBlade dropped = lifted;
  dropped.touches_blade = false;  // in the air
  EXPECT_FALSE(JudgePickup(dropped, KitchenGeometry()).success);

  // Tilted 35 degrees from the blade normal (about the blade's x axis).
  BurgerAndBlade tilted = lifted;
  tilted.R_WB = Eigen::AngleAxisd(35 * M_PI / 180, Eigen::Vector3d::UnitX()).matrix();
  const PickupVerdict propped = JudgePickup(tilted, KitchenGeometry());
  EXPECT_FALSE(propped.success);
  EXPECT_NEAR(propped.tilt_deg, 35.0, 1e-9);
  EXPECT_THAT(propped.message, HasSubstr("not seated, needs < 30 deg"));
  // The same tilt of blade and burger together is seated.
  tilted.R_WS = tilted.R_WB;
  EXPECT_TRUE(JudgePickup(tilted, KitchenGeometry()).success);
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

// A burger upside down at rest on the grill at (x, y).
BurgerOnGrill FlippedAtRest(double x, double y) {
  BurgerOnGrill b;
  b.p_WB = Eigen::Vector3d(x, y, kRestZ);
  b.R_WB = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix();
  b.touches_grill = true;
  return b;
}

TEST(FlipJudgeTest, PaperVerdictAlsoNeedsSixtyPercentContact) {
  const BurgerOnGrill b = FlippedAtRest(0.75, 0);
  const FlipVerdict v = JudgeFlip(b, b, Eigen::Vector2d(0.75, 0), 0.5, KitchenGeometry());
  EXPECT_TRUE(v.success) << v.message;
  EXPECT_FALSE(v.paper_success);
  EXPECT_THAT(v.paper_message, HasSubstr("50 % of the flip (needs 60 %)"));
  EXPECT_TRUE(JudgeFlip(b, b, Eigen::Vector2d(0.75, 0), 0.7, KitchenGeometry()).paper_success);
}

TEST(FlipJudgeTest, BurgerThatMovesOnWithinTheSecondIsNotStillThere) {
  const BurgerOnGrill settled = FlippedAtRest(0.75, 0);
  // Slid 5 mm after it was judged at rest (say, pushed by the arm's way back).
  const BurgerOnGrill slid = FlippedAtRest(0.755, 0);
  const FlipVerdict v = JudgeFlip(settled, slid, Eigen::Vector2d(0.75, 0), 1.0, KitchenGeometry());
  EXPECT_TRUE(v.resting);
  EXPECT_FALSE(v.still_there_1s);
  EXPECT_FALSE(v.success);
  EXPECT_FALSE(v.paper_success);
  EXPECT_NEAR(v.drift_1s_m, 0.005, 1e-12);
  EXPECT_THAT(v.message, HasSubstr("not still there"));
  // Tipped back over, or carried off the grill.
  BurgerOnGrill tipped = settled;
  tipped.R_WB.setIdentity();
  EXPECT_FALSE(JudgeFlip(settled, tipped, Eigen::Vector2d(0.75, 0), 1.0, KitchenGeometry()).still_there_1s);
  BurgerOnGrill lifted = settled;
  lifted.touches_grill = false;
  EXPECT_FALSE(JudgeFlip(settled, lifted, Eigen::Vector2d(0.75, 0), 1.0, KitchenGeometry()).still_there_1s);
  // 2 mm is within the 3 mm allowed.
  EXPECT_TRUE(JudgeFlip(settled, FlippedAtRest(0.752, 0), Eigen::Vector2d(0.75, 0), 1.0, KitchenGeometry()).success);
}

TEST(VerdictTest, ACollisionFailsTheVerdictAndSaysWhatTouchedWhat) {
  const BurgerOnGrill b = FlippedAtRest(0.75, 0);
  FlipVerdict flip = JudgeFlip(b, b, Eigen::Vector2d(0.75, 0), 0.7, KitchenGeometry());
  ASSERT_TRUE(flip.success && flip.paper_success);
  const std::string contact = DescribeBadContact({4.25, "handle_leg", "grill", "turn_back"});
  EXPECT_EQ(contact, "handle_leg touches grill at t = 4.250 s (turn_back)");
  FailForCollision(contact, &flip);
  EXPECT_FALSE(flip.success);
  EXPECT_FALSE(flip.paper_success);
  EXPECT_TRUE(flip.collision);
  EXPECT_THAT(flip.message, HasSubstr("collision: handle_leg touches grill at t = 4.250 s"));
}

// The kitchen with the arm held at home by its motors and the burger laid
// by hand (qpos, qvel), simulated for as long as a test asks.
// The kitchen's tray: centre (0.50, 0.57), 0.30 x 0.30 m, top at z = 0.06 m.
TrayTop KitchenTray() {
  TrayTop t;
  t.centre_xy_W = Eigen::Vector2d(0.50, 0.57);
  t.half_size_m = Eigen::Vector2d(0.15, 0.15);
  t.top_z_m = 0.06;
  return t;
}

// A patty lying flat and still on the kitchen's tray, centre over (x, y),
// touching it and not the blade.
BurgerOnTray RestingOnTray(double x, double y) {
  BurgerOnTray m;
  m.p_WB = Eigen::Vector3d(x, y, 0.06 + 0.0075);
  m.touches_tray = true;
  return m;
}

TEST(TransferJudgeTest, PattyRestingUprightNearTheSpotIsSetDown) {
  const Eigen::Vector2d spot(0.50, 0.57);
  const TransferVerdict v =
      JudgeTransfer(RestingOnTray(0.52, 0.56), Eigen::Vector3d::UnitZ(), KitchenTray(), spot, KitchenGeometry());
  EXPECT_TRUE(v.success) << v.message;
  EXPECT_TRUE(v.on_tray);
  EXPECT_NEAR(v.height_above_tray_m, 0.0, 1e-12);
  EXPECT_NEAR(v.spot_error_W.x(), 0.02, 1e-12);
  EXPECT_NEAR(v.spot_error_W.y(), -0.01, 1e-12);
  EXPECT_NEAR(v.spot_error_m, std::hypot(0.02, 0.01), 1e-12);
  EXPECT_THAT(v.message, StartsWith("set down"));
}

// Each condition alone fails the verdict, and the message names it with the
// measured value and the limit.
TEST(TransferJudgeTest, EachFailedConditionIsNamedWithItsValueAndLimit) {
  const Eigen::Vector2d spot(0.50, 0.57);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const JudgeGeometry g = KitchenGeometry();
  {
    SCOPED_TRACE("off the spot by 6 cm");
    const TransferVerdict v = JudgeTransfer(RestingOnTray(0.56, 0.57), up, KitchenTray(), spot, g);
    EXPECT_FALSE(v.success);
    EXPECT_TRUE(v.on_tray);
    EXPECT_THAT(v.message, HasSubstr("60.0 mm from the spot"));
    EXPECT_THAT(v.message, HasSubstr("off the spot, needs <= 50 mm"));
  }
  {
    SCOPED_TRACE("still on the blade, pressed onto the tray: at the tray's height");
    BurgerOnTray m = RestingOnTray(0.50, 0.57);
    m.touches_blade = true;
    m.p_WB.z() -= 0.001;
    const TransferVerdict v = JudgeTransfer(m, up, KitchenTray(), spot, g);
    EXPECT_FALSE(v.success);
    EXPECT_FALSE(v.on_tray);
    EXPECT_THAT(v.message, HasSubstr("still on the blade"));
  }
  {
    SCOPED_TRACE("not touching the tray: held 1 cm above it");
    BurgerOnTray m = RestingOnTray(0.50, 0.57);
    m.touches_tray = false;
    m.p_WB.z() += 0.01;
    const TransferVerdict v = JudgeTransfer(m, up, KitchenTray(), spot, g);
    EXPECT_FALSE(v.success);
    EXPECT_THAT(v.message, HasSubstr("bottom +10.0 mm from its top (needs within 3.0 mm), does not touch"));
  }
  {
    SCOPED_TRACE("beside the tray, on the counter");
    BurgerOnTray m = RestingOnTray(0.50, 0.75);
    m.p_WB.z() = 0.0075;
    m.touches_tray = false;
    const TransferVerdict v = JudgeTransfer(m, up, KitchenTray(), Eigen::Vector2d(0.50, 0.75), g);
    EXPECT_FALSE(v.success);
    EXPECT_FALSE(v.over_tray);
    EXPECT_THAT(v.message, HasSubstr("not over the tray's top face"));
  }
  {
    SCOPED_TRACE("tilted 40 degrees from how it lay on the grill");
    BurgerOnTray m = RestingOnTray(0.50, 0.57);
    m.R_WB = Eigen::AngleAxisd(40 * M_PI / 180, Eigen::Vector3d::UnitX()).matrix();
    const TransferVerdict v = JudgeTransfer(m, up, KitchenTray(), spot, g);
    EXPECT_FALSE(v.success);
    EXPECT_NEAR(v.tilt_deg, 40.0, 1e-9);
    EXPECT_THAT(v.message, HasSubstr("tilted 40.0 deg from its pose on the grill (not right side up, needs <= 30"));
  }
  {
    SCOPED_TRACE("upside down, when it lay upside down on the grill: right side up as it was");
    BurgerOnTray m = RestingOnTray(0.50, 0.57);
    m.R_WB = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix();
    const TransferVerdict v = JudgeTransfer(m, -up, KitchenTray(), spot, g);
    EXPECT_TRUE(v.success) << v.message;
    EXPECT_NEAR(v.tilt_deg, 0.0, 1e-6);
  }
  {
    SCOPED_TRACE("sliding at 5 cm/s");
    BurgerOnTray m = RestingOnTray(0.50, 0.57);
    m.speed_m_s = 0.05;
    const TransferVerdict v = JudgeTransfer(m, up, KitchenTray(), spot, g);
    EXPECT_FALSE(v.success);
    EXPECT_THAT(v.message, HasSubstr("speed 0.050 m/s (moving, needs < 0.010)"));
  }
  {
    SCOPED_TRACE("a bad contact");
    TransferVerdict v = JudgeTransfer(RestingOnTray(0.50, 0.57), up, KitchenTray(), spot, g);
    ASSERT_TRUE(v.success);
    FailForCollision("link6_flange touches tray at t = 4.200 s (withdraw)", &v);
    EXPECT_FALSE(v.success);
    EXPECT_TRUE(v.collision);
    EXPECT_THAT(v.message, HasSubstr("collision: link6_flange touches tray"));
  }
}

TEST(TransferJudgeTest, CriteriaOutOfRangeNameTheValue) {
  TransferCriteria c;
  std::string error;
  EXPECT_TRUE(c.IsValid(&error)) << error;
  c.spot_tolerance_m = -0.01;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("spot_tolerance_m = -0.01 m must be > 0"));
}

class HandPlacedBurgerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    model_ = LoadModelFromFile(test::KitchenModelPath(), &error);
    ASSERT_NE(model_, nullptr) << error;
    ASSERT_TRUE(ResolveKitchenLayout(model_.get(), "kitchen.xml", &layout_, &error)) << error;
    geometry_ = JudgeGeometryOf(layout_, BurgerFromModel(model_.get()));
    data_ = MakeData(model_.get());
    mj_resetDataKeyframe(model_.get(), data_.get(), layout_.home_key_id);
    // Home held, with the gravity torques (from MuJoCo at rest) as feed-forward.
    NodeTrajectory hold;
    hold.T = 0.1;
    hold.q.resize(2, 6);
    for (int j = 0; j < 6; ++j) hold.q.col(j).setConstant(data_->qpos[layout_.qpos_adr[j]]);
    hold.qd.setZero(2, 6);
    hold.qdd.setZero(2, 6);
    mj_forward(model_.get(), data_.get());
    hold.u.resize(2, 6);
    for (int j = 0; j < 6; ++j) hold.u.col(j).setConstant(data_->qfrc_bias[layout_.dof_adr[j]]);
    traj_.Append("hold", hold);
    tracker_ = std::make_unique<Tracker>(model_.get(), data_.get(), layout_, &traj_, TrackerOptions{});
    classifier_ = std::make_unique<ContactClassifier>(model_.get(), layout_);
  }

  mjtNum* BurgerQpos() { return data_->qpos + model_->jnt_qposadr[layout_.burger_joint_id]; }
  mjtNum* BurgerQvel() { return data_->qvel + model_->jnt_dofadr[layout_.burger_joint_id]; }

  // Lays the burger flat with its bottom centre at (x, y, z) (z: the grill
  // top unless given), upside down or not, at rest.
  void Place(double x, double y, bool upside_down, double z = std::nan("")) {
    PlaceBurgerFlat(model_.get(), data_.get(), layout_,
                    Eigen::Vector3d(x, y, std::isnan(z) ? layout_.grill_height_m : z), geometry_.burger_thickness_m);
    if (upside_down) SetBurgerOrientation(Eigen::Quaterniond(0, 1, 0, 0));  // half a turn about world x
  }

  void SetBurgerOrientation(const Eigen::Quaterniond& q_WB) {
    mjtNum* q = BurgerQpos() + 3;
    q[0] = q_WB.w();
    q[1] = q_WB.x();
    q[2] = q_WB.y();
    q[3] = q_WB.z();
  }

  // Simulates `seconds` more with the arm held, booking the contacts.
  void Simulate(double seconds) {
    tracker_->RunUntil(tracker_->time_s() + seconds, [&](const mjData* d) {
      contacts_ = classifier_->Classify(d, tracker_->time_s());
      window_.Add(contacts_, tracker_->time_s());
      bad_.Add(contacts_.bad, "hold");
    });
  }

  // The current state's kinematics and contacts, as the judges see them.
  void Refresh() {
    mj_forward(model_.get(), data_.get());
    contacts_ = classifier_->Classify(data_.get(), tracker_->time_s());
    window_.Add(contacts_, tracker_->time_s());
    bad_.Add(contacts_.bad, "hold");
  }

  BurgerOnGrill OnGrill() {
    BurgerOnGrill b;
    b.speed_m_s = Eigen::Vector3d(BurgerQvel()[0], BurgerQvel()[1], BurgerQvel()[2]).norm();
    Refresh();
    ReadBurgerPose(data_.get(), layout_, &b.p_WB, &b.R_WB);
    b.touches_grill = window_.TouchedGrill(tracker_->time_s(), JudgeOptions{}.contact_window_s);
    return b;
  }

  BurgerAndBlade OnBlade() {
    BurgerAndBlade m;
    Refresh();
    ReadBurgerPose(data_.get(), layout_, &m.p_WB, &m.R_WB);
    ReadSitePose(data_.get(), layout_, &m.p_WS, &m.R_WS);
    m.touches_blade = window_.TouchedBlade(tracker_->time_s(), JudgeOptions{}.contact_window_s);
    m.touches_grill = window_.TouchedGrill(tracker_->time_s(), JudgeOptions{}.contact_window_s);
    return m;
  }

  // The flip judge as TrackAndJudge runs it: now, and a second later.
  FlipVerdict JudgeFlipNowAndLater(const Eigen::Vector2d& target_xy_W) {
    const BurgerOnGrill settled = OnGrill();
    Simulate(FlipCriteria{}.still_there_after_s);
    const BurgerOnGrill later = OnGrill();
    return JudgeFlip(settled, later, target_xy_W, 1.0, geometry_);
  }

  ModelPtr model_;
  DataPtr data_;
  KitchenLayout layout_;
  JudgeGeometry geometry_;
  JointTrajectory traj_;
  std::unique_ptr<Tracker> tracker_;
  std::unique_ptr<ContactClassifier> classifier_;
  ContactState contacts_;
  BurgerContactWindow window_;
  BadContactLog bad_;
};

// A burger at rest has settled to well under the 1 cm/s of the judge.
constexpr double kAtRestSpeedMS = 0.01;
// It sinks into the soft contact by a fraction of a millimetre and does not
// slide: its centre stays within 1 mm of where it was put.
constexpr double kRestingDriftM = 0.001;
// How long a hand-placed burger is left to settle, s.
constexpr double kSettleS = 0.5;

TEST_F(HandPlacedBurgerTest, UpsideDownBurgerAtRestInTheAreaIsJudgedFlipped) {
  Place(0.78, 0.02, /*upside_down=*/true);
  Simulate(kSettleS);
  EXPECT_TRUE(contacts_.burger_grill);
  EXPECT_FALSE(contacts_.burger_blade);
  EXPECT_TRUE(bad_.contacts().empty());
  const FlipVerdict v = JudgeFlipNowAndLater(Eigen::Vector2d(0.75, 0.0));
  EXPECT_TRUE(v.success) << v.message;
  EXPECT_TRUE(v.paper_success) << v.paper_message;
  EXPECT_LT(v.speed_m_s, kAtRestSpeedMS);
  EXPECT_NEAR(v.top_face_z, -1.0, 1e-3);
  EXPECT_NEAR(v.offset_x_m, 0.03, kRestingDriftM);
  EXPECT_NEAR(v.offset_y_m, 0.02, kRestingDriftM);
  EXPECT_TRUE(v.touches_grill && v.resting && v.still_there_1s);
  EXPECT_NEAR(v.height_above_rest_m, 0.0, kRestingDriftM);
  EXPECT_LT(v.drift_1s_m, kRestingDriftM);
  EXPECT_THAT(v.message, HasSubstr("upside down"));
  EXPECT_THAT(v.message, HasSubstr("at rest; 1.0 s later still there"));
}

TEST_F(HandPlacedBurgerTest, RightSideUpBurgerIsNotFlipped) {
  Place(0.75, 0.0, /*upside_down=*/false);
  Simulate(kSettleS);
  const FlipVerdict v = JudgeFlipNowAndLater(Eigen::Vector2d(0.75, 0.0));
  EXPECT_FALSE(v.success);
  EXPECT_FALSE(v.paper_success);
  EXPECT_TRUE(v.resting);  // at rest on the grill, but the wrong side up
  EXPECT_NEAR(v.top_face_z, 1.0, 1e-3);
  EXPECT_THAT(v.message, HasSubstr("not flipped"));
}

TEST_F(HandPlacedBurgerTest, UpsideDownBurgerOutsideTheMarginIsNotASuccess) {
  Place(0.82, -0.01, /*upside_down=*/true);
  Simulate(kSettleS);
  const FlipVerdict v = JudgeFlipNowAndLater(Eigen::Vector2d(0.75, 0.0));
  EXPECT_FALSE(v.success);
  EXPECT_TRUE(v.resting);
  EXPECT_NEAR(v.offset_x_m, 0.07, kRestingDriftM);
  EXPECT_THAT(v.message, HasSubstr("outside"));
}

// Standing on its rim (a quarter turn about world x), the patty's centre is
// its radius above the grill: not flipped, and not lying at resting height.
TEST_F(HandPlacedBurgerTest, BurgerStandingOnItsRimIsNeitherFlippedNorResting) {
  Place(0.75, 0.0, /*upside_down=*/false, layout_.grill_height_m + 0.5 * geometry_.burger_diameter_m -
                                              0.5 * geometry_.burger_thickness_m + 0.0002);
  SetBurgerOrientation(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())));
  Simulate(0.05);
  const FlipVerdict v = JudgeFlipNowAndLater(Eigen::Vector2d(0.75, 0.0));
  EXPECT_TRUE(v.touches_grill);
  EXPECT_FALSE(v.success);
  EXPECT_FALSE(v.resting);
  EXPECT_NEAR(std::abs(v.top_face_z), 0.0, 0.1);  // on edge
  // Its centre is the radius up, less the half thickness a flat patty has.
  constexpr double kRimHeightTolM = 0.002;
  EXPECT_NEAR(v.height_above_rest_m, 0.5 * geometry_.burger_diameter_m - 0.5 * geometry_.burger_thickness_m,
              kRimHeightTolM);
  EXPECT_THAT(v.message, HasSubstr("not flipped"));
  EXPECT_THAT(v.message, HasSubstr("not at rest"));
}

TEST_F(HandPlacedBurgerTest, SlidingBurgerIsNotAtRest) {
  Place(0.75, 0.0, /*upside_down=*/true);
  Simulate(kSettleS);
  // Pushed along the grill at 1 m/s: the grill's friction (0.8) stops it
  // in about 6 cm, and 20 ms later it still slides at about 0.85 m/s.
  BurgerQvel()[0] = 1.0;
  Simulate(0.02);
  const FlipVerdict v = JudgeFlipNowAndLater(Eigen::Vector2d(0.75, 0.0));
  EXPECT_FALSE(v.success);
  EXPECT_TRUE(v.touches_grill);
  EXPECT_GT(v.speed_m_s, kAtRestSpeedMS);
  EXPECT_FALSE(v.resting);
  EXPECT_THAT(v.message, HasSubstr("not at rest"));
  // It slid on after it was judged.
  EXPECT_GT(v.drift_1s_m, FlipCriteria{}.max_drift_m);
  EXPECT_FALSE(v.still_there_1s);
}

// Upside down at rest on the tray (top z = 0.06 m), with the target there:
// in the margin and flipped, but not on the grill.
TEST_F(HandPlacedBurgerTest, UpsideDownBurgerOnTheTrayIsNotOnTheGrill) {
  constexpr double kTrayTopZ = 0.06;
  Place(0.50, 0.57, /*upside_down=*/true, kTrayTopZ);
  Simulate(kSettleS);
  EXPECT_TRUE(contacts_.burger_environment);
  const FlipVerdict v = JudgeFlipNowAndLater(Eigen::Vector2d(0.50, 0.57));
  EXPECT_FALSE(v.success);
  EXPECT_NEAR(v.top_face_z, -1.0, 1e-3);
  EXPECT_FALSE(v.touches_grill);
  EXPECT_FALSE(v.resting);
  EXPECT_NEAR(v.height_above_rest_m, kTrayTopZ - layout_.grill_height_m, kRestingDriftM);
  EXPECT_THAT(v.message, HasSubstr("off the grill"));
}

// The arm at home (blade flat, 0.2 m above the grill), the burger laid on
// the blade by hand and carried by it: scooped, and picked up.
TEST_F(HandPlacedBurgerTest, BurgerRestingOnTheHeldBladeIsScoopedAndPickedUp) {
  SeatBurgerOnBlade(model_.get(), data_.get(), layout_, geometry_.burger_thickness_m);
  Simulate(kSettleS);
  const BurgerAndBlade m = OnBlade();
  const ScoopVerdict scoop = JudgeScoop(m, geometry_);
  EXPECT_TRUE(scoop.success) << scoop.message;
  EXPECT_TRUE(scoop.touches_blade);
  EXPECT_NEAR(scoop.overlap_fraction, 1.0, kGridAreaTol);
  EXPECT_NEAR(scoop.gap_above_blade_m, 0.0, kRestingDriftM);
  const PickupVerdict pickup = JudgePickup(m, geometry_);
  EXPECT_TRUE(pickup.success) << pickup.message;
  EXPECT_LT(pickup.tilt_deg, 1.0);
  EXPECT_TRUE(bad_.contacts().empty());  // the blade may touch the burger
}

// Half over the blade but 1 cm above it (as if the blade had slid under the
// air beside a patty lifted by something else): no contact, no scoop.
TEST_F(HandPlacedBurgerTest, BurgerHoveringHalfOverTheBladeIsNotScooped) {
  Eigen::Vector3d p_WS;
  Eigen::Matrix3d R_WS;
  mj_forward(model_.get(), data_.get());
  ReadSitePose(data_.get(), layout_, &p_WS, &R_WS);
  const double gap = 0.01;
  const Eigen::Vector3d p_SB(0.5 * geometry_.blade_length_m - 0.01, 0,
                             0.5 * geometry_.blade_thickness_m + 0.5 * geometry_.burger_thickness_m + gap);
  Place(0, 0, false);
  const Eigen::Vector3d p_WB = p_WS + R_WS * p_SB;
  for (int i = 0; i < 3; ++i) BurgerQpos()[i] = p_WB[i];
  SetBurgerOrientation(Eigen::Quaterniond(R_WS));
  const ScoopVerdict v = JudgeScoop(OnBlade(), geometry_);
  EXPECT_GE(v.overlap_fraction, 0.5);
  EXPECT_FALSE(v.touches_blade);
  EXPECT_NEAR(v.gap_above_blade_m, gap, 1e-9);
  EXPECT_FALSE(v.success);
  EXPECT_THAT(v.message, HasSubstr("does not touch the blade"));
}

// On the blade, but propped at 40 degrees on one edge of its rim (rolled
// about the blade's x axis, its low rim pressed 0.2 mm into the blade).
TEST_F(HandPlacedBurgerTest, BurgerTiltedOnTheBladeIsNotPickedUp) {
  Eigen::Vector3d p_WS;
  Eigen::Matrix3d R_WS;
  mj_forward(model_.get(), data_.get());
  ReadSitePose(data_.get(), layout_, &p_WS, &R_WS);
  const double tilt = 40 * M_PI / 180;
  const Eigen::Matrix3d R_SB = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).matrix();
  // The low rim's lowest point in the blade frame, relative to the centre:
  // the rim torus (centre radius r - t/2, tube radius t/2) at its low side.
  const double r = 0.5 * geometry_.burger_diameter_m, h = 0.5 * geometry_.burger_thickness_m;
  const double low_z = -(r - h) * std::sin(tilt) - h;
  const Eigen::Vector3d p_SB(0, 0, 0.5 * geometry_.blade_thickness_m - low_z - 0.0002);
  Place(0, 0, false);
  const Eigen::Vector3d p_WB = p_WS + R_WS * p_SB;
  for (int i = 0; i < 3; ++i) BurgerQpos()[i] = p_WB[i];
  SetBurgerOrientation(Eigen::Quaterniond(R_WS * R_SB));
  const BurgerAndBlade m = OnBlade();
  EXPECT_TRUE(m.touches_blade);
  EXPECT_FALSE(m.touches_grill);
  const PickupVerdict v = JudgePickup(m, geometry_);
  EXPECT_FALSE(v.success);
  EXPECT_NEAR(v.tilt_deg, 40.0, 1e-6);
  EXPECT_THAT(v.message, HasSubstr("not seated"));
  EXPECT_TRUE(bad_.contacts().empty());
}

// The burger (in the air, as if tossed) against the spatula's handle leg
// behind the blade: a bad contact, named; the blade touching it is not.
TEST_F(HandPlacedBurgerTest, BurgerAgainstTheHandleIsABadContactNamingTheHandle) {
  mj_forward(model_.get(), data_.get());
  const int leg = mj_name2id(model_.get(), mjOBJ_GEOM, "handle_leg");
  ASSERT_GE(leg, 0);
  // The leg's midpoint, and the burger's rim against it from behind (-x of
  // the leg, the burger flat, its centre a radius away).
  const Eigen::Vector3d p_WL(data_->geom_xpos[3 * leg], data_->geom_xpos[3 * leg + 1], data_->geom_xpos[3 * leg + 2]);
  Place(p_WL.x() - 0.5 * geometry_.burger_diameter_m + 0.001, p_WL.y(), false,
        p_WL.z() - 0.5 * geometry_.burger_thickness_m);
  Refresh();
  ASSERT_TRUE(contacts_.burger_handle);
  EXPECT_FALSE(contacts_.burger_blade);
  ASSERT_FALSE(contacts_.bad.empty());
  EXPECT_EQ(contacts_.bad[0].robot_geom, "handle_leg");
  EXPECT_THAT(contacts_.bad[0].other_geom, StartsWith("burger_"));
}

// The patty laid by hand on the kitchen's tray and left to settle: the
// contact window sees it touch the tray, and the transfer judge passes it at
// the spot; upside down it is not right side up.
TEST_F(HandPlacedBurgerTest, PattyLaidOnTheTrayIsSetDownRightSideUp) {
  TrayTop tray;
  std::string error;
  ASSERT_TRUE(TrayTopFromModel(model_.get(), &tray, &error)) << error;
  EXPECT_NEAR(tray.top_z_m, 0.06, 1e-12);
  EXPECT_NEAR(tray.centre_xy_W.x(), 0.50, 1e-12);
  EXPECT_NEAR(tray.half_size_m.y(), 0.15, 1e-12);
  for (bool upside_down : {false, true}) {
    SCOPED_TRACE(upside_down ? "upside down" : "right side up");
    Place(0.48, 0.60, upside_down, tray.top_z_m);
    Simulate(kSettleS);
    BurgerOnTray m;
    m.speed_m_s = Eigen::Vector3d(BurgerQvel()[0], BurgerQvel()[1], BurgerQvel()[2]).norm();
    Refresh();
    ReadBurgerPose(data_.get(), layout_, &m.p_WB, &m.R_WB);
    m.touches_tray = window_.TouchedTray(tracker_->time_s(), JudgeOptions{}.contact_window_s);
    m.touches_blade = window_.TouchedBlade(tracker_->time_s(), JudgeOptions{}.contact_window_s);
    EXPECT_TRUE(m.touches_tray);
    EXPECT_FALSE(m.touches_blade);
    const TransferVerdict v = JudgeTransfer(m, Eigen::Vector3d::UnitZ(), tray, Eigen::Vector2d(0.50, 0.57), geometry_);
    EXPECT_EQ(v.success, !upside_down) << v.message;
    EXPECT_TRUE(v.on_tray) << v.message;
    EXPECT_NEAR(v.height_above_tray_m, 0.0, kRestingDriftM);
    if (upside_down) {
      EXPECT_THAT(v.message, HasSubstr("not right side up"));
    }
  }
  // On the grill it is not on the tray.
  Place(0.75, 0.0, false);
  Simulate(kSettleS);
  Refresh();
  BurgerOnTray m;
  ReadBurgerPose(data_.get(), layout_, &m.p_WB, &m.R_WB);
  m.touches_tray = window_.TouchedTray(tracker_->time_s(), JudgeOptions{}.contact_window_s);
  EXPECT_FALSE(m.touches_tray);
  const TransferVerdict v = JudgeTransfer(m, Eigen::Vector3d::UnitZ(), tray, Eigen::Vector2d(0.50, 0.57), geometry_);
  EXPECT_FALSE(v.success);
  EXPECT_FALSE(v.over_tray);
}

}  // namespace
}  // namespace spatula::sim
