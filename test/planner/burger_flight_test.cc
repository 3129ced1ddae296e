#include "planner/burger_flight.h"

#include <cmath>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "sim/model_loader.h"

namespace spatula::planner {
namespace {

const Eigen::Vector3d kGravity(0, 0, -9.81);
constexpr double kG = 9.81;
constexpr double kPi = 3.14159265358979;
// Closed forms evaluated in doubles: round-off only.
constexpr double kExactTol = 1e-12;

SiteMotion<double> Blade(const Eigen::Vector3d& p_WS, const Eigen::Matrix3d& R_WS, const Eigen::Vector3d& v_WS,
                         const Eigen::Vector3d& w_WS) {
  SiteMotion<double> m;
  m.p_WS = p_WS;
  m.R_WS = R_WS;
  m.v_WS = v_WS;
  m.w_WS = w_WS;
  m.a_WS.setZero();
  m.alpha_WS.setZero();
  return m;
}

TEST(BurgerFlightTest, DroppedFlatFallsLikeAProjectile) {
  const double z_land = 0.08, drop = 0.3;
  const Eigen::Vector3d v(0.2, -0.1, 0.0);
  const auto f = PredictBurgerFlight(
      Blade(Eigen::Vector3d(0.7, -0.2, z_land + drop), Eigen::Matrix3d::Identity(), v, Eigen::Vector3d::Zero()),
      Eigen::Vector3d::Zero(), z_land, kGravity);
  const double t = std::sqrt(2 * drop / kG);
  EXPECT_NEAR(f.flight_s, t, kExactTol);
  EXPECT_NEAR(f.p_land_W.x(), 0.7 + v.x() * t, kExactTol);
  EXPECT_NEAR(f.p_land_W.y(), -0.2 + v.y() * t, kExactTol);
  EXPECT_DOUBLE_EQ(f.p_land_W.z(), z_land);
  EXPECT_NEAR((f.n_land_W - Eigen::Vector3d::UnitZ()).norm(), 0, kExactTol);
}

TEST(BurgerFlightTest, TossedUpLandsOnTheWayDown) {
  const double z_land = 0.08, drop = 0.2, vz = 1.0;
  const auto f = PredictBurgerFlight(Blade(Eigen::Vector3d(0.7, 0, z_land + drop), Eigen::Matrix3d::Identity(),
                                           Eigen::Vector3d(0, 0, vz), Eigen::Vector3d::Zero()),
                                     Eigen::Vector3d::Zero(), z_land, kGravity);
  EXPECT_NEAR(f.flight_s, (vz + std::sqrt(vz * vz + 2 * kG * drop)) / kG, kExactTol);
}

TEST(BurgerFlightTest, RidingAheadOfTheRollAxisTakesThatPointsVelocity) {
  // Rolling at w about the blade's x axis, a burger centred 8 mm above the
  // mid-plane moves at w x r = (0, -w r_z, 0): the sideways throw of a roll.
  const Eigen::Vector3d p_SB(0.045, 0.0, 0.008), w(5.0, 0, 0);
  const auto f = PredictBurgerFlight(
      Blade(Eigen::Vector3d(0.7, 0, 0.3), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), w), p_SB, 0.08,
      kGravity);
  EXPECT_NEAR((f.p_W - Eigen::Vector3d(0.745, 0, 0.308)).norm(), 0, kExactTol);
  EXPECT_NEAR((f.v_W - Eigen::Vector3d(0, -5.0 * 0.008, 0)).norm(), 0, kExactTol);
  EXPECT_NEAR((f.w_W - w).norm(), 0, kExactTol);
}

TEST(BurgerFlightTest, HalfATurnAboutADiameterLandsUpsideDown) {
  const double z_land = 0.08, drop = 0.25;
  const double t = std::sqrt(2 * drop / kG);
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 0).normalized();
  const auto f = PredictBurgerFlight(Blade(Eigen::Vector3d(0.7, 0, z_land + drop), Eigen::Matrix3d::Identity(),
                                           Eigen::Vector3d::Zero(), axis * (kPi / t)),
                                     Eigen::Vector3d::Zero(), z_land, kGravity);
  EXPECT_NEAR((f.n_land_W - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-9);
}

TEST(BurgerFlightTest, AtRestTheRegularisedRotationIsTheIdentity) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto f = PredictBurgerFlight(
      Blade(Eigen::Vector3d(0.7, 0, 0.3), R, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
      Eigen::Vector3d::Zero(), 0.08, kGravity);
  EXPECT_TRUE(f.n_land_W.allFinite());
  EXPECT_NEAR((f.n_land_W - R.col(2)).norm(), 0, 1e-9);
}

// The burger's disc (the kitchen's size and mass) flying free in MuJoCo,
// RK4 at 0.1 ms, tumbling about a tilted diameter: the independent check of
// the ballistic centre and of the constant angular velocity about a
// principal axis.
TEST(BurgerFlightTest, AgreesWithMuJoCosFreeFlightOfTheDisc) {
  const std::string xml = R"(
<mujoco>
  <option timestep="0.0001" integrator="RK4" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="disc">
      <freejoint/>
      <geom type="cylinder" size="0.05 0.0075" mass="0.11" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>)";
  std::string error;
  sim::ModelPtr model = sim::LoadModelFromString(xml, &error);
  ASSERT_NE(model, nullptr) << error;
  sim::DataPtr data = sim::MakeData(model.get());

  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.2, Eigen::Vector3d(0.3, -1, 0).normalized()).toRotationMatrix();
  const Eigen::Vector3d p(0.7, 0.05, 0.6), v(0.1, -0.3, 0.5);
  const Eigen::Vector3d w = R.col(0) * 6.0 + R.col(1) * 2.0;  // about a diameter
  const double z_land = 0.0795;
  const auto f = PredictBurgerFlight(Blade(p, R, v, w), Eigen::Vector3d::Zero(), z_land, kGravity);

  const Eigen::Quaterniond q(R);
  const double qpos[7] = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
  const Eigen::Vector3d w_B = R.transpose() * w;  // a free joint's angular velocity is local
  const double qvel[6] = {v.x(), v.y(), v.z(), w_B.x(), w_B.y(), w_B.z()};
  for (int i = 0; i < 7; ++i) data->qpos[i] = qpos[i];
  for (int i = 0; i < 6; ++i) data->qvel[i] = qvel[i];
  const int steps = static_cast<int>(std::lround(f.flight_s / model->opt.timestep));
  for (int k = 0; k < steps; ++k) mj_step(model.get(), data.get());

  // The step count rounds the flight time by up to 50 us: at ~3 m/s and 6.3
  // rad/s that is 0.15 mm and 0.3 mrad; RK4's own error is far below.
  constexpr double kPositionTolM = 5e-4, kNormalTol = 1e-3;
  const Eigen::Vector3d p_sim(data->qpos[0], data->qpos[1], data->qpos[2]);
  const Eigen::Quaterniond q_sim(data->qpos[3], data->qpos[4], data->qpos[5], data->qpos[6]);
  EXPECT_NEAR(p_sim.x(), f.p_land_W.x(), kPositionTolM);
  EXPECT_NEAR(p_sim.y(), f.p_land_W.y(), kPositionTolM);
  EXPECT_NEAR(p_sim.z(), z_land, kPositionTolM);
  EXPECT_LT((q_sim.toRotationMatrix().col(2) - f.n_land_W).norm(), kNormalTol);
}

}  // namespace
}  // namespace spatula::planner
