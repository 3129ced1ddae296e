#include "trials/planner_factory.h"

#include <atomic>
#include <memory>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/test_models.h"
#include "trials/flip_trial.h"
#include "trials/trial_record.h"
#include "trials/service.h"
#include "trials/service_task_plan.h"
#include "trials/transfer_trial.h"
#include "trials/translate_trial.h"

namespace spatula::trials {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;

// A planner that plans nothing: every plan fails with kRefusal, and each
// call is counted, so that a trial run with it shows the factory's planner
// is the one it called.
constexpr const char* kRefusal = "the refusing planner plans nothing";

struct Calls {
  std::atomic<int> made{0}, flips{0}, translates{0}, transfers{0};
};

class RefusingPlanner : public TrialPlanner {
 public:
  RefusingPlanner(Calls* calls, const JointVec<double>& q_home) : calls_(calls), q_home_(q_home) {}
  std::string name() const override { return "refusing"; }
  bool ValidateBurgerLocation(const Eigen::Vector3d&, std::string*) const override { return true; }
  PlannedMotion PlanPickupAndFlip(const FlipRequest&) override {
    ++calls_->flips;
    return Refused();
  }
  PlannedMotionSegment PlanTurnBack(const FlipRequest&, const NodeTrajectory&) override { return {}; }
  PlannedMotionSegment PlanTranslate(const TranslateRequest& request) override {
    ++calls_->translates;
    PlannedMotionSegment s;
    s.name = request.name;
    s.message = kRefusal;
    return s;
  }
  PlannedMotion PlanTransfer(const TransferRequest&) override {
    ++calls_->transfers;
    return Refused();
  }
  bool FlatBladeAt(const Eigen::Vector3d&, JointVec<double>* q, std::string*) const override {
    *q = q_home_;
    return true;
  }

 private:
  static PlannedMotion Refused() {
    PlannedMotion m;
    m.message = kRefusal;
    return m;
  }
  Calls* calls_;
  JointVec<double> q_home_;
};

// Registers the refusing planner under `kind`, counting into `calls`.
void RegisterRefusing(const std::string& kind, Calls* calls) {
  RegisterTrialPlanner(kind, [calls](const PlannerChoice&, const BelievedWorld& world, std::string*) {
    ++calls->made;
    return std::make_unique<RefusingPlanner>(calls, world.planner_world.q_home);
  });
}

TEST(PlannerFactoryTest, TheCollocationPlannerIsAlwaysRegistered) {
  EXPECT_THAT(RegisteredTrialPlanners(), Contains("collocation"));
}

TEST(PlannerFactoryTest, TheTaskSpacePlannerIsAlwaysRegistered) {
  EXPECT_THAT(RegisteredTrialPlanners(), Contains("task_space"));
}

// The README's example: a planner of one's own. It plans every
// sub-behaviour as a hold of the start posture for half a second.
class HoldingPlanner : public TrialPlanner {
 public:
  std::string name() const override { return "holding"; }
  bool ValidateBurgerLocation(const Eigen::Vector3d&, std::string*) const override { return true; }
  PlannedMotion PlanPickupAndFlip(const FlipRequest& request) override {
    PlannedMotion m;
    for (const char* s : {kGoTo, kScoop, kPickup, kFlip, kTurnBack}) m.segments.push_back(Hold(s, request.q_start));
    m.success = true;
    return m;
  }
  PlannedMotionSegment PlanTurnBack(const FlipRequest& request, const NodeTrajectory&) override {
    return Hold(kTurnBack, request.q_start);
  }
  PlannedMotionSegment PlanTranslate(const TranslateRequest& request) override {
    return Hold(request.name.c_str(), request.q_start);
  }
  bool FlatBladeAt(const Eigen::Vector3d&, JointVec<double>*, std::string* error) const override {
    *error = "the holding planner does not move";
    return false;
  }

