#pragma once

// Derivative checks shared by the tests of both transcriptions
// (planner::SegmentTranscription): exact values against central differences.

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "planner/segment_nlp.h"

namespace spatula::test {

using planner::SegmentTranscription;

// Central differences with step 1e-6 on O(1..100) functions: truncation
// ~1e-10, round-off ~1e-10 / 1e-6; relative 1e-5 leaves room for both.
inline constexpr double kFdStep = 1e-6;
inline constexpr double kFdRelTol = 1e-5;

// Every Jacobian entry of `nlp` at `x` against central differences of its rows.
inline void ExpectJacobianMatchesCentralDifferences(SegmentTranscription* nlp, std::vector<double> x,
                                                    const std::string& what) {
  const int m = nlp->num_constraints();
  std::vector<int> rows(nlp->jacobian_nonzeros()), cols(nlp->jacobian_nonzeros());
  std::vector<double> values(nlp->jacobian_nonzeros());
  nlp->JacobianStructure(rows.data(), cols.data());
  nlp->JacobianValues(x.data(), values.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, nlp->num_vars());
  for (size_t k = 0; k < values.size(); ++k) J(rows[k], cols[k]) += values[k];
  std::vector<double> gp(m), gm(m);
  for (int v = 0; v < nlp->num_vars(); ++v) {
    const double x0 = x[v];
    x[v] = x0 + kFdStep;
    nlp->Constraints(x.data(), gp.data());
    x[v] = x0 - kFdStep;
    nlp->Constraints(x.data(), gm.data());
    x[v] = x0;
    for (int r = 0; r < m; ++r) {
      const double fd = (gp[r] - gm[r]) / (2 * kFdStep);
      ASSERT_NEAR(J(r, v), fd, kFdRelTol * (1 + std::abs(fd)))
          << what << ": d(" << nlp->row_info()[r].group << " row " << r << ")/dx" << v;
    }
  }
}

// The Hessian of the Lagrangian sigma f + lambda' g at `x`, full symmetric,
// from the lower triangle HessianValues gives.
inline Eigen::MatrixXd DenseHessian(SegmentTranscription* nlp, const std::vector<double>& x, double sigma,
                                    const std::vector<double>& lambda) {
  const int n = nlp->num_vars();
  std::vector<int> rows(nlp->hessian_nonzeros()), cols(nlp->hessian_nonzeros());
  std::vector<double> values(nlp->hessian_nonzeros());
  nlp->HessianStructure(rows.data(), cols.data());
  nlp->HessianValues(x.data(), sigma, lambda.data(), values.data());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (size_t k = 0; k < values.size(); ++k) {
    EXPECT_GE(rows[k], cols[k]) << "HessianStructure must give the lower triangle";
    H(rows[k], cols[k]) += values[k];
    if (rows[k] != cols[k]) H(cols[k], rows[k]) += values[k];
  }
  return H;
}

// The gradient of the Lagrangian at `x` from the exact cost gradient and
// Jacobian.
inline Eigen::VectorXd LagrangianGradient(SegmentTranscription* nlp, const std::vector<double>& x, double sigma,
                                          const std::vector<double>& lambda) {
  const int n = nlp->num_vars();
  std::vector<int> jr(nlp->jacobian_nonzeros()), jc(nlp->jacobian_nonzeros());
  std::vector<double> jv(nlp->jacobian_nonzeros()), grad(n);
  nlp->JacobianStructure(jr.data(), jc.data());
  nlp->JacobianValues(x.data(), jv.data());
  nlp->CostGradient(x.data(), grad.data());
  Eigen::VectorXd g = sigma * Eigen::Map<Eigen::VectorXd>(grad.data(), n);
  for (size_t k = 0; k < jv.size(); ++k) g[jc[k]] += lambda[jr[k]] * jv[k];
  return g;
}

// Columns `columns` of the Hessian of the Lagrangian against central
// differences of its gradient; `round_off` is an absolute allowance on top
// of the relative tolerance.
inline void ExpectHessianColumnsMatchDifferences(SegmentTranscription* nlp, const std::vector<double>& x,
                                                 double sigma, const std::vector<double>& lambda,
                                                 const std::vector<int>& columns, double round_off,
                                                 const std::string& what) {
  const Eigen::MatrixXd H = DenseHessian(nlp, x, sigma, lambda);
  for (int v : columns) {
    std::vector<double> xp = x, xm = x;
    xp[v] += kFdStep;
    xm[v] -= kFdStep;
    const Eigen::VectorXd fd =
        (LagrangianGradient(nlp, xp, sigma, lambda) - LagrangianGradient(nlp, xm, sigma, lambda)) / (2 * kFdStep);
    for (int r = 0; r < nlp->num_vars(); ++r) {
      ASSERT_NEAR(H(r, v), fd[r], kFdRelTol * (1 + std::abs(fd[r])) + round_off)
          << what << ": H(" << r << ", " << v << "), round-off " << round_off;
    }
  }
}

}  // namespace spatula::test
