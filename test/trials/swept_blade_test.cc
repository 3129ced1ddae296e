#include "trials/swept_blade.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "sim/model_loader.h"
#include "test/test_models.h"

namespace spatula::trials {
namespace {

// The blade's bottom face is sampled on a 15 x 13 grid: a rim 5 cm in radius
// is found within about 1.5 mm of the face's true nearest point.
constexpr double kGridTolM = 0.002;

class SweptBladeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    model_ = sim::LoadModelFromFile(test::KitchenModelPath(), &error);
    ASSERT_TRUE(model_) << error;
    ASSERT_TRUE(sim::ResolveKitchenLayout(model_.get(), test::KitchenModelPath(), &layout_, &error)) << error;
    data_ = sim::MakeData(model_.get());
    mj_resetDataKeyframe(model_.get(), data_.get(), layout_.home_key_id);
    mj_kinematics(model_.get(), data_.get());
    for (int j = 0; j < sim::kNumArmJoints; ++j) q_home_(j) = data_->qpos[layout_.qpos_adr[j]];
  }

  // A motion that holds the arm at home for one segment of `nodes` nodes.
  PlannedMotion AtHome(int nodes = 3) const {
    PlannedMotionSegment s;
    s.name = "hold";
    s.trajectory.q.resize(nodes, kNumJoints);
    for (int i = 0; i < nodes; ++i) s.trajectory.q.row(i) = q_home_.transpose();
    s.trajectory.T = 1.0;
    PlannedMotion m;
    m.segments = {s};
    return m;
  }

  // The blade's bottom face at home projected on x-y: distance from `p` to it
  // (0 inside), by its four edges, an independent path.
  double DistanceToFace(const Eigen::Vector2d& p) const {
    const int site = layout_.site_id;
    const Eigen::Map<const Eigen::Vector3d> p_WS(data_->site_xpos + 3 * site);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(data_->site_xmat + 9 * site);
    const double l = 0.5 * layout_.blade_length_m, w = 0.5 * layout_.blade_width_m, t = 0.5 * layout_.blade_thickness_m;
    Eigen::Vector2d c[4];
    const double corners[4][2] = {{-l, -w}, {l, -w}, {l, w}, {-l, w}};
    for (int k = 0; k < 4; ++k) c[k] = (p_WS + R * Eigen::Vector3d(corners[k][0], corners[k][1], -t)).head<2>();
    double d = std::numeric_limits<double>::infinity();
    bool inside = true;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d a = c[k], b = c[(k + 1) % 4], ab = b - a;
      const double f = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (p - (a + f * ab)).norm());
      const Eigen::Vector2d n(-ab.y(), ab.x());
      inside = inside && n.dot(p - a) * n.dot(c[(k + 2) % 4] - a) >= 0;
    }
    return inside ? 0.0 : d;
  }

  sim::ModelPtr model_;
  sim::DataPtr data_;
  sim::KitchenLayout layout_;
  Eigen::Matrix<double, kNumJoints, 1> q_home_;
};

TEST_F(SweptBladeTest, NoOthersOrAHighBladeClearsEverything) {
  const Eigen::Vector2d near = Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * layout_.site_id).head<2>();
  EXPECT_TRUE(std::isinf(SweptBladeClearance(model_.get(), layout_, AtHome(), {}, 0.05, 10.0).clearance_m));
  // At home the blade is far above any patty: no point of it is low.
  const SweptClearance high = SweptBladeClearance(model_.get(), layout_, AtHome(), {near}, 0.05, -10.0);
  EXPECT_TRUE(std::isinf(high.clearance_m));
  EXPECT_EQ(high.nearest, -1);
}

TEST_F(SweptBladeTest, TheClearanceIsTheFacesDistanceToTheRim) {
  // Every point counted low: the clearance is the projected face's distance
  // to each patty's centre less its radius, the nearest patty named.
  const Eigen::Vector2d centre = Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * layout_.site_id).head<2>();
  constexpr double kRadiusM = 0.05;
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(0.20, 0.0), Eigen::Vector2d(0.0, -0.15), Eigen::Vector2d(0.1, 0.1)}) {
    const Eigen::Vector2d far = centre + Eigen::Vector2d(0.5, 0.5);
    const SweptClearance c =
        SweptBladeClearance(model_.get(), layout_, AtHome(), {far, centre + d}, kRadiusM, 10.0);
    EXPECT_NEAR(c.clearance_m, DistanceToFace(centre + d) - kRadiusM, kGridTolM) << d.transpose();
    EXPECT_EQ(c.nearest, 1);
    EXPECT_EQ(c.segment, "hold");
  }
  // A patty under the blade: inside, negative.
  EXPECT_LT(SweptBladeClearance(model_.get(), layout_, AtHome(), {centre}, kRadiusM, 10.0).clearance_m, -0.04);
}

TEST_F(SweptBladeTest, TheBladesBottomFaceDecidesWhatIsLow) {
  // The lowest corners of the bottom and top faces at home (the faces are
  // flat): a patty top just above the bottom face's lowest corner and below
  // the top face sees part of the blade low only if the bottom face is the
  // one sampled.
  const int site = layout_.site_id;
  const Eigen::Map<const Eigen::Vector3d> p_WS(data_->site_xpos + 3 * site);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(data_->site_xmat + 9 * site);
  const double l = 0.5 * layout_.blade_length_m, w = 0.5 * layout_.blade_width_m, t = 0.5 * layout_.blade_thickness_m;
  double bottom_lo = 1e9, top_lo = 1e9;
  for (double a : {-l, l}) {
    for (double b : {-w, w}) {
      bottom_lo = std::min(bottom_lo, (p_WS + R * Eigen::Vector3d(a, b, -t)).z());
      top_lo = std::min(top_lo, (p_WS + R * Eigen::Vector3d(a, b, t)).z());
    }
  }
  ASSERT_GT(layout_.blade_thickness_m, 0.0);
  const Eigen::Vector2d centre = p_WS.head<2>();
  // Below the whole bottom face: nothing is low.
  EXPECT_TRUE(std::isinf(
      SweptBladeClearance(model_.get(), layout_, AtHome(), {centre}, 0.05, bottom_lo - 1e-4).clearance_m));
  // Just above the bottom face's lowest corner, below the top face: low.
  const double between = std::min(bottom_lo + 1e-4, top_lo - 1e-4);
  ASSERT_LT(bottom_lo, between);
  EXPECT_LT(SweptBladeClearance(model_.get(), layout_, AtHome(), {centre}, 0.05, between).clearance_m, 0.0);
}

}  // namespace
}  // namespace spatula::trials
