#include "planner/reverse_ad.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "planner/jet1.h"

namespace spatula::planner {
namespace {

using Fwd = Jet1<2>;
using R = Rev<Fwd>;

// f(x, y) = x y + 3 x - y / 2 + sin(x) y - (2 - x) / y + 0.5 x x, written with
// every kind of tape entry: sums and differences, products and quotients
// with constants (plain-number partials), and products, quotients and sin of
// two recorded values (full partials).
template <typename T>
T F(const T& x, const T& y) {
  using std::sin;
  const T c = T(2.0);  // a constant: id -1
  return x * y + 3.0 * x - y / 2.0 + sin(x) * y - (c - x) / y + 0.5 * x * x + c * x;
}

// The closed-form gradient and Hessian of F.
void Exact(double x, double y, double g[2], double h[2][2]) {
  g[0] = y + 3 + std::cos(x) * y + 1 / y + x + 2;
  g[1] = x - 0.5 + std::sin(x) + (2 - x) / (y * y);
  h[0][0] = -std::sin(x) * y + 1;
  h[0][1] = h[1][0] = 1 + std::cos(x) - 1 / (y * y);
  h[1][1] = -2 * (2 - x) / (y * y * y);
}

TEST(ReverseAdTest, ForwardOverReverseGivesTheExactGradientAndHessian) {
  const double x0 = 0.7, y0 = 1.3;
  Tape<Fwd> tape;
  ScopedTape<Fwd> scope(&tape);
  const R x = R::Input(Fwd::Variable(x0, 0));
  const R y = R::Input(Fwd::Variable(y0, 1));
  const R f = F(x, y);
  EXPECT_NEAR(f.v.v, F(x0, y0), 1e-14);
  double g[2], h[2][2];
  Exact(x0, y0, g, h);
  // The forward tangents carry the gradient.
  EXPECT_NEAR(f.v.g[0], g[0], 1e-12);
  EXPECT_NEAR(f.v.g[1], g[1], 1e-12);
  // The reverse sweep, seeded with lambda, gives lambda * the gradient in
  // the adjoints' values and lambda * the Hessian rows in their tangents.
  const double lambda = -1.7;
  std::vector<Fwd> adjoint(tape.size(), Fwd(0.0));
  adjoint[f.id] = Fwd(lambda);
  tape.Reverse(&adjoint);
  for (int i = 0; i < 2; ++i) {
    const Fwd& a = adjoint[i == 0 ? x.id : y.id];
    EXPECT_NEAR(a.v, lambda * g[i], 1e-12) << i;
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(a.g[j], lambda * h[i][j], 1e-12) << i << ", " << j;
  }
}

// Operations on constants only are not recorded; the linear ones keep the
// tape's plain-number form, so their count matches the function's structure.
TEST(ReverseAdTest, ConstantsAreNotRecorded) {
  Tape<Fwd> tape;
  ScopedTape<Fwd> scope(&tape);
  const R c = R(2.0) * R(3.0) + 1.0;
  EXPECT_EQ(c.id, -1);
  EXPECT_EQ(tape.size(), 0);
  const R x = R::Input(Fwd::Variable(0.5, 0));
  const R z = c * x + x;  // the input, c x (a constant factor) and the sum
  EXPECT_EQ(tape.size(), 3);
  EXPECT_NEAR(z.v.v, 7.0 * 0.5 + 0.5, 1e-15);
  EXPECT_NEAR(z.v.g[0], 8.0, 1e-15);
}

// Exact constant zeros and ones (the structural zeros of a rotation matrix)
// record nothing, and the derivatives through them stay exact.
TEST(ReverseAdTest, ConstantZerosAndOnesRecordNothing) {
  Tape<Fwd> tape;
  ScopedTape<Fwd> scope(&tape);
  const R x = R::Input(Fwd::Variable(0.5, 0));
  const R y = R::Input(Fwd::Variable(-1.5, 1));
  ASSERT_EQ(tape.size(), 2);
  const R zero = x * R(0.0) + R(0.0) * y + 0.0 * x;
  EXPECT_EQ(zero.id, -1);
  EXPECT_EQ(zero.v.v, 0.0);
  EXPECT_EQ(tape.size(), 2);
  const R same = (R(1.0) * x) * 1.0 + R(0.0) - 0.0 + 0.0;
  EXPECT_EQ(same.id, x.id);
  EXPECT_EQ(tape.size(), 2);
  // A 2x2 rotation-like product with a constant matrix holding zeros and
  // ones: f = (1 x + 0 y) * (0 x + 1 y) = x y needs only the product entry.
  const R f = (R(1.0) * x + R(0.0) * y) * (R(0.0) * x + R(1.0) * y);
  EXPECT_EQ(tape.size(), 3);
  EXPECT_NEAR(f.v.v, -0.75, 1e-15);
  EXPECT_NEAR(f.v.g[0], -1.5, 1e-15);
  EXPECT_NEAR(f.v.g[1], 0.5, 1e-15);
  std::vector<Fwd> adjoint(tape.size(), Fwd(0.0));
  adjoint[f.id] = Fwd(1.0);
  tape.Reverse(&adjoint);
  EXPECT_NEAR(adjoint[x.id].g[1], 1.0, 1e-15);  // d2f / dx dy
  EXPECT_NEAR(adjoint[x.id].g[0], 0.0, 1e-15);
  // A constant other than 0 or 1 is still a plain-number entry.
  const R scaled = x * R(2.5);
  EXPECT_EQ(tape.size(), 4);
  EXPECT_NEAR(scaled.v.g[0], 2.5, 1e-15);
}

}  // namespace
}  // namespace spatula::planner
