// A trial's world: what ApplyWorldPerturbation changes, checked against what
// MuJoCo then computes from the model.
#include "sim/perturbation.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "test/test_models.h"

namespace spatula::sim {
namespace {

using ::testing::HasSubstr;

class PerturbationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    model_ = LoadModelFromFile(test::KitchenModelPath(), &error);
    ASSERT_NE(model_, nullptr) << error;
    ASSERT_TRUE(ResolveKitchenLayout(model_.get(), "kitchen.xml", &layout_, &error)) << error;
  }
  ModelPtr model_;
  KitchenLayout layout_;
};

TEST_F(PerturbationTest, MovesTheGrillAndSetsTheFrictions) {
  WorldPerturbation p;
  p.grill_height_offset_m = 0.0007;
  p.blade_friction = 0.37;
  p.grill_friction = 0.72;
  std::string error;
  const double h0 = layout_.grill_height_m;
  ASSERT_TRUE(ApplyWorldPerturbation(model_.get(), layout_, p, &error)) << error;
  KitchenLayout moved;
  ASSERT_TRUE(ResolveKitchenLayout(model_.get(), "kitchen.xml", &moved, &error)) << error;
  EXPECT_NEAR(moved.grill_height_m, h0 + 0.0007, 1e-12);
  EXPECT_DOUBLE_EQ(model_->geom_friction[3 * layout_.blade_geom_id], 0.37);
  EXPECT_DOUBLE_EQ(model_->geom_friction[3 * layout_.grill_geom_id], 0.72);
  // A burger put on the moved grill rests there: MuJoCo sees the new top.
  DataPtr data = MakeData(model_.get());
  mj_resetDataKeyframe(model_.get(), data.get(), layout_.home_key_id);
  mjtNum* q = data->qpos + model_->jnt_qposadr[layout_.burger_joint_id];
  q[0] = 0.75, q[1] = 0.0, q[2] = h0 + 0.0007 + 0.0075 + 0.002;
  for (int i = 0; i < 500; ++i) mj_step(model_.get(), data.get());
  EXPECT_NEAR(q[2], h0 + 0.0007 + 0.0075, 3e-4);
}

TEST_F(PerturbationTest, RescalesTheBurgerAsAUniformDisc) {
  WorldPerturbation p;
  p.burger_mass_kg = 0.13;
  p.burger_diameter_m = 0.104;
  std::string error;
  ASSERT_TRUE(ApplyWorldPerturbation(model_.get(), layout_, p, &error)) << error;
  const BurgerSpec b = BurgerFromModel(model_.get());
  EXPECT_DOUBLE_EQ(b.diameter_m, 0.104);  // the judges see the true burger
  EXPECT_DOUBLE_EQ(b.mass_kg, 0.13);
  const int body = layout_.burger_body_id;
  EXPECT_DOUBLE_EQ(model_->body_mass[body], 0.13);
  const double r = 0.052, h = b.thickness_m;
  EXPECT_NEAR(model_->body_inertia[3 * body + 2], 0.5 * 0.13 * r * r, 1e-12);
  EXPECT_NEAR(model_->body_inertia[3 * body + 0], 0.13 * (3 * r * r + h * h) / 12, 1e-12);
  // The outermost collision point of the patty is at the new radius.
  DataPtr data = MakeData(model_.get());
  mj_forward(model_.get(), data.get());
  double reach = 0;
  for (int g = 0; g < model_->ngeom; ++g) {
    if (model_->geom_bodyid[g] != body || model_->geom_contype[g] == 0) continue;
    const double radial = model_->geom_type[g] == mjGEOM_CAPSULE
                              ? std::hypot(model_->geom_pos[3 * g], model_->geom_pos[3 * g + 1]) + model_->geom_size[3 * g]
                              : model_->geom_size[3 * g];
    reach = std::max(reach, radial);
  }
  EXPECT_NEAR(reach, r, 1e-4);  // the MJCF rounds the rim positions to 0.1 mm
  // Gravity on the new mass: the burger's weight as MuJoCo's bias force.
  mj_forward(model_.get(), data.get());
  const int dof = model_->jnt_dofadr[layout_.burger_joint_id];
  EXPECT_NEAR(data->qfrc_bias[dof + 2], 0.13 * 9.81, 1e-6);
}

