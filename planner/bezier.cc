#include "planner/bezier.h"

#include <cmath>

namespace spatula::planner {
namespace {

// Bernstein polynomial of degree n, index k (zero outside 0..n).
double Bernstein(int n, int k, double s) {
  if (k < 0 || k > n) return 0;
  double binom = 1;
  for (int i = 1; i <= k; ++i) binom = binom * (n - k + i) / i;
  return binom * std::pow(s, k) * std::pow(1 - s, n - k);
}

}  // namespace

BernsteinBasis EvaluateBernstein(double s) {
  constexpr int n = kBezierDegree;
  BernsteinBasis out;
  for (int k = 0; k <= n; ++k) {
    out.b[k] = Bernstein(n, k, s);
    out.db[k] = n * (Bernstein(n - 1, k - 1, s) - Bernstein(n - 1, k, s));
    out.ddb[k] = n * (n - 1) *
                 (Bernstein(n - 2, k - 2, s) - 2 * Bernstein(n - 2, k - 1, s) +
                  Bernstein(n - 2, k, s));
  }
  return out;
}

}  // namespace spatula::planner
