#include "trials/shift_world.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/track_and_judge.h"
#include "test/test_models.h"
#include "trials/believed_world.h"

namespace spatula::trials {
namespace {

using ::testing::HasSubstr;

// A shift world of the kitchen with `options`' patties, the arm held at
// home by the believed model's gravity feed-forward.
class ShiftWorldTest : public ::testing::Test {
 protected:
  void Make(const ServiceOptions& options) {
    options_ = options;
    std::ifstream in(test::KitchenModelPath(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    std::string error;
    const sim::ModelPtr nominal = sim::LoadModelFromString(
        text.str(), &error, std::filesystem::path(test::KitchenModelPath()).parent_path().string());
    ASSERT_TRUE(nominal) << error;
    const std::optional<BelievedWorld> believed =
        MakeBelievedWorld(nominal.get(), "kitchen.xml", Belief{}, 0.072, sim::TrackerOptions{}, &error);
    ASSERT_TRUE(believed) << error;
    sim::DataPtr d = sim::MakeData(believed->model.get());
    mj_resetDataKeyframe(believed->model.get(), d.get(), believed->layout.home_key_id);
    mj_forward(believed->model.get(), d.get());
    JointVec<double> u_home;
    for (int j = 0; j < sim::kNumArmJoints; ++j) u_home[j] = d->qfrc_bias[believed->layout.dof_adr[j]];
    world_ = ShiftWorld::Make(text.str(), test::KitchenModelPath(), options_, believed->planner_world.q_home, u_home,
                              &error);
    ASSERT_TRUE(world_) << error;
  }

  static ServiceOptions Patties(const std::vector<Eigen::Vector3d>& at_W) {
    ServiceOptions o;
    for (const Eigen::Vector3d& p : at_W) {
      ServiceBurger b;
      b.location_W = p;
      o.burgers.push_back(b);
    }
    return o;
  }

  ServiceOptions options_;
  std::unique_ptr<ShiftWorld> world_;
};

// Put down at the start and left alone, a patty cooks its first side the
// whole time and is in no collision.
TEST_F(ShiftWorldTest, APattyPutDownCooksItsFirstSideWhileItRests) {
  ASSERT_NO_FATAL_FAILURE(Make(Patties({{0.70, -0.15, 0.072}})));
  EXPECT_TRUE(world_->PutDownDue());
  world_->IdleUntil(5.0);
  const ShiftPatty& p = world_->patties()[0];
  EXPECT_TRUE(p.down);
  EXPECT_DOUBLE_EQ(p.first_s[0], 0.0);
  EXPECT_NEAR(p.last_s[0], 5.0, 1e-6);
  EXPECT_TRUE(std::isnan(p.first_s[1]));
  EXPECT_EQ(world_->collisions(), 0);
}

// Two patties put down 9 cm apart (each 10 cm across) touch: a collision of
// both, booked once in the task that sees it.
TEST_F(ShiftWorldTest, TwoPattiesTouchingAreACollisionOfBoth) {
  ASSERT_NO_FATAL_FAILURE(Make(Patties({{0.70, -0.15, 0.072}, {0.79, -0.15, 0.072}})));
  world_->BeginTask(0);
  world_->Hold(0.3);
  const std::vector<ShiftCollision> booked = world_->EndTask();
  ASSERT_EQ(booked.size(), 1u);
  EXPECT_THAT(booked[0].line, HasSubstr("burger1 touches burger2"));
  EXPECT_EQ(world_->patties()[0].collisions, 1);
  EXPECT_EQ(world_->patties()[1].collisions, 1);
}

// The blade touching a patty other than the task's is a collision; touching
// the task's own patty is not.
TEST_F(ShiftWorldTest, TheBladeTouchingAnotherPattyIsACollision) {
  ASSERT_NO_FATAL_FAILURE(Make(Patties({{0.70, -0.15, 0.072}, {0.80, -0.40, 0.072}})));
  world_->PutDownDue();
  world_->IdleUntil(0.5);
  const ShiftPatty& second = world_->patties()[1];
  sim::SeatBurgerOnBlade(world_->model(), world_->data(), second.layout, second.spec.thickness_m);
  world_->BeginTask(1);
  world_->Hold(world_->now() + 0.05);
  EXPECT_TRUE(world_->EndTask().empty());  // the task's own patty
  sim::SeatBurgerOnBlade(world_->model(), world_->data(), second.layout, second.spec.thickness_m);
  world_->BeginTask(0);
  world_->Hold(world_->now() + 0.05);
  const std::vector<ShiftCollision> booked = world_->EndTask();
  ASSERT_FALSE(booked.empty());
  EXPECT_THAT(booked[0].line, HasSubstr("touches burger2"));
  EXPECT_GE(world_->patties()[1].collisions, 1);
}

}  // namespace
}  // namespace spatula::trials