// A thicker, narrower patty: every collision geom spans the new thickness
// and radius, the marks sit just inside its faces, and it rests on the grill
// with its centre half the new thickness above it.
TEST_F(PerturbationTest, DrawsTheBurgerThicknessWithItsDiameter) {
  WorldPerturbation p;
  p.burger_thickness_m = 0.018;
  p.burger_diameter_m = 0.096;
  std::string error;
  ASSERT_TRUE(ApplyWorldPerturbation(model_.get(), layout_, p, &error)) << error;
  const BurgerSpec b = BurgerFromModel(model_.get());
  EXPECT_DOUBLE_EQ(b.thickness_m, 0.018);
  EXPECT_DOUBLE_EQ(b.diameter_m, 0.096);
  const int body = layout_.burger_body_id;
  constexpr double kRoundingM = 1e-4;  // the MJCF rounds the rim positions to 0.1 mm
  for (int g = 0; g < model_->ngeom; ++g) {
    if (model_->geom_bodyid[g] != body) continue;
    const mjtNum* size = model_->geom_size + 3 * g;
    const mjtNum* pos = model_->geom_pos + 3 * g;
    if (model_->geom_contype[g] == 0) {
      EXPECT_NEAR(std::abs(pos[2]), 0.009 - 0.0002, 1e-9);  // a mark, 0.2 mm inside a face
    } else if (model_->geom_type[g] == mjGEOM_CAPSULE) {
      EXPECT_NEAR(size[0], 0.009, 1e-12);
      EXPECT_NEAR(std::hypot(pos[0], pos[1]) + size[0], 0.048, kRoundingM);
    } else {
      EXPECT_NEAR(size[1], 0.009, 1e-12);  // the core's half-height
      EXPECT_NEAR(size[0], 0.048 - 0.009, kRoundingM);
    }
  }
  // Dropped flat 1 mm above the grill, it comes to rest at half its thickness.
  DataPtr data = MakeData(model_.get());
  mj_resetDataKeyframe(model_.get(), data.get(), layout_.home_key_id);
  mjtNum* q = data->qpos + model_->jnt_qposadr[layout_.burger_joint_id];
  q[0] = 0.8, q[1] = -0.2, q[2] = layout_.grill_height_m + 0.009 + 0.001;
  q[3] = 1, q[4] = q[5] = q[6] = 0;
  for (int i = 0; i < 500; ++i) mj_step(model_.get(), data.get());
  constexpr double kContactSinkM = 0.0005;  // soft contact: a fraction of a millimetre
  EXPECT_NEAR(q[2], layout_.grill_height_m + 0.009, kContactSinkM);
}

