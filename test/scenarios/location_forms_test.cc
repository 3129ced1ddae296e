// The grid and random forms of a flip scenario's `locations:`: the points
// they stand for, that the fingerprint holds those points, and a file:line:col
// message for every bad piece.
#include <optional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/resources.h"
#include "scenarios/scenario.h"
#include "sim/model_loader.h"
#include "trials/reachability.h"

namespace spatula::scenarios {
namespace {

using ::testing::HasSubstr;

// A flip scenario whose `locations:` (line 4) is `form`.
std::string WithLocations(const std::string& form, const std::string& extra = "") {
  return "name: forms\nbehavior: flip\nseed: 3\nlocations: " + form + "\nvision: false\n" + extra;
}

Scenario Parse(const std::string& text) {
  std::string error;
  std::optional<Scenario> s = ParseScenario(text, "forms.yaml", &error);
  EXPECT_TRUE(s.has_value()) << error;
  return s ? *s : Scenario();
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

std::string ErrorOf(const std::string& text) {
  std::string error;
  EXPECT_FALSE(ParseScenario(text, "bad.yaml", &error).has_value()) << text;
  return error;
}

TEST(LocationFormsTest, AGridIsItsPointsXFastestAtTheEntrysLine) {
  const Scenario s = Parse(WithLocations("{grid: {x: [0.6, 0.9, 3], y: [-0.4, 0.2, 2], z: 0.072}}"));
  ASSERT_EQ(s.locations.size(), 6u);
  const double xs[] = {0.6, 0.75, 0.9};
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d& p = s.locations[3 * j + i];
      EXPECT_NEAR(p.x(), xs[i], 1e-12);
      EXPECT_NEAR(p.y(), j == 0 ? -0.4 : 0.2, 1e-12);
      EXPECT_EQ(p.z(), 0.072);
    }
  }
  EXPECT_EQ(s.point_lines, std::vector<int>(6, 4));
}

TEST(LocationFormsTest, AGridAndTheListOfItsPointsHaveOneFingerprint) {
  const Scenario grid = Parse(WithLocations("{grid: {x: [0.6, 0.8, 2], y: [0.1, 0.1, 1], z: 0.072}}"));
  const Scenario list = Parse(WithLocations("[[0.6, 0.1, 0.072], [0.8, 0.1, 0.072]]"));
  EXPECT_EQ(ScenarioFingerprint(grid), ScenarioFingerprint(list));
  const Scenario other = Parse(WithLocations("{grid: {x: [0.6, 0.8, 3], y: [0.1, 0.1, 1], z: 0.072}}"));
  EXPECT_NE(ScenarioFingerprint(grid), ScenarioFingerprint(other));
}

TEST(LocationFormsTest, OnePointAlongAnAxisIsItsFirst) {
  const Scenario s = Parse(WithLocations("{grid: {x: [0.7, 0.7, 1], y: [-0.2, 0.0, 3], z: 0.072}}"));
  ASSERT_EQ(s.locations.size(), 3u);
  EXPECT_EQ(s.locations[2].x(), 0.7);
  EXPECT_NEAR(s.locations[1].y(), -0.1, 1e-12);
}

TEST(LocationFormsTest, EveryBadPieceOfAGridIsNamedWithItsPosition) {
  EXPECT_THAT(ErrorOf(WithLocations("{grid: {x: [0.6, 0.9, 0], y: [0, 0.1, 2], z: 0.072}}")),
              HasSubstr("bad.yaml:4:34: locations.grid.x[2]: grid points = 0 is out of range [1, 100]"));
  EXPECT_THAT(ErrorOf(WithLocations("{grid: {x: [0.6, 0.9, 2.5], y: [0, 0.1, 2], z: 0.072}}")),
              HasSubstr("locations.grid.x[2]:"));
  EXPECT_THAT(ErrorOf(WithLocations("{grid: {x: [0.6, 0.9, 2], y: [0, 0.1, 101], z: 0.072}}")),
              HasSubstr("locations.grid.y[2]:"));
  EXPECT_THAT(ErrorOf(WithLocations("{grid: {x: [0.9, 0.6, 2], y: [0, 0.1, 2], z: 0.072}}")),
              HasSubstr("locations.grid.x: first 0.9 m is past last 0.6 m; allowed: first <= last"));
  EXPECT_THAT(ErrorOf(WithLocations("{grid: {x: [0.6, 0.9], y: [0, 0.1, 2], z: 0.072}}")),
              HasSubstr("locations.grid.x: expected [first, last, count]"));
  EXPECT_THAT(ErrorOf(WithLocations("{grid: {x: [0.6, 0.9, 2], y: [0, 0.1, 2], z: 1.5}}")),
              HasSubstr("locations.grid.z:"));
  EXPECT_THAT(ErrorOf(WithLocations("{grid: {x: [0.6, 0.9, 2], y: [0, 0.1, 2]}}")),
              HasSubstr("locations.grid.z: is required"));
  EXPECT_THAT(ErrorOf(WithLocations("{grid: {x: [0.6, 0.9, 2], y: [0, 0.1, 2], z: 0.072, w: 1}}")),
              HasSubstr("locations.grid.w: unknown key"));
  EXPECT_THAT(ErrorOf(WithLocations("{grid: {x: [0.6, 0.9, 40], y: [0, 0.1, 30], z: 0.072}}")),
              HasSubstr("locations.grid: has 40 x 30 = 1200 points; allowed: at most 1000"));
  EXPECT_THAT(ErrorOf(WithLocations("{grdi: {}}")), HasSubstr("did you mean 'grid'?"));
  EXPECT_THAT(ErrorOf(WithLocations("{}")), HasSubstr("locations: expected one of grid or random, got neither"));
  EXPECT_THAT(ErrorOf(WithLocations("{grid: {x: [0.6, 0.6, 1], y: [0, 0, 1], z: 0.072}, random: {count: 1, seed: "
                                    "1}}")),
              HasSubstr("got both"));
  EXPECT_THAT(ErrorOf(WithLocations("7")), HasSubstr("locations: expected a non-empty list of [x, y, z] in m, {grid:"));
}

TEST(LocationFormsTest, RandomPointsLieWhereABurgerCanBePlannedForFromTheirOwnSeed) {
  const Scenario s = Parse(WithLocations("{random: {count: 40, seed: 9}}", "perturb:\n  position_m: 0.01\n"));
  ASSERT_EQ(s.locations.size(), 40u);
  EXPECT_EQ(s.point_lines, std::vector<int>(40, 4));
  const trials::BurgerRegion region = trials::FindBurgerRegion(sim::kDefaultModelPath);
  ASSERT_TRUE(region.model_loaded) << region.message;
  for (const Eigen::Vector3d& p : s.locations) {
    EXPECT_GE(p.x(), region.x_range_m[0] + 0.01);
    EXPECT_LE(p.x(), region.x_range_m[1] - 0.01);
    EXPECT_GE(p.y(), region.y_range_m[0] + 0.01);
    EXPECT_LE(p.y(), region.y_range_m[1] - 0.01);
    EXPECT_EQ(p.z(), region.grill_height_m);
  }
  std::string error;
  EXPECT_TRUE(CheckReachable(s, &error)) << error;
  // The scenario's own seed does not move them; their seed does.
  const Scenario reseeded =
      Parse(Replace(WithLocations("{random: {count: 40, seed: 9}}", "perturb:\n  position_m: 0.01\n"), "seed: 3",
                    "seed: 4"));
  EXPECT_EQ(reseeded.locations, s.locations);
  const Scenario other = Parse(WithLocations("{random: {count: 40, seed: 10}}", "perturb:\n  position_m: 0.01\n"));
  EXPECT_NE(other.locations, s.locations);
  EXPECT_NE(ScenarioFingerprint(other), ScenarioFingerprint(s));
}

TEST(LocationFormsTest, RandomPointsTakeAToldHeight) {
  const Scenario s = Parse(WithLocations("{random: {count: 2, seed: 1, z: 0.073}}"));
  ASSERT_EQ(s.locations.size(), 2u);
  EXPECT_EQ(s.locations[1].z(), 0.073);
}

TEST(LocationFormsTest, EveryBadPieceOfARandomFormIsNamedWithItsPosition) {
  EXPECT_THAT(ErrorOf(WithLocations("{random: {count: 0, seed: 1}}")),
              HasSubstr("bad.yaml:4:29: locations.random.count: count = 0 is out of range [1, 10000]"));
  EXPECT_THAT(ErrorOf(WithLocations("{random: {count: 20000, seed: 1}}")), HasSubstr("locations.random.count:"));
  EXPECT_THAT(ErrorOf(WithLocations("{random: {count: 1001, seed: 1}}")),
              HasSubstr("locations.random.count: 1001 points; allowed: at most 1000"));
  EXPECT_THAT(ErrorOf(WithLocations("{random: {count: 3}}")), HasSubstr("locations.random.seed: is required"));
  EXPECT_THAT(ErrorOf(WithLocations("{random: {count: 3, seed: -1}}")), HasSubstr("locations.random.seed:"));
  EXPECT_THAT(ErrorOf(WithLocations("{random: {count: 3, seed: 1, z: -0.5}}")), HasSubstr("locations.random.z:"));
  EXPECT_THAT(ErrorOf(WithLocations("{random: [3, 1]}")), HasSubstr("locations.random: expected {count: N, seed: S}"));
}

// The shipped robustness map covers the reachable grill with 80 locations,
// every one of them reachable.
TEST(LocationFormsTest, TheShippedGridMapIsEightyReachableLocations) {
  std::string error;
  const std::optional<Scenario> s = LoadScenario(FindResource("scenarios/sweeps/grid_map.yaml"), &error);
  ASSERT_TRUE(s.has_value()) << error;
  EXPECT_EQ(s->locations.size(), 80u);
  EXPECT_TRUE(CheckReachable(*s, &error)) << error;
}

}  // namespace
}  // namespace spatula::scenarios
