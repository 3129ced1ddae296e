#include "planner/jet2.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "planner/robot_model.h"
#include "planner/types.h"

namespace spatula::planner {
namespace {

using J = Jet2<3>;
// Closed-form derivatives agree to round-off.
constexpr double kTol = 1e-12;

TEST(Jet2Test, ProductAndQuotientHaveTheirClosedFormDerivatives) {
  // f(x, y, z) = x y / z at (2, 3, 5).
  const J x = J::Variable(2, 0), y = J::Variable(3, 1), z = J::Variable(5, 2);
  const J f = x * y / z;
  EXPECT_NEAR(f.v, 1.2, kTol);
  EXPECT_NEAR(f.g[0], 3.0 / 5, kTol);
  EXPECT_NEAR(f.g[1], 2.0 / 5, kTol);
  EXPECT_NEAR(f.g[2], -6.0 / 25, kTol);
  EXPECT_NEAR(f.hessian(0, 0), 0, kTol);
  EXPECT_NEAR(f.hessian(1, 0), 1.0 / 5, kTol);
  EXPECT_NEAR(f.hessian(2, 0), -3.0 / 25, kTol);
  EXPECT_NEAR(f.hessian(2, 1), -2.0 / 25, kTol);
  EXPECT_NEAR(f.hessian(2, 2), 2 * 6.0 / 125, kTol);
}

TEST(Jet2Test, ElementaryFunctionsMatchTheirDerivatives) {
  const J x = J::Variable(0.7, 0), y = J::Variable(-0.4, 1);
  const J s = sin(x * y);  // d/dx = cos(xy) y, d2/dxdy = cos(xy) - xy sin(xy)
  const double xy = 0.7 * -0.4;
  EXPECT_NEAR(s.g[0], std::cos(xy) * -0.4, kTol);
  EXPECT_NEAR(s.hessian(1, 0), std::cos(xy) - xy * std::sin(xy), kTol);
  EXPECT_NEAR(s.hessian(0, 0), -std::sin(xy) * 0.16, kTol);
  const J r = sqrt(x);
  EXPECT_NEAR(r.hessian(0, 0), -0.25 * std::pow(0.7, -1.5), kTol);
}

TEST(Jet2Test, Atan2MatchesFiniteDifferences) {
  constexpr double h = 1e-5;
  for (double angle : {0.3, 1.9, -2.7}) {
    const double yv = 0.8 * std::sin(angle), xv = 0.8 * std::cos(angle);
    const J a = atan2(J::Variable(yv, 0), J::Variable(xv, 1));
    auto grad_y = [&](double y, double x) { return x / (x * x + y * y); };
    EXPECT_NEAR(a.v, angle, kTol);
    EXPECT_NEAR(a.hessian(0, 0), (grad_y(yv + h, xv) - grad_y(yv - h, xv)) / (2 * h), 1e-8);
    EXPECT_NEAR(a.hessian(1, 0), (grad_y(yv, xv + h) - grad_y(yv, xv - h)) / (2 * h), 1e-8);
  }
}

}  // namespace
}  // namespace spatula::planner