TEST_F(PerturbationTest, ChangesTheArmsLinksAndJointFriction) {
  WorldPerturbation p;
  p.link_mass_scale = {1.1, 0.9, 1.05, 1, 1, 0.95};
  p.link_com_offset_m[1] = Eigen::Vector3d(0.005, 0, -0.003);
  p.joint_viscous_nm_s_per_rad[0] = 2.0;
  p.joint_coulomb_nm[2] = 1.5;
  const int link1 = model_->jnt_bodyid[layout_.joint_id[0]], link2 = model_->jnt_bodyid[layout_.joint_id[1]];
  const double mass1 = model_->body_mass[link1], inertia1 = model_->body_inertia[3 * link1];
  const double ipos2_x = model_->body_ipos[3 * link2], ipos2_z = model_->body_ipos[3 * link2 + 2];
  std::string error;
  ASSERT_TRUE(ApplyWorldPerturbation(model_.get(), layout_, p, &error)) << error;
  EXPECT_DOUBLE_EQ(model_->body_mass[link1], 1.1 * mass1);
  EXPECT_DOUBLE_EQ(model_->body_inertia[3 * link1], 1.1 * inertia1);
  EXPECT_DOUBLE_EQ(model_->body_ipos[3 * link2], ipos2_x + 0.005);
  EXPECT_DOUBLE_EQ(model_->body_ipos[3 * link2 + 2], ipos2_z - 0.003);
  EXPECT_DOUBLE_EQ(model_->dof_damping[layout_.dof_adr[0]], 2.0);
  EXPECT_DOUBLE_EQ(model_->dof_frictionloss[layout_.dof_adr[2]], 1.5);
  // The heavier arm weighs more on its shoulder: gravity torques change.
  ModelPtr nominal = LoadModelFromFile(test::KitchenModelPath(), &error);
  DataPtr a = MakeData(nominal.get()), b = MakeData(model_.get());
  mj_resetDataKeyframe(nominal.get(), a.get(), layout_.home_key_id);
  mj_resetDataKeyframe(model_.get(), b.get(), layout_.home_key_id);
  mj_forward(nominal.get(), a.get());
  mj_forward(model_.get(), b.get());
  EXPECT_GT(std::abs(b->qfrc_bias[layout_.dof_adr[1]] - a->qfrc_bias[layout_.dof_adr[1]]), 0.05);
}

TEST_F(PerturbationTest, MovesAndTurnsTheOverheadCamera) {
  WorldPerturbation p;
  p.camera_offset_m = Eigen::Vector3d(0.002, -0.001, 0.001);
  p.camera_rotation_rad = Eigen::Vector3d(0, 0, 0.0035);  // 0.2 degrees about the optical axis
  const int c = layout_.overhead_camera_id;
  const Eigen::Vector3d pos0(model_->cam_pos[3 * c], model_->cam_pos[3 * c + 1], model_->cam_pos[3 * c + 2]);
  const Eigen::Quaterniond q0(model_->cam_quat[4 * c], model_->cam_quat[4 * c + 1], model_->cam_quat[4 * c + 2],
                              model_->cam_quat[4 * c + 3]);
  std::string error;
  ASSERT_TRUE(ApplyWorldPerturbation(model_.get(), layout_, p, &error)) << error;
  const Eigen::Vector3d pos1(model_->cam_pos[3 * c], model_->cam_pos[3 * c + 1], model_->cam_pos[3 * c + 2]);
  const Eigen::Quaterniond q1(model_->cam_quat[4 * c], model_->cam_quat[4 * c + 1], model_->cam_quat[4 * c + 2],
                              model_->cam_quat[4 * c + 3]);
  EXPECT_LT((pos1 - pos0 - p.camera_offset_m).norm(), 1e-12);
  EXPECT_NEAR(q0.angularDistance(q1), 0.0035, 1e-9);
  // About the camera's own z (its optical axis, negated): that axis stays put.
  EXPECT_LT(((q0 * Eigen::Vector3d::UnitZ()) - (q1 * Eigen::Vector3d::UnitZ())).norm(), 1e-9);
}

TEST_F(PerturbationTest, RejectsOutOfRangeValuesByName) {
  WorldPerturbation p;
  p.burger_mass_kg = -1;
  std::string error;
  EXPECT_FALSE(ApplyWorldPerturbation(model_.get(), layout_, p, &error));
  EXPECT_THAT(error, HasSubstr("burger_mass_kg = -1 kg is out of range [0.02, 0.5] kg"));
  p = {};
  p.grill_height_offset_m = std::nan("");
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("grill_height_offset_m = nan is not a finite number; allowed: [-0.01, 0.01] m"));
  p = {};
  p.link_mass_scale[3] = 3;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("link/joint 4: link_mass_scale = 3 is out of range [0.5, 1.5]"));
  p = {};
  p.burger_thickness_m = 0.1;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("burger_thickness_m = 0.1 m is out of range [0.005, 0.03] m"));
}

}  // namespace
}  // namespace spatula::sim
