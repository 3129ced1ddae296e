// A scenario location's z is the grill height there: the true grill stands
// at it (plus the drawn offset), the burger lies on that grill, and the
// planner is told z.
#include "trials/flip_placement.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/test_models.h"

namespace spatula::trials {
namespace {

using ::testing::HasSubstr;

// The kitchen's grill top (sim/models/kitchen.xml), m.
constexpr double kModelGrillHeightM = 0.072;
// Sums of a few millimetres: exact up to rounding.
constexpr double kRoundingM = 1e-12;

TEST(FlipPlacementTest, TheTrueGrillStandsAtTheLocationsHeightPlusTheDrawnOffset) {
  FlipTrialOptions options;
  options.perturbation.grill_height_offset_m = 0.0005;  // drawn
  std::string error;
  ASSERT_TRUE(PlaceBurgerAtLocation(test::KitchenModelPath(), Eigen::Vector3d(0.70, 0.10, 0.073),
                                    Eigen::Vector2d(0.002, -0.001), &options, &error))
      << error;
  EXPECT_NEAR(options.perturbation.grill_height_offset_m, 0.073 - kModelGrillHeightM + 0.0005, kRoundingM);
  EXPECT_NEAR(options.burger_p_W.x(), 0.702, kRoundingM);
  EXPECT_NEAR(options.burger_p_W.y(), 0.099, kRoundingM);
  EXPECT_NEAR(options.burger_p_W.z(), 0.0735, kRoundingM);
  EXPECT_DOUBLE_EQ(options.belief.grill_height_m, 0.073);
}

TEST(FlipPlacementTest, AModelThatDoesNotLoadIsAnError) {
  FlipTrialOptions options;
  std::string error;
  EXPECT_FALSE(PlaceBurgerAtLocation("no/such/world.xml", Eigen::Vector3d(0.70, 0.10, 0.072), Eigen::Vector2d::Zero(),
                                     &options, &error));
  EXPECT_THAT(error, HasSubstr("no/such/world.xml"));
}

}  // namespace
}  // namespace spatula::trials
