#pragma once

#include <cmath>

#include <Eigen/Core>

// Unrolled: the compiler's own loops over 18 doubles were 5 % slower than
// Eigen's unrolled kernels.
#define SPATULA_JET_LOOP _Pragma("GCC unroll 32")

namespace spatula::planner {

/// First-order forward-mode automatic differentiation: a value and its
/// gradient with respect to N variables (fixed size, no heap). A lean
/// alternative to Eigen's AutoDiffScalar, whose expression templates cost the
/// planner a factor of several in its inner loop.
///
/// The gradient is a plain array and every operation a loop over it: the
/// compiler inlines and vectorises those, and a jet copies as the 19 doubles
/// it is. With an Eigen vector instead, its assignment and copy loops stayed
/// out-of-line calls, 11 % of a plan's profile.
template <int N>
struct Jet1 {
  using Grad = Eigen::Matrix<double, N, 1>;
  double v;
  double g[N];

  /// Uninitialised, like a double: Eigen default-constructs every scalar of
  /// a matrix before assigning it, and zeroing 19 doubles each time showed up
  /// at 6 % of a plan's profile. Every use assigns before reading.
  Jet1() {}  // NOLINT(modernize-use-equals-default)
  Jet1(double value) : v(value) {  // NOLINT(runtime/explicit): constants
    SPATULA_JET_LOOP for (int k = 0; k < N; ++k) g[k] = 0.0;
  }
  /// From a gradient expression.
  template <typename Derived>
  Jet1(double value, const Eigen::MatrixBase<Derived>& grad) : v(value) {
    Eigen::Map<Grad> out(g);
    out = grad;
  }
  static Jet1 Variable(double value, int index) {
    Jet1 x(value);
    x.g[index] = 1;
    return x;
  }
  /// The gradient as an Eigen vector.
  Eigen::Map<const Grad> grad() const { return Eigen::Map<const Grad>(g); }
  /// sa * a + sb * b, elementwise on the gradients (the value is the caller's).
  static Jet1 Combine(double value, double sa, const Jet1& a, double sb, const Jet1& b) {
    Jet1 r;
    r.v = value;
    SPATULA_JET_LOOP for (int k = 0; k < N; ++k) r.g[k] = sa * a.g[k] + sb * b.g[k];
    return r;
  }
  /// value, s * a's gradient.
  static Jet1 Scaled(double value, double s, const Jet1& a) {
    Jet1 r;
    r.v = value;
    SPATULA_JET_LOOP for (int k = 0; k < N; ++k) r.g[k] = s * a.g[k];
    return r;
  }
  Jet1& operator+=(const Jet1& b) {
    v += b.v;
    SPATULA_JET_LOOP for (int k = 0; k < N; ++k) g[k] += b.g[k];
    return *this;
  }
  Jet1& operator-=(const Jet1& b) {
    v -= b.v;
    SPATULA_JET_LOOP for (int k = 0; k < N; ++k) g[k] -= b.g[k];
    return *this;
  }
  Jet1& operator*=(const Jet1& b) {
    SPATULA_JET_LOOP for (int k = 0; k < N; ++k) g[k] = v * b.g[k] + b.v * g[k];
    v *= b.v;
    return *this;
  }
  Jet1& operator/=(const Jet1& b) { *this = *this * (1.0 / b); return *this; }
  friend Jet1 operator/(double s, const Jet1& b) {
    const double inv = 1.0 / b.v;
    return Scaled(s * inv, -s * inv * inv, b);
  }
};

template <int N>
Jet1<N> operator+(Jet1<N> a, const Jet1<N>& b) { return a += b; }
template <int N>
Jet1<N> operator-(Jet1<N> a, const Jet1<N>& b) { return a -= b; }
template <int N>
Jet1<N> operator-(const Jet1<N>& a) { return Jet1<N>::Scaled(-a.v, -1.0, a); }
template <int N>
Jet1<N> operator*(const Jet1<N>& a, const Jet1<N>& b) { return Jet1<N>::Combine(a.v * b.v, b.v, a, a.v, b); }
template <int N>
Jet1<N> operator/(const Jet1<N>& a, const Jet1<N>& b) {
  const double inv = 1.0 / b.v;
  return Jet1<N>::Combine(a.v * inv, inv, a, -(a.v * inv * inv), b);
}
template <int N>
Jet1<N> operator+(Jet1<N> a, double b) { a.v += b; return a; }
template <int N>
Jet1<N> operator+(double b, Jet1<N> a) { a.v += b; return a; }
template <int N>
Jet1<N> operator-(Jet1<N> a, double b) { a.v -= b; return a; }
template <int N>
Jet1<N> operator-(double b, const Jet1<N>& a) { return Jet1<N>::Scaled(b - a.v, -1.0, a); }
template <int N>
Jet1<N> operator*(const Jet1<N>& a, double b) { return Jet1<N>::Scaled(a.v * b, b, a); }
template <int N>
Jet1<N> operator*(double b, const Jet1<N>& a) { return Jet1<N>::Scaled(a.v * b, b, a); }
template <int N>
Jet1<N> operator/(const Jet1<N>& a, double b) { return a * (1.0 / b); }

/// acc += a * b without a temporary (the reverse sweep's inner loop).
template <int N>
inline void AddProduct(const Jet1<N>& a, const Jet1<N>& b, Jet1<N>* acc) {
  acc->v += a.v * b.v;
  SPATULA_JET_LOOP for (int k = 0; k < N; ++k) acc->g[k] += a.v * b.g[k] + b.v * a.g[k];
}

/// acc += s * w for a plain number s, without a temporary.
template <int N>
inline void AddScaled(double s, const Jet1<N>& w, Jet1<N>* acc) {
  acc->v += s * w.v;
  SPATULA_JET_LOOP for (int k = 0; k < N; ++k) acc->g[k] += s * w.g[k];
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
Jet1<N> sin(const Jet1<N>& x) { return Jet1<N>::Scaled(std::sin(x.v), std::cos(x.v), x); }
template <int N>
Jet1<N> cos(const Jet1<N>& x) { return Jet1<N>::Scaled(std::cos(x.v), -std::sin(x.v), x); }
template <int N>
Jet1<N> sqrt(const Jet1<N>& x) {
  const double r = std::sqrt(x.v);
  return Jet1<N>::Scaled(r, 0.5 / r, x);
}
template <int N>
Jet1<N> abs(const Jet1<N>& x) { return x.v < 0 ? -x : x; }
template <int N>
Jet1<N> atan2(const Jet1<N>& y, const Jet1<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  return Jet1<N>::Combine(std::atan2(y.v, x.v), x.v / r2, y, -(y.v / r2), x);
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
