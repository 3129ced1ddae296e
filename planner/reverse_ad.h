#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "common/demand.h"

namespace spatula::planner {

/// A tape for reverse-mode automatic differentiation over a value type V.
/// With V = Jet1<N> (forward tangents) a reverse sweep gives forward-over-
/// reverse second derivatives: seeding the adjoints of some outputs with
/// weights lambda, the adjoint of input i ends as a Jet1 whose value is
/// d(lambda^T f)/dx_i and whose gradient is row i of the Hessian of lambda^T f.
/// This is how the planner gets the exact Hessian of the Lagrangian at a cost
/// of a few function evaluations, instead of a dense second-order jet.
/// acc += a * b; overloads may fuse it (Jet1 does, without a temporary).
template <typename V>
inline void AddProduct(const V& a, const V& b, V* acc) {
  *acc += a * b;
}

template <typename V>
class Tape {
 public:
  /// One elementary operation: up to two parents with local partials.
  struct Entry {
    int a = -1, b = -1;
    V da, db;
  };

  void Reserve(int n) { entries_.reserve(n); }
  void Clear() { entries_.clear(); }
  int size() const { return static_cast<int>(entries_.size()); }
  int Push(int a, const V& da, int b, const V& db) {
    entries_.push_back(Entry{a, b, da, db});
    return static_cast<int>(entries_.size()) - 1;
  }
  /// Propagates `adjoint` (one per entry, the outputs' seeded) to the inputs.
  void Reverse(std::vector<V>* adjoint) const {
    SPATULA_DEMAND(static_cast<int>(adjoint->size()) == size());
    for (int k = size() - 1; k >= 0; --k) {
      const Entry& e = entries_[k];
      const V& w = (*adjoint)[k];
      if (e.a >= 0) AddProduct(e.da, w, &(*adjoint)[e.a]);
      if (e.b >= 0) AddProduct(e.db, w, &(*adjoint)[e.b]);
    }
  }

 private:
  std::vector<Entry> entries_;
};

/// The tape Rev<V> operations record on (one per thread).
template <typename V>
inline thread_local Tape<V>* g_active_tape = nullptr;

/// Makes `tape` the active tape for its lifetime.
template <typename V>
class ScopedTape {
 public:
  explicit ScopedTape(Tape<V>* tape) : previous_(g_active_tape<V>) { g_active_tape<V> = tape; }
  ~ScopedTape() { g_active_tape<V> = previous_; }
  ScopedTape(const ScopedTape&) = delete;
  ScopedTape& operator=(const ScopedTape&) = delete;

 private:
  Tape<V>* previous_;
};

/// A scalar recorded on the active tape: its value (V) and its entry id, or
/// id -1 for constants, which are not recorded.
template <typename V>
struct Rev {
  V v;  // uninitialised by default, like V itself
  int id = -1;

  Rev() {}  // NOLINT(modernize-use-equals-default)
  Rev(double c) : v(c) {}  // NOLINT(runtime/explicit): constants
  Rev(const V& value, int index) : v(value), id(index) {}
  /// An independent variable with value `value` (a Jet1 seeded by the caller).
  static Rev Input(const V& value) { return Rev(value, g_active_tape<V>->Push(-1, V(0.0), -1, V(0.0))); }
  /// Result of a unary operation with partial d.
  static Rev Unary(const V& value, const Rev& x, const V& d) {
    if (x.id < 0) return Rev(value, -1);
    return Rev(value, g_active_tape<V>->Push(x.id, d, -1, V(0.0)));
  }
  static Rev Binary(const V& value, const Rev& x, const V& dx, const Rev& y, const V& dy) {
    if (x.id < 0 && y.id < 0) return Rev(value, -1);
    return Rev(value, g_active_tape<V>->Push(x.id, dx, y.id, dy));
  }

  Rev& operator+=(const Rev& b) { return *this = *this + b; }
  Rev& operator-=(const Rev& b) { return *this = *this - b; }
  Rev& operator*=(const Rev& b) { return *this = *this * b; }
  Rev& operator/=(const Rev& b) { return *this = *this / b; }

  friend Rev operator+(const Rev& a, const Rev& b) { return Binary(a.v + b.v, a, V(1.0), b, V(1.0)); }
  friend Rev operator-(const Rev& a, const Rev& b) { return Binary(a.v - b.v, a, V(1.0), b, V(-1.0)); }
  friend Rev operator*(const Rev& a, const Rev& b) { return Binary(a.v * b.v, a, b.v, b, a.v); }
  friend Rev operator/(const Rev& a, const Rev& b) {
    const V inv = 1.0 / b.v;
    const V q = a.v * inv;
    return Binary(q, a, inv, b, -(q * inv));
  }
  friend Rev operator-(const Rev& a) { return Unary(-a.v, a, V(-1.0)); }
  friend Rev operator+(const Rev& a, double b) { return Unary(a.v + b, a, V(1.0)); }
  friend Rev operator+(double b, const Rev& a) { return Unary(a.v + b, a, V(1.0)); }
  friend Rev operator-(const Rev& a, double b) { return Unary(a.v - b, a, V(1.0)); }
  friend Rev operator-(double b, const Rev& a) { return Unary(b - a.v, a, V(-1.0)); }
  friend Rev operator*(const Rev& a, double b) { return Unary(a.v * b, a, V(b)); }
  friend Rev operator*(double b, const Rev& a) { return Unary(a.v * b, a, V(b)); }
  friend Rev operator/(const Rev& a, double b) { return Unary(a.v * (1.0 / b), a, V(1.0 / b)); }

  friend bool operator<(const Rev& a, const Rev& b) { return a.v < b.v; }
  friend bool operator>(const Rev& a, const Rev& b) { return a.v > b.v; }
  friend bool operator<=(const Rev& a, const Rev& b) { return a.v <= b.v; }
  friend bool operator>=(const Rev& a, const Rev& b) { return a.v >= b.v; }
  friend bool operator==(const Rev& a, const Rev& b) { return a.v == b.v; }
  friend bool operator!=(const Rev& a, const Rev& b) { return a.v != b.v; }

  friend Rev sin(const Rev& x) { return Unary(sin(x.v), x, cos(x.v)); }
  friend Rev cos(const Rev& x) { return Unary(cos(x.v), x, -sin(x.v)); }
  friend Rev sqrt(const Rev& x) {
    const V r = sqrt(x.v);
    return Unary(r, x, 0.5 / r);
  }
  friend Rev abs(const Rev& x) { return x.v < V(0.0) ? -x : x; }
  friend Rev atan2(const Rev& y, const Rev& x) {
    const V r2 = x.v * x.v + y.v * y.v;
    return Binary(atan2(y.v, x.v), y, x.v / r2, x, -(y.v / r2));
  }
};

}  // namespace spatula::planner

namespace Eigen {
template <typename V>
struct NumTraits<spatula::planner::Rev<V>> : NumTraits<double> {
  using Real = spatula::planner::Rev<V>;
  using NonInteger = spatula::planner::Rev<V>;
  using Nested = spatula::planner::Rev<V>;
  using Literal = spatula::planner::Rev<V>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 8,
    AddCost = 16,
    MulCost = 32,
  };
};
}  // namespace Eigen
