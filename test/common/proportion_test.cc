// The Wilson score interval against its definition: the ends are the rates p
// at which (k/n - p)^2 = z^2 p (1 - p) / n, found by bisection (a separate
// computation from the closed form the code uses), to 1e-9.
#include "common/proportion.h"

#include <cmath>

#include <gtest/gtest.h>

namespace spatula {
namespace {

// The bisection's ends were printed with 12 decimals.
constexpr double kTol = 1e-9;

struct Case {
  int k, n;
  double lo, hi;
};

TEST(WilsonIntervalTest, EndsSolveTheScoreTestsBoundary) {
  const Case cases[] = {{10, 10, 0.722467200137, 1.0},          {0, 10, 0.0, 0.277532799863},
                        {5, 10, 0.236593090513, 0.763406909487},  {99, 100, 0.945513803821, 0.998232567936},
                        {56, 100, 0.462281046517, 0.653279733698}, {1, 3, 0.061491944720, 0.792340399198}};
  for (const Case& c : cases) {
    const Proportion p = WilsonInterval(c.k, c.n);
    EXPECT_NEAR(p.lo, c.lo, kTol) << c.k << "/" << c.n;
    EXPECT_NEAR(p.hi, c.hi, kTol) << c.k << "/" << c.n;
    EXPECT_DOUBLE_EQ(p.rate, static_cast<double>(c.k) / c.n);
  }
}

TEST(WilsonIntervalTest, NoTrialsIsTheWholeRange) {
  const Proportion p = WilsonInterval(0, 0);
  EXPECT_TRUE(std::isnan(p.rate));
  EXPECT_EQ(p.lo, 0.0);
  EXPECT_EQ(p.hi, 1.0);
}

TEST(WilsonIntervalTest, NarrowsAsTrialsGrowAtTheSameRate) {
  const Proportion small = WilsonInterval(9, 10), large = WilsonInterval(900, 1000);
  EXPECT_LT(large.hi - large.lo, 0.2 * (small.hi - small.lo));
  EXPECT_LT(large.lo, 0.9);
  EXPECT_GT(large.hi, 0.9);
}

TEST(RateWithIntervalTest, CountAndIntervalInPercent) {
  EXPECT_EQ(RateWithInterval(99, 100), "99/100 (94.6-99.8 %)");
  EXPECT_EQ(RateWithInterval(10, 10), "10/10 (72.2-100.0 %)");
  EXPECT_EQ(RateWithInterval(0, 5), "0/5 (0.0-43.4 %)");
}

TEST(RateWithIntervalTest, NoTrialsOrBadCountIsADash) {
  EXPECT_EQ(RateWithInterval(0, 0), "-");
  EXPECT_EQ(RateWithInterval(3, 2), "-");
  EXPECT_EQ(RateWithInterval(-1, 2), "-");
}

}  // namespace
}  // namespace spatula
