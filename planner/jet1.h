#pragma once

#include <cmath>

#include <Eigen/Core>

namespace spatula::planner {

/// First-order forward-mode automatic differentiation: a value and its
/// gradient with respect to N variables (fixed size, no heap). A lean
/// alternative to Eigen's AutoDiffScalar, whose expression templates cost the
/// planner a factor of several in its inner loop.
template <int N>
struct Jet1 {
  using Grad = Eigen::Matrix<double, N, 1>;
  double v;
  Grad g;

  /// Uninitialised, like a double: Eigen default-constructs every scalar of
  /// a matrix before assigning it, and zeroing 19 doubles each time showed up
  /// at 6 % of a plan's profile. Every use assigns before reading.
  Jet1() {}  // NOLINT(modernize-use-equals-default)
  Jet1(double value) : v(value), g(Grad::Zero()) {}  // NOLINT(runtime/explicit): constants
  /// From a gradient expression, evaluated straight into g (no temporary).
  template <typename Derived>
  Jet1(double value, const Eigen::MatrixBase<Derived>& grad) : v(value), g(grad) {}
  static Jet1 Variable(double value, int index) {
    Jet1 x(value);
    x.g[index] = 1;
    return x;
  }
  Jet1& operator+=(const Jet1& b) { v += b.v; g += b.g; return *this; }
  Jet1& operator-=(const Jet1& b) { v -= b.v; g -= b.g; return *this; }
  Jet1& operator*=(const Jet1& b) { g = v * b.g + b.v * g; v *= b.v; return *this; }
  Jet1& operator/=(const Jet1& b) { *this = *this * (1.0 / b); return *this; }
  friend Jet1 operator/(double s, const Jet1& b) {
    const double inv = 1.0 / b.v;
    return Jet1(s * inv, (-s * inv * inv) * b.g);
  }
};

template <int N>
Jet1<N> operator+(Jet1<N> a, const Jet1<N>& b) { return a += b; }
template <int N>
Jet1<N> operator-(Jet1<N> a, const Jet1<N>& b) { return a -= b; }
template <int N>
Jet1<N> operator-(const Jet1<N>& a) { return Jet1<N>(-a.v, -a.g); }
template <int N>
Jet1<N> operator*(const Jet1<N>& a, const Jet1<N>& b) { return Jet1<N>(a.v * b.v, a.v * b.g + b.v * a.g); }
template <int N>
Jet1<N> operator/(const Jet1<N>& a, const Jet1<N>& b) {
  const double inv = 1.0 / b.v;
  return Jet1<N>(a.v * inv, inv * a.g - (a.v * inv * inv) * b.g);
}
template <int N>
Jet1<N> operator+(Jet1<N> a, double b) { a.v += b; return a; }
template <int N>
Jet1<N> operator+(double b, Jet1<N> a) { a.v += b; return a; }
template <int N>
Jet1<N> operator-(Jet1<N> a, double b) { a.v -= b; return a; }
template <int N>
Jet1<N> operator-(double b, const Jet1<N>& a) { return Jet1<N>(b - a.v, -a.g); }
template <int N>
Jet1<N> operator*(const Jet1<N>& a, double b) { return Jet1<N>(a.v * b, b * a.g); }
template <int N>
Jet1<N> operator*(double b, const Jet1<N>& a) { return Jet1<N>(a.v * b, b * a.g); }
template <int N>
Jet1<N> operator/(const Jet1<N>& a, double b) { return a * (1.0 / b); }

/// acc += a * b without a temporary (the reverse sweep's inner loop).
template <int N>
inline void AddProduct(const Jet1<N>& a, const Jet1<N>& b, Jet1<N>* acc) {
  acc->v += a.v * b.v;
  acc->g += a.v * b.g + b.v * a.g;
}

/// acc += s * w for a plain number s, without a temporary.
template <int N>
inline void AddScaled(double s, const Jet1<N>& w, Jet1<N>* acc) {
  acc->v += s * w.v;
  acc->g += s * w.g;
}
/// The value of a jet whose gradient is zero (a constant).
template <int N>
inline double ConstantPart(const Jet1<N>& x) { return x.v; }

template <int N>
bool operator<(const Jet1<N>& a, const Jet1<N>& b) { return a.v < b.v; }
template <int N>
bool operator>(const Jet1<N>& a, const Jet1<N>& b) { return a.v > b.v; }
template <int N>
bool operator<=(const Jet1<N>& a, const Jet1<N>& b) { return a.v <= b.v; }
template <int N>
bool operator>=(const Jet1<N>& a, const Jet1<N>& b) { return a.v >= b.v; }
template <int N>
bool operator==(const Jet1<N>& a, const Jet1<N>& b) { return a.v == b.v; }
template <int N>
bool operator!=(const Jet1<N>& a, const Jet1<N>& b) { return a.v != b.v; }

template <int N>
Jet1<N> sin(const Jet1<N>& x) { return Jet1<N>(std::sin(x.v), std::cos(x.v) * x.g); }
template <int N>
Jet1<N> cos(const Jet1<N>& x) { return Jet1<N>(std::cos(x.v), -std::sin(x.v) * x.g); }
template <int N>
Jet1<N> sqrt(const Jet1<N>& x) {
  const double r = std::sqrt(x.v);
  return Jet1<N>(r, (0.5 / r) * x.g);
}
template <int N>
Jet1<N> abs(const Jet1<N>& x) { return x.v < 0 ? -x : x; }
template <int N>
Jet1<N> atan2(const Jet1<N>& y, const Jet1<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  return Jet1<N>(std::atan2(y.v, x.v), (x.v / r2) * y.g - (y.v / r2) * x.g);
}

}  // namespace spatula::planner

namespace Eigen {
template <int N>
struct NumTraits<spatula::planner::Jet1<N>> : NumTraits<double> {
  using Real = spatula::planner::Jet1<N>;
  using NonInteger = spatula::planner::Jet1<N>;
  using Nested = spatula::planner::Jet1<N>;
  using Literal = spatula::planner::Jet1<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = N + 1,
    AddCost = N + 1,
    MulCost = 2 * N + 1,
  };
};
}  // namespace Eigen