 private:
  static PlannedMotionSegment Hold(const char* name, const JointVec<double>& q) {
    PlannedMotionSegment s;
    s.name = name;
    s.success = true;
    s.trajectory = test::Hold(q, 0.5);
    return s;
  }
};

TEST(PlannerFactoryTest, APlannerOfOnesOwnIsPickedByItsName) {
  RegisterTrialPlanner("holding", [](const PlannerChoice&, const BelievedWorld&, std::string*) {
    return std::make_unique<HoldingPlanner>();
  });
  EXPECT_THAT(RegisteredTrialPlanners(), Contains("holding"));
  std::string error;
  const sim::ModelPtr model = sim::LoadModelFromFile(test::KitchenModelPath(), &error);
  ASSERT_TRUE(model) << error;
  const std::optional<BelievedWorld> world =
      MakeBelievedWorld(model.get(), "kitchen.xml", Belief{}, 0.072, sim::TrackerOptions{}, &error);
  ASSERT_TRUE(world) << error;
  for (const char* kind : {"holding", "task_space", "collocation"}) {
    PlannerChoice choice;
    choice.kind = kind;
    const std::unique_ptr<TrialPlanner> made = MakeTrialPlanner(choice, *world, &error);
    ASSERT_NE(made, nullptr) << error;
    EXPECT_EQ(made->name(), kind);
  }
  PlannerChoice choice;
  choice.kind = "holding";
  FlipRequest request;
  request.q_start = world->planner_world.q_home;
  const PlannedMotion m = MakeTrialPlanner(choice, *world, &error)->PlanPickupAndFlip(request);
  ASSERT_TRUE(m.success);
  EXPECT_EQ(m.segments.size(), 5u);
  EXPECT_EQ(m.segments[0].trajectory.q.row(0).transpose(), request.q_start);
}

TEST(PlannerFactoryTest, AnUnknownKindIsAnErrorNamingTheRegisteredOnes) {
  std::string error;
  const sim::ModelPtr model = sim::LoadModelFromFile(test::KitchenModelPath(), &error);
  ASSERT_TRUE(model) << error;
  const std::optional<BelievedWorld> world =
      MakeBelievedWorld(model.get(), "kitchen.xml", Belief{}, 0.072, sim::TrackerOptions{}, &error);
  ASSERT_TRUE(world) << error;
  PlannerChoice choice;
  choice.kind = "no_such_planner";
  EXPECT_EQ(MakeTrialPlanner(choice, *world, &error), nullptr);
  EXPECT_THAT(error, HasSubstr("planner kind \"no_such_planner\" is not registered"));
  EXPECT_THAT(error, HasSubstr("collocation"));
  choice.kind = "collocation";
  const std::unique_ptr<TrialPlanner> made = MakeTrialPlanner(choice, *world, &error);
  ASSERT_NE(made, nullptr) << error;
  EXPECT_EQ(made->name(), "collocation");
}

TEST(PlannerFactoryTest, TheFlipTrialPlansWithTheFactorysPlanner) {
  Calls calls;
  RegisterRefusing("refusing_flip", &calls);
  FlipTrialOptions options;
  options.planner_kind = "refusing_flip";
  const FlipTrialResult r = RunFlipTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kPlanFailed);
  EXPECT_THAT(r.message, HasSubstr(kRefusal));
  EXPECT_EQ(r.planner, "refusing_flip");  // the record names the planner
  EXPECT_EQ(TrialResultToJson(r)["planner"], "refusing_flip");
  EXPECT_EQ(calls.made, 1);
  EXPECT_EQ(calls.flips, 1);
}

TEST(PlannerFactoryTest, TheTranslateTrialPlansWithTheFactorysPlanner) {
  Calls calls;
  RegisterRefusing("refusing_translate", &calls);
  TranslateTrialOptions options;
  options.waypoints = {Eigen::Vector3d(0.65, -0.30, 0.122), Eigen::Vector3d(0.80, -0.10, 0.122)};
  options.planner_kind = "refusing_translate";
  const TranslateTrialResult r = RunTranslateTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kPlanFailed);
  EXPECT_THAT(r.message, HasSubstr("planning leg 1 failed: " + std::string(kRefusal)));
  EXPECT_EQ(calls.made, 1);
  EXPECT_EQ(calls.translates, 1);
}

TEST(PlannerFactoryTest, TheTransferTrialPlansWithTheFactorysPlanner) {
  Calls calls;
  RegisterRefusing("refusing_transfer", &calls);
  TransferTrialOptions options;
  options.planner_kind = "refusing_transfer";
  const TransferTrialResult r = RunTransferTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kPlanFailed);
  EXPECT_THAT(r.message, HasSubstr(kRefusal));
  EXPECT_EQ(calls.made, 1);
  EXPECT_EQ(calls.transfers, 1);
}

// A shift of one patty: its flip is planned at two tries (the second after
// the first failed), each at every approach a task may plan (a refused
// plan tries the next), then the patty is left to the cook.
TEST(PlannerFactoryTest, AServiceShiftPlansWithTheFactorysPlanner) {
  Calls calls;
  RegisterRefusing("refusing_service", &calls);
  ServiceOptions options;
  options.cook_side1_s = 6;
  options.cook_side2_s = 6;
  options.overrun_s = 5;
  ServiceBurger b;
  b.location_W = Eigen::Vector3d(0.70, -0.15, 0.072);
  options.burgers = {b};
  options.planner_kind = "refusing_service";
  const ServiceShiftResult r = RunServiceShift(test::KitchenModelPath(), options);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(calls.made, 1);
  EXPECT_EQ(calls.flips, 2 * ServicePlanning{}.max_approach_tries);
  ASSERT_EQ(r.tasks.size(), 2u);
  EXPECT_FALSE(r.tasks[0].planned);
  EXPECT_THAT(r.tasks[0].message, HasSubstr(kRefusal));
  EXPECT_FALSE(r.burgers[0].flipped);
}

}  // namespace
}  // namespace spatula::trials
