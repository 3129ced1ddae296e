// The seeded draws: each unit's a function of the scenario and its index
// alone, the same values the runners drew before they shared one helper
// (the former formulas written out below), and a range left out still
// taking its number from the stream.
#include "scenarios/draws.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "common/demand.h"
#include "common/random.h"
#include "scenarios/runner.h"
#include "scenarios/service_runner.h"

namespace spatula::scenarios {
namespace {

const char* kFlip = R"(name: draws
behavior: flip
trials: 3
seed: 11
locations:
  - [0.73, -0.18, 0.072]
  - [0.80, 0.05, 0.073]
perturb:
  position_m: 0.004
  grill_height_m: 0.001
  blade_friction: [0.38, 0.45]
  burger_mass_kg: [0.10, 0.12]
)";

const char* kService = R"(name: rush
behavior: service
shifts: 3
seed: 3
cook_s: [90, 60]
burgers:
  - {at_s: 0, location: [0.64, -0.33, 0.072]}
  - {at_s: 8, location: [0.75, 0.00, 0.072]}
tray: [0.50, 0.57, 0.06]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  burger_mass_kg: [0.09, 0.13]
)";

Scenario Parse(const char* text) {
  std::string error;
  std::optional<Scenario> s = ParseScenario(text, "draws.yaml", &error);
  SPATULA_DEMAND(s.has_value());
  return *s;
}

// The drawn offset in a disc, as the runners wrote it before draws.h.
Eigen::Vector2d FormerDisc(RandomStream* draw, double radius_m) {
  const double radius = radius_m * std::sqrt(draw->Uniform01());
  const double angle = 2 * M_PI * draw->Uniform01();
  return radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

TEST(DrawsTest, TrialsDrawWhatTheRunnerDrewBefore) {
  const Scenario s = Parse(kFlip);
  const std::vector<TrialSpec> trials = DrawTrials(s);
  ASSERT_EQ(trials.size(), 6u);
  for (const TrialSpec& t : trials) {
    const int l = t.index / 3, r = t.index % 3;
    EXPECT_EQ(t.location_index, l);
    EXPECT_EQ(t.repeat, r);
    const uint64_t seed = MixSeed(MixSeed(s.seed) ^ MixSeed(0x100000000ull * (l + 1) + static_cast<uint64_t>(r)));
    ASSERT_EQ(t.seed, seed);
    RandomStream draw(seed);
    EXPECT_EQ(t.offset_m, FormerDisc(&draw, 0.004));
    const double grill_u = draw.Uniform01(), blade_u = draw.Uniform01();
    draw.Uniform01();  // grill friction: absent, drawn all the same
    const double mass_u = draw.Uniform01();
    EXPECT_EQ(t.world.grill_height_offset_m, 0.001 * (2 * grill_u - 1));
    EXPECT_EQ(t.world.blade_friction, 0.38 + blade_u * (0.45 - 0.38));
    EXPECT_TRUE(std::isnan(t.world.grill_friction));
    EXPECT_EQ(t.world.burger_mass_kg, 0.10 + mass_u * (0.12 - 0.10));
    // Drawn alone, a trial is the same.
    EXPECT_EQ(DrawTrial(s, t.index).seed, t.seed);
    EXPECT_EQ(DrawTrial(s, t.index).offset_m, t.offset_m);
  }
}

TEST(DrawsTest, ShiftsAndPattiesDrawWhatTheServiceDrewBefore) {
  const Scenario s = Parse(kService);
  const std::vector<trials::ServiceOptions> shifts = DrawShifts(s);
  ASSERT_EQ(shifts.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const uint64_t seed = MixSeed(MixSeed(s.seed) ^ MixSeed(0x5348494654000000ull + static_cast<uint64_t>(k)));
    ASSERT_EQ(shifts[k].seed, seed);
    RandomStream draw(seed);
    EXPECT_EQ(shifts[k].world.grill_height_offset_m, 0.001 * (2 * draw.Uniform01() - 1));
    EXPECT_EQ(shifts[k].world.blade_friction, 0.35 + draw.Uniform01() * (0.5 - 0.35));
    for (int i = 0; i < 2; ++i) {
      RandomStream patty(MixSeed(seed ^ MixSeed(0x4255524745520000ull + static_cast<uint64_t>(i))));
      EXPECT_EQ(shifts[k].burgers[i].placement_offset_W, FormerDisc(&patty, 0.005));
      EXPECT_EQ(shifts[k].burgers[i].mass_kg, 0.09 + patty.Uniform01() * (0.13 - 0.09));
      EXPECT_TRUE(std::isnan(shifts[k].burgers[i].diameter_m));
    }
    EXPECT_EQ(DrawShift(s, k).burgers[1].placement_offset_W, shifts[k].burgers[1].placement_offset_W);
  }
}

TEST(DrawStreamTest, ARangeLeftOutStillTakesItsNumber) {
  DrawStream with(7), without(7);
  with.In(Range{0.1, 0.2});
  EXPECT_TRUE(std::isnan(without.In(std::nullopt)));
  EXPECT_EQ(with.In(Range{1, 2}), without.In(Range{1, 2}));
}

TEST(DrawStreamTest, DiscDrawsStayInTheDiscAndFillIt) {
  DrawStream draw(5);
  int inner = 0;
  constexpr int kDraws = 4000;
  for (int i = 0; i < kDraws; ++i) {
    const double r = draw.InDisc(0.01).norm();
    ASSERT_LE(r, 0.01);
    inner += r < 0.01 / std::sqrt(2.0) ? 1 : 0;
  }
  // Uniform over the area: half the draws within R / sqrt(2); 4000 draws
  // put the fraction within 0.03 of 0.5 at about four sigma.
  EXPECT_NEAR(static_cast<double>(inner) / kDraws, 0.5, 0.03);
}

}  // namespace
}  // namespace spatula::scenarios
