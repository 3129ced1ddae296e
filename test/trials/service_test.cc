#include "trials/service.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/plan_library.h"
#include "test/planner/planner_fixture.h"
#include "test/test_models.h"
#include "trials/service_scheduler.h"

namespace spatula::trials {
namespace {

// Two patties 6 s apart, short cook times so that a shift takes seconds of
// wall time; the nominal world, the camera in the loop.
ServiceOptions TwoPatties() {
  ServiceOptions o;
  o.cook_side1_s = 12;
  o.cook_side2_s = 8;
  o.overrun_s = 20;
  ServiceBurger a, b;
  a.at_s = 0;
  a.location_W = Eigen::Vector3d(0.70, -0.15, 0.072);
  b.at_s = 6;
  b.location_W = Eigen::Vector3d(0.82, -0.40, 0.072);
  o.burgers = {a, b};
  return o;
}

// TwoPatties with the second put down with the first, at `second_W`: the
// first is flipped at 10 s, and the shift ends with the last due transfer.
ServiceOptions NeighbourAtOnce(const Eigen::Vector3d& second_W) {
  ServiceOptions o = TwoPatties();
  o.burgers[1].location_W = second_W;
  o.burgers[1].at_s = 0;
  o.cook_side1_s = 10;
  o.cook_side2_s = 30;
  o.overrun_s = 0;
  return o;
}

// Whether a task's collision lines name `what`.
bool ACollisionNames(const ServiceShiftResult& r, const std::string& what) {
  for (const ServiceTask& t : r.tasks) {
    for (const std::string& c : t.collisions) {
      if (c.find(what) != std::string::npos) return true;
    }
  }
  return false;
}

void Print(const ServiceShiftResult& r) {
  std::printf("%s (shift %.1f s, busy %.1f, planning %.2f, wall %.1f)\n", r.message.c_str(), r.shift_s, r.busy_s,
              r.planning_s, r.wall_s);
  for (const ServiceTask& t : r.tasks) {
    std::printf("  %s b%d due %.2f start %.2f lift %.2f end %.2f plan %.2f s: %s %s\n", ServiceTaskKindName(t.kind),
                t.burger + 1, t.due_s, t.start_s, t.lift_s, t.end_s, t.planning_s, t.success ? "ok" : "FAIL",
                t.message.c_str());
    for (const std::string& c : t.collisions) std::printf("    collision: %s\n", c.c_str());
  }
  for (size_t k = 0; k < r.burgers.size(); ++k) {
    const ServiceBurgerResult& b = r.burgers[k];
    std::printf("  b%zu side1 %.2f (%+.2f) [%.2f, %.2f] side2 %.2f (%+.2f) flipped %d transferred %d: %s / %s\n",
                k + 1, b.side1_s, b.side1_error_s, b.side1_start_s, b.side1_end_s, b.side2_s, b.side2_error_s,
                b.flipped, b.transferred, b.flip_message.c_str(), b.transfer_message.c_str());
  }
  for (const std::string& c : r.conflicts) std::printf("  conflict: %s\n", c.c_str());
}

TEST(ServiceTest, TwoPattiesAreFlippedAndSetDownOnTime) {
  const ServiceShiftResult r = RunServiceShift(test::KitchenModelPath(), TwoPatties());
  Print(r);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.burgers.size(), 2u);
  for (const ServiceBurgerResult& b : r.burgers) {
    EXPECT_TRUE(b.flipped) << b.flip_message;
    EXPECT_TRUE(b.transferred) << b.transfer_message;
    EXPECT_NEAR(b.side1_error_s, 0, 3);
    EXPECT_NEAR(b.side2_error_s, 0, 3);
  }
  EXPECT_EQ(r.collisions, 0);
  // Flip, flip, transfer, transfer; each planned before it started, the
  // arm busy only while it moved.
  ASSERT_EQ(r.tasks.size(), 4u);
  double busy = 0;
  for (const ServiceTask& t : r.tasks) {
    EXPECT_TRUE(t.planned) << t.message;
    EXPECT_LE(t.plan_ready_s, t.start_s + 1e-9);
    EXPECT_GT(t.end_s, t.start_s);
    busy += t.end_s - t.start_s;
  }
  EXPECT_NEAR(r.busy_s, busy, 1e-9);
  EXPECT_NEAR(r.idle_s, r.shift_s - r.busy_s, 1e-9);
}

// With a plan library the shift's flips from home start warm from it (the
// first patty sits inside a cell of four library plans) and still succeed.
TEST(ServiceTest, FlipsFromHomeStartWarmFromAPlanLibrary) {
  test::KitchenPlanner kitchen;
  ASSERT_NO_FATAL_FAILURE(kitchen.Load());
  ServiceOptions o = TwoPatties();
  // Built at the planner's default friction: a library's mu is exempt from
  // its currency check (the believed blade friction differs by trial).
  const planner::PlannerOptions options = o.planner;
  std::vector<Eigen::Vector3d> cell;
  for (double x : {0.68, 0.73}) {
    for (double y : {-0.17, -0.12}) cell.emplace_back(x, y, 0.072);
  }
  std::vector<std::string> failed;
  auto library = std::make_shared<planner::PlanLibrary>(
      planner::BuildPlanLibrary(kitchen.world, options, kitchen.burger, cell, &failed));
  ASSERT_EQ(library->plans.size(), 4u) << (failed.empty() ? "" : failed.front());
  o.plan_library = library;
  const ServiceShiftResult r = RunServiceShift(test::KitchenModelPath(), o);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.burgers.size(), 2u);
  EXPECT_TRUE(r.burgers[0].flipped) << r.burgers[0].flip_message;
  EXPECT_TRUE(r.burgers[0].transferred) << r.burgers[0].transfer_message;
  int first_flip_warm = -1;
  for (const ServiceTask& t : r.tasks) {
    if (t.kind == ServiceTaskKind::kFlip && t.burger == 0) first_flip_warm = t.warm_segments;
    if (t.kind != ServiceTaskKind::kFlip) {
      EXPECT_EQ(t.warm_segments, 0) << "a transfer has no library";
    }
  }
  // Most of go_to, scoop, pickup, flip and turn_back (without a library
  // none is: the first flip has no flip before it). A segment whose warm
  // solve fails is solved again cold, which a millimetre of where the
  // camera puts the patty decides.
  EXPECT_GE(first_flip_warm, 3);
}

