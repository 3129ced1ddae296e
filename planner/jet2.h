#pragma once

#include <cmath>

#include <Eigen/Core>

namespace spatula::planner {

/// Second-order forward-mode automatic differentiation: a value with its
/// gradient and Hessian with respect to N variables. The Hessian is stored
/// packed (lower triangle, row by row: entry (i, j), i >= j, at i (i+1)/2 + j).
/// The planner evaluates every nonlinear node function with Jet2<18> to get
/// exact Jacobians and exact Hessians of the Lagrangian for Ipopt.
template <int N>
struct Jet2 {
  static constexpr int kNumVars = N;
  static constexpr int kPacked = N * (N + 1) / 2;
  using Grad = Eigen::Matrix<double, N, 1>;
  using Hess = Eigen::Matrix<double, kPacked, 1>;

  double v = 0;
  Grad g = Grad::Zero();
  Hess h = Hess::Zero();

  Jet2() = default;
  /// A constant (implicit, so that Eigen's cast<> and T(1.0) work).
  Jet2(double value) : v(value) {}  // NOLINT(runtime/explicit)
  /// The independent variable number `index` with value `value`.
  static Jet2 Variable(double value, int index) {
    Jet2 x(value);
    x.g[index] = 1;
    return x;
  }
  static constexpr int Packed(int i, int j) { return i >= j ? i * (i + 1) / 2 + j : j * (j + 1) / 2 + i; }
  double hessian(int i, int j) const { return h[Packed(i, j)]; }

  Jet2& operator+=(const Jet2& b) { v += b.v; g += b.g; h += b.h; return *this; }
  Jet2& operator-=(const Jet2& b) { v -= b.v; g -= b.g; h -= b.h; return *this; }
  Jet2& operator*=(const Jet2& b) { *this = *this * b; return *this; }
  Jet2& operator/=(const Jet2& b) { *this = *this / b; return *this; }

