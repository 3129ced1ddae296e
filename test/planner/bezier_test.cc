#include "planner/bezier.h"

#include <gtest/gtest.h>

namespace spatula::planner {
namespace {

constexpr double kFdStep = 1e-6;
constexpr double kFdTol = 1e-6;  // central differences of degree-6 polynomials

TEST(BezierTest, BasisIsAPartitionOfUnityWithConsistentDerivatives) {
  for (double s : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
    const BernsteinBasis B = EvaluateBernstein(s);
    double sum = 0, dsum = 0, ddsum = 0;
    for (int k = 0; k < kBezierCoeffs; ++k) {
      sum += B.b[k];
      dsum += B.db[k];
      ddsum += B.ddb[k];
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
    EXPECT_NEAR(dsum, 0.0, 1e-12);
    EXPECT_NEAR(ddsum, 0.0, 1e-10);
    if (s > 0 && s < 1) {
      const BernsteinBasis P = EvaluateBernstein(s + kFdStep), M = EvaluateBernstein(s - kFdStep);
      for (int k = 0; k < kBezierCoeffs; ++k) {
        EXPECT_NEAR(B.db[k], (P.b[k] - M.b[k]) / (2 * kFdStep), kFdTol);
        EXPECT_NEAR(B.ddb[k], (P.db[k] - M.db[k]) / (2 * kFdStep), kFdTol);
      }
    }
  }
}

TEST(BezierTest, EndpointsGiveTheControlPointRelations) {
  // P(0) = alpha_0, P'(0) = 6 (alpha_1 - alpha_0): the output initial
  // conditions of eq. (18) pin alpha_0 and alpha_1.
  const BernsteinBasis B0 = EvaluateBernstein(0.0), B1 = EvaluateBernstein(1.0);
  EXPECT_DOUBLE_EQ(B0.b[0], 1.0);
  EXPECT_DOUBLE_EQ(B0.db[0], -6.0);
  EXPECT_DOUBLE_EQ(B0.db[1], 6.0);
  EXPECT_DOUBLE_EQ(B1.b[6], 1.0);
  EXPECT_DOUBLE_EQ(B1.db[5], -6.0);
  EXPECT_DOUBLE_EQ(B1.db[6], 6.0);
}

}  // namespace
}  // namespace spatula::planner