// Two patties that end up touching on the grill (as a flip landing on its
// neighbour would leave them): the contact is a collision of both, named,
// and it fails the flip of the patty whose task saw it, as a collision in
// that stage fails a flip trial. Put down 10.4 cm apart, the second's true
// placement 6 mm nearer the first.
TEST(ServiceTest, PattiesTouchingEachOtherAreACollisionOfBoth) {
  ServiceOptions o = NeighbourAtOnce(Eigen::Vector3d(0.804, -0.15, 0.072));
  o.burgers[1].placement_offset_W = Eigen::Vector2d(-0.006, 0.0);
  o.refuse_blocked_approach = false;  // the robot goes, and the patties touch
  const ServiceShiftResult r = RunServiceShift(test::KitchenModelPath(), o);
  Print(r);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GE(r.collisions, 1);
  EXPECT_GE(r.burgers[0].collisions, 1);
  EXPECT_GE(r.burgers[1].collisions, 1);
  EXPECT_TRUE(ACollisionNames(r, "burger1 touches burger2"));
  // Whichever the schedule serves first fails with the collision named.
  int failed_by_it = 0;
  for (const ServiceBurgerResult& b : r.burgers) {
    if (!b.flipped && b.flip_message.find("collision: burger1 touches burger2") != std::string::npos) ++failed_by_it;
  }
  EXPECT_GE(failed_by_it, 1);
}

}  // namespace
}  // namespace spatula::trials