  /// h += s * (a b^T + b a^T) (symmetrised outer product), packed.
  static void AddSymmetricOuter(double s, const Grad& a, const Grad& b, Hess* h) {
    int k = 0;
    for (int i = 0; i < N; ++i) {
      const double ai = s * a[i], bi = s * b[i];
      for (int j = 0; j <= i; ++j, ++k) (*h)[k] += ai * b[j] + bi * a[j];
    }
  }
  /// h += s * a a^T, packed.
  static void AddOuter(double s, const Grad& a, Hess* h) {
    int k = 0;
    for (int i = 0; i < N; ++i) {
      const double ai = s * a[i];
      for (int j = 0; j <= i; ++j, ++k) (*h)[k] += ai * a[j];
    }
  }
  /// f(x) from f(x.v), f'(x.v), f''(x.v) by the chain rule.
  static Jet2 Chain(const Jet2& x, double f, double df, double d2f) {
    Jet2 r(f);
    r.g = df * x.g;
    r.h = df * x.h;
    if (d2f != 0) AddOuter(d2f, x.g, &r.h);
    return r;
  }
};

template <int N>
Jet2<N> operator+(Jet2<N> a, const Jet2<N>& b) { return a += b; }
template <int N>
Jet2<N> operator-(Jet2<N> a, const Jet2<N>& b) { return a -= b; }
template <int N>
Jet2<N> operator-(Jet2<N> a) { a.v = -a.v; a.g = -a.g; a.h = -a.h; return a; }
template <int N>
Jet2<N> operator+(Jet2<N> a, double b) { a.v += b; return a; }
template <int N>
Jet2<N> operator+(double b, Jet2<N> a) { a.v += b; return a; }
template <int N>
Jet2<N> operator-(Jet2<N> a, double b) { a.v -= b; return a; }
template <int N>
Jet2<N> operator-(double b, const Jet2<N>& a) { return -a + b; }
template <int N>
Jet2<N> operator*(Jet2<N> a, double b) { a.v *= b; a.g *= b; a.h *= b; return a; }
template <int N>
Jet2<N> operator*(double b, Jet2<N> a) { return a * b; }
template <int N>
Jet2<N> operator/(Jet2<N> a, double b) { return a * (1.0 / b); }

template <int N>
Jet2<N> operator*(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> r(a.v * b.v);
  r.g = a.v * b.g + b.v * a.g;
  r.h = a.v * b.h + b.v * a.h;
  Jet2<N>::AddSymmetricOuter(1.0, a.g, b.g, &r.h);
  return r;
}

template <int N>
Jet2<N> operator/(const Jet2<N>& a, const Jet2<N>& b) {
  const double inv = 1.0 / b.v;
  // 1/b: f' = -1/b^2, f'' = 2/b^3.
  return a * Jet2<N>::Chain(b, inv, -inv * inv, 2 * inv * inv * inv);
}
template <int N>
Jet2<N> operator/(double a, const Jet2<N>& b) {
  const double inv = 1.0 / b.v;
  return Jet2<N>::Chain(b, a * inv, -a * inv * inv, 2 * a * inv * inv * inv);
}

template <int N>
bool operator<(const Jet2<N>& a, const Jet2<N>& b) { return a.v < b.v; }
template <int N>
bool operator>(const Jet2<N>& a, const Jet2<N>& b) { return a.v > b.v; }
template <int N>
bool operator<=(const Jet2<N>& a, const Jet2<N>& b) { return a.v <= b.v; }
template <int N>
bool operator>=(const Jet2<N>& a, const Jet2<N>& b) { return a.v >= b.v; }
template <int N>
bool operator==(const Jet2<N>& a, const Jet2<N>& b) { return a.v == b.v; }
template <int N>
bool operator!=(const Jet2<N>& a, const Jet2<N>& b) { return a.v != b.v; }

template <int N>
Jet2<N> sin(const Jet2<N>& x) {
  const double s = std::sin(x.v), c = std::cos(x.v);
  return Jet2<N>::Chain(x, s, c, -s);
}
template <int N>
Jet2<N> cos(const Jet2<N>& x) {
  const double s = std::sin(x.v), c = std::cos(x.v);
  return Jet2<N>::Chain(x, c, -s, -c);
}
template <int N>
Jet2<N> sqrt(const Jet2<N>& x) {
  const double r = std::sqrt(x.v);
  return Jet2<N>::Chain(x, r, 0.5 / r, -0.25 / (r * x.v));
}
template <int N>
Jet2<N> abs(const Jet2<N>& x) { return x.v < 0 ? -x : x; }

/// atan2(y, x) with gradient (x dy - y dx) / r^2 and its Hessian.
template <int N>
Jet2<N> atan2(const Jet2<N>& y, const Jet2<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  const double fy = x.v / r2, fx = -y.v / r2;  // partials
  // Second partials of atan2: f_yy = -2xy/r^4, f_xx = 2xy/r^4, f_xy = (y^2-x^2)/r^4.
  const double r4 = r2 * r2;
  const double fyy = -2 * x.v * y.v / r4, fxx = -fyy, fxy = (y.v * y.v - x.v * x.v) / r4;
  Jet2<N> r(std::atan2(y.v, x.v));
  r.g = fy * y.g + fx * x.g;
  r.h = fy * y.h + fx * x.h;
  Jet2<N>::AddOuter(fyy, y.g, &r.h);
  Jet2<N>::AddOuter(fxx, x.g, &r.h);
  Jet2<N>::AddSymmetricOuter(fxy, y.g, x.g, &r.h);
  return r;
}

}  // namespace spatula::planner

namespace Eigen {
template <int N>
struct NumTraits<spatula::planner::Jet2<N>> : NumTraits<double> {
  using Real = spatula::planner::Jet2<N>;
  using NonInteger = spatula::planner::Jet2<N>;
  using Nested = spatula::planner::Jet2<N>;
  using Literal = spatula::planner::Jet2<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = N * (N + 3) / 2,
    AddCost = N * (N + 3) / 2,
    MulCost = 3 * N * (N + 3) / 2,
  };
};
}  // namespace Eigen
