#include "trials/service.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace spatula::trials {
namespace {

using ::testing::HasSubstr;

ServiceOptions OnePatty() {
  ServiceOptions o;
  ServiceBurger b;
  b.location_W = Eigen::Vector3d(0.70, -0.15, 0.072);
  o.burgers = {b};
  return o;
}

TEST(ServiceOptionsTest, DefaultsWithOnePattyAreValid) {
  std::string error;
  EXPECT_TRUE(OnePatty().IsValid(&error)) << error;
}

// The ranges are common/quantities.h's, named as every layer names them.
TEST(ServiceOptionsTest, OutOfRangeValuesAreNamedWithTheirRange) {
  std::string error;
  ServiceOptions o = OnePatty();
  o.cook_side2_s = 700;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("cook_side2_s: cook_s = 700 s is out of range [5, 600] s"));
  o = OnePatty();
  o.planning_charge_s = 61;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("planning_charge_s = 61 s is out of range [0, 60] s"));
  o = OnePatty();
  o.overrun_s = -1;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("overrun_s = -1 s is out of range [0, 600] s"));
  o = OnePatty();
  o.max_approach_yaw_rad = 0.7;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("max_approach_yaw_rad = 0.7 rad is out of range [0, 0.6] rad"));
  o = OnePatty();
  o.burgers[0].at_s = 4000;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("burger 1: at_s = 4000 s is out of range [0, 3600] s"));
}

}  // namespace
}  // namespace spatula::trials
