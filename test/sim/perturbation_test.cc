// A trial's world: what ApplyWorldPerturbation changes, checked against what
// MuJoCo then computes from the model.
#include "sim/perturbation.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "sim/kitchen.h"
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
}

}  // namespace
}  // namespace spatula::sim
