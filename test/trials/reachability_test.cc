// Reachability: which burger locations and waypoints the planner cannot
// reach in the kitchen, each with the region it must lie in.
#include "trials/reachability.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/test_models.h"

namespace spatula::trials {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using Problem = UnreachablePoint::Problem;

// The kitchen's grill top (sim/models/kitchen.xml), m.
constexpr double kGrillHeightM = 0.072;

ReachabilityReport Find(const ReachabilityQuery& query) {
  const ReachabilityReport r = FindUnreachable(test::KitchenModelPath(), query);
  EXPECT_TRUE(r.model_loaded) << r.message;
  return r;
}

TEST(ReachabilityTest, TableILocationsAndFig6KeyPointsAreReachable) {
  ReachabilityQuery query;
  query.burger_locations_W = {{0.64, -0.33, 0.073}, {0.75, 0.0, 0.072}, {0.73, -0.18, 0.072}};
  query.placement_radius_m = 0.005;
  query.waypoints_W = {{0.70, -0.30, 0.13}, {0.80, 0.00, 0.15}, {0.65, 0.20, 0.14},
                       {0.50, 0.50, 0.12}, {0.42, 0.62, 0.12}, {0.56, 0.64, 0.10}};
  const ReachabilityReport r = Find(query);
  EXPECT_TRUE(r.all_reachable());
  EXPECT_TRUE(r.locations.empty());
  EXPECT_TRUE(r.waypoints.empty());
}

TEST(ReachabilityTest, ALocationOffTheGrillIsNamedWithTheBox) {
  ReachabilityQuery query;
  query.burger_locations_W = {{0.75, 0.0, kGrillHeightM}, {1.30, 0.0, kGrillHeightM}, {0.75, -0.9, kGrillHeightM}};
  const ReachabilityReport r = Find(query);
  EXPECT_FALSE(r.all_reachable());
  ASSERT_EQ(r.locations.size(), 2u);
  EXPECT_EQ(r.locations[0].index, 1u);
  EXPECT_EQ(r.locations[0].problem, Problem::kOffTheGrill);
  EXPECT_THAT(r.locations[0].reason,
              AllOf(HasSubstr("is not reachable; a burger must lie with x in [0.55, 0.95]"), HasSubstr("y in [")));
  EXPECT_EQ(r.locations[1].index, 2u);
  EXPECT_EQ(r.locations[1].problem, Problem::kOffTheGrill);
}

TEST(ReachabilityTest, ThePlacementRadiusShrinksTheGrillBox) {
  ReachabilityQuery query;
  query.burger_locations_W = {{0.94, 0.0, kGrillHeightM}};
  EXPECT_TRUE(Find(query).all_reachable());
  query.placement_radius_m = 0.02;  // 0.94 + 0.02 is past the box's 0.95
  const ReachabilityReport r = Find(query);
  ASSERT_EQ(r.locations.size(), 1u);
  EXPECT_EQ(r.locations[0].problem, Problem::kOffTheGrill);
}

TEST(ReachabilityTest, ALocationMustStandOnTheGrill) {
  ReachabilityQuery query;
  // Within the tolerance either side, then past it.
  query.burger_locations_W = {{0.75, 0.0, kGrillHeightM + 0.8 * kGrillHeightToleranceM},
                              {0.75, 0.0, kGrillHeightM - 0.8 * kGrillHeightToleranceM},
                              {0.75, 0.0, 0.2}};
  const ReachabilityReport r = Find(query);
  ASSERT_EQ(r.locations.size(), 1u);
  EXPECT_EQ(r.locations[0].index, 2u);
  EXPECT_EQ(r.locations[0].problem, Problem::kNotAtGrillHeight);
  EXPECT_EQ(r.locations[0].reason, "is not the grill height; allowed: [0.067, 0.077] m");
}

TEST(ReachabilityTest, WaypointsOutsideTheWorkspaceOrTheArmsReachAreNamed) {
  ReachabilityQuery query;
  query.waypoints_W = {{0.70, -0.30, 0.13}, {1.20, 0.0, 0.10}, {1.0, 0.75, 0.95}};
  const ReachabilityReport r = Find(query);
  EXPECT_TRUE(r.locations.empty());
  ASSERT_EQ(r.waypoints.size(), 2u);
  EXPECT_EQ(r.waypoints[0].index, 1u);
  EXPECT_EQ(r.waypoints[0].problem, Problem::kOutsideWorkspace);
  EXPECT_THAT(r.waypoints[0].reason, HasSubstr("is outside the spatula's workspace box [0.15 -0.8    0] .. ["));
  EXPECT_EQ(r.waypoints[1].index, 2u);
  EXPECT_EQ(r.waypoints[1].problem, Problem::kNoFlatBladePose);
  EXPECT_THAT(r.waypoints[1].reason, HasSubstr("is not reachable with the blade flat (inverse kinematics: "));
}

TEST(ReachabilityTest, AMissingModelIsSaidAndNothingIsChecked) {
  ReachabilityQuery query;
  query.burger_locations_W = {{1.30, 0.0, kGrillHeightM}};
  const ReachabilityReport r = FindUnreachable("no/such/world.xml", query);
  EXPECT_FALSE(r.model_loaded);
  EXPECT_FALSE(r.all_reachable());
  EXPECT_THAT(r.message, HasSubstr("no/such/world.xml"));
  EXPECT_TRUE(r.locations.empty());
}

}  // namespace
}  // namespace spatula::trials