namespace spatula::trials {
namespace {

// Two patties put down together: their flips are due at once, and one arm
// serves one at a time. The scheduler splits the error: one leaves the grill
// early, the other late, each by about half a task's arm time, and the
// conflict is reported.
TEST(ServiceTest, TwoDueAtOnceShareTheErrorAndTheConflictIsReported) {
  ServiceOptions o = TwoPatties();
  o.burgers[1].at_s = 0;
  o.cook_side2_s = 30;  // the transfers fall after the shift's end
  o.overrun_s = 0;
  const ServiceShiftResult r = RunServiceShift(test::KitchenModelPath(), o);
  Print(r);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_FALSE(r.conflicts.empty());
  EXPECT_THAT(r.conflicts[0], ::testing::HasSubstr("are due within"));
  const double e1 = r.burgers[0].side1_error_s, e2 = r.burgers[1].side1_error_s;
  EXPECT_LT(std::min(e1, e2), -1.0);  // one early ...
  EXPECT_GT(std::max(e1, e2), 1.0);   // ... and one late: the patty left too long shows
  EXPECT_LT(std::max(std::abs(e1), std::abs(e2)), 3.5);
  for (const ServiceBurgerResult& b : r.burgers) EXPECT_TRUE(b.flipped) << b.flip_message;
}

// Scenario service.yaml's b2 (0.75, 0.00) and b5 (0.66, 0.10), 13.4 cm
// apart: the straight approach to b2 passes 1 cm into b5's rim, and a 2 cm
// sideways step alone still touched it (10 shifts of service.yaml). The
// robot turns the approach away from b5 and touches nothing.
TEST(ServiceTest, ANeighbourBesideTheWayIsClearedByTurningTheApproach) {
  ServiceOptions o = TwoPatties();
  o.burgers[0].location_W = Eigen::Vector3d(0.75, 0.00, 0.072);
  o.burgers[1].location_W = Eigen::Vector3d(0.66, 0.10, 0.072);
  const ServiceShiftResult r = RunServiceShift(test::KitchenModelPath(), o);
  Print(r);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_FALSE(r.tasks.empty());
  const ServiceTask& first = r.tasks.front();
  EXPECT_EQ(first.burger, 0);
  EXPECT_GT(first.approach_yaw_rad, 0.1);  // turned away from b5, behind it on the +y side
  EXPECT_GE(first.approach_clearance_m, ApproachGeometry{}.enough_m);
  EXPECT_EQ(r.collisions, 0);
  for (const ServiceBurgerResult& b : r.burgers) {
    EXPECT_TRUE(b.flipped) << b.flip_message;
    EXPECT_TRUE(b.transferred) << b.transfer_message;
  }
}

// Two patties 11 cm apart along the blade's way in: the first's scoop and
// pickup would run into the second, the second's go_to comes down on the
// first, whichever way the blade turns. The robot plans the approaches,
// finds each planned blade inside the other patty (its swept clearance),
// and never drives into one: each is left with the reason, nothing touched.
TEST(ServiceTest, APattyInTheBladesWayIsLeftWithTheReasonAndNeverTouched) {
  const ServiceOptions o = NeighbourAtOnce(Eigen::Vector3d(0.81, -0.15, 0.072));
  const ServiceShiftResult r = RunServiceShift(test::KitchenModelPath(), o);
  Print(r);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.collisions, 0);
  for (int k = 0; k < 2; ++k) {
    EXPECT_FALSE(r.burgers[k].flipped);
    EXPECT_THAT(r.burgers[k].flip_message, ::testing::HasSubstr("no clear approach"));
    EXPECT_THAT(r.burgers[k].flip_message, ::testing::HasSubstr(k == 0 ? "into b2" : "into b1"));
  }
  int refused = 0;
  for (const ServiceTask& t : r.tasks) {
    EXPECT_FALSE(t.success);
    EXPECT_LT(t.swept_clearance_m, 0);
    EXPECT_GE(t.approaches_tried, 1);
    refused += t.start_s == t.end_s ? 1 : 0;  // not run
  }
  EXPECT_EQ(refused, static_cast<int>(r.tasks.size()));
  EXPECT_GE(refused, 2);
}

}  // namespace
}  // namespace spatula::trials
