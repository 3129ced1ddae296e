// The curve NLP's uniform starts (taskspace/curve_nlp.h): inside the box,
// spread over it, and the same on every call.
#include "taskspace/curve_nlp.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace spatula::taskspace {
namespace {

CurveNlp Box() {
  CurveNlp nlp;
  nlp.lower = {0.25, 0.0, -2.0};
  nlp.upper = {1.0, 0.3, 2.0};
  return nlp;
}

TEST(AppendUniformStartsTest, StartsFillTheBoxAndRepeatExactly) {
  CurveNlp a = Box(), b = Box(), other = Box();
  a.more_starts.push_back({0.5, 0.1, 0.0});  // kept, in front
  AppendUniformStarts(24, 7, &a);
  AppendUniformStarts(24, 7, &b);
  AppendUniformStarts(24, 8, &other);
  ASSERT_EQ(a.more_starts.size(), 25u);
  EXPECT_EQ(a.more_starts[0], (std::vector<double>{0.5, 0.1, 0.0}));
  EXPECT_TRUE(std::equal(b.more_starts.begin(), b.more_starts.end(), a.more_starts.begin() + 1));
  EXPECT_NE(other.more_starts, b.more_starts);
  for (size_t i = 0; i < 3; ++i) {
    double lo = 1e9, hi = -1e9;
    for (const std::vector<double>& x : b.more_starts) {
      ASSERT_EQ(x.size(), 3u);
      EXPECT_GE(x[i], b.lower[i]);
      EXPECT_LT(x[i], b.upper[i]);
      lo = std::min(lo, x[i]);
      hi = std::max(hi, x[i]);
    }
    // 24 uniform draws reach within a fifth of each end (chance of missing
    // either: about 2 x 0.8^24 = 0.9 %, fixed by the seed).
    const double range = b.upper[i] - b.lower[i];
    EXPECT_LT(lo, b.lower[i] + 0.2 * range) << "coordinate " << i;
    EXPECT_GT(hi, b.upper[i] - 0.2 * range) << "coordinate " << i;
  }
}

}  // namespace
}  // namespace spatula::taskspace
