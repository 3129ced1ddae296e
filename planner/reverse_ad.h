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
/// acc += s * w for a plain number s; overloads may fuse it.
template <typename V>
inline void AddScaled(double s, const V& w, V* acc) {
  *acc += s * w;
}
inline void AddScaled(double s, const double& w, double* acc) { *acc += s * w; }
/// The plain number of a value whose derivative parts are zero (a constant).
inline double ConstantPart(double v) { return v; }

template <typename V>
class Tape {
 public:
  /// One elementary operation: up to two parents with local partials. Most
  /// partials are plain numbers (sums, differences, products with a
  /// constant): they are kept as doubles, and only the others as full values
  /// of V, in a side store. With V = Jet1<18> this keeps an entry at 32 bytes
  /// instead of 312; the sweep was bound by reading the tape.
  struct Entry {
    int a = -1, b = -1;
    int partials = -1;  ///< index of (da, db) in the side store, or -1: da_s, db_s
    double da_s = 0, db_s = 0;
  };

  void Reserve(int n) { entries_.reserve(n); }
  void Clear() {
    entries_.clear();
    partials_.clear();
  }
  int size() const { return static_cast<int>(entries_.size()); }
  /// An operation with general partials (values of V).
  int Push(int a, const V& da, int b, const V& db) {
    entries_.push_back(Entry{a, b, static_cast<int>(partials_.size()), 0.0, 0.0});
    partials_.push_back(da);
    partials_.push_back(db);
    return static_cast<int>(entries_.size()) - 1;
  }
  /// An operation whose partials are plain numbers.
  int PushLinear(int a, double da, int b, double db) {
    entries_.push_back(Entry{a, b, -1, da, db});
    return static_cast<int>(entries_.size()) - 1;
  }
  /// Propagates `adjoint` (one per entry, the outputs' seeded) to the inputs.
  void Reverse(std::vector<V>* adjoint) const {
    SPATULA_DEMAND(static_cast<int>(adjoint->size()) == size());
    V* adj = adjoint->data();
    for (int k = size() - 1; k >= 0; --k) {
      const Entry& e = entries_[k];
      const V& w = adj[k];
      if (e.partials < 0) {
        if (e.a >= 0) AddScaled(e.da_s, w, &adj[e.a]);
        if (e.b >= 0) AddScaled(e.db_s, w, &adj[e.b]);
      } else {
        if (e.a >= 0) AddProduct(partials_[e.partials], w, &adj[e.a]);
        if (e.b >= 0) AddProduct(partials_[e.partials + 1], w, &adj[e.b]);
      }
    }
  }

 private:
  std::vector<Entry> entries_;
  std::vector<V> partials_;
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
  static Rev Input(const V& value) { return Rev(value, g_active_tape<V>->PushLinear(-1, 0.0, -1, 0.0)); }
  /// Result of a unary operation with partial d.
  static Rev Unary(const V& value, const Rev& x, const V& d) {
    if (x.id < 0) return Rev(value, -1);
    return Rev(value, g_active_tape<V>->Push(x.id, d, -1, V(0.0)));
  }
  /// Result of a unary operation with a plain-number partial d.
  static Rev UnaryLinear(const V& value, const Rev& x, double d) {
    if (x.id < 0) return Rev(value, -1);
    return Rev(value, g_active_tape<V>->PushLinear(x.id, d, -1, 0.0));
  }
  static Rev Binary(const V& value, const Rev& x, const V& dx, const Rev& y, const V& dy) {
    if (x.id < 0 && y.id < 0) return Rev(value, -1);
    return Rev(value, g_active_tape<V>->Push(x.id, dx, y.id, dy));
  }
  static Rev BinaryLinear(const V& value, const Rev& x, double dx, const Rev& y, double dy) {
    if (x.id < 0 && y.id < 0) return Rev(value, -1);
    return Rev(value, g_active_tape<V>->PushLinear(x.id, dx, y.id, dy));
  }

  // x times the constant c.
  static Rev TimesConstant(const Rev& x, double c) {
    if (c == 0) return Rev(0.0);
    if (c == 1) return x;
    return UnaryLinear(x.v * c, x, c);
  }

  Rev& operator+=(const Rev& b) { return *this = *this + b; }
  Rev& operator-=(const Rev& b) { return *this = *this - b; }
  Rev& operator*=(const Rev& b) { return *this = *this * b; }
  Rev& operator/=(const Rev& b) { return *this = *this / b; }

  // A value with id -1 depends on constants only, so its derivative parts are
  // zero: the partial it gives the other operand is a plain number. Exact
  // zeros and ones among such constants (the structural zeros of rotation
  // matrices and inertias) record nothing: x * 0 is the constant 0, x * 1 and
  // x + 0 are x itself. So x * 0 is 0 even for an infinite or NaN x; the
  // planner's rows are finite wherever Ipopt evaluates them.
  static bool IsConstant(const Rev& x, double c) { return x.id < 0 && ConstantPart(x.v) == c; }
  friend Rev operator+(const Rev& a, const Rev& b) {
    if (IsConstant(a, 0.0)) return b;
    if (IsConstant(b, 0.0)) return a;
    return BinaryLinear(a.v + b.v, a, 1.0, b, 1.0);
  }
  friend Rev operator-(const Rev& a, const Rev& b) {
    if (IsConstant(b, 0.0)) return a;
    return BinaryLinear(a.v - b.v, a, 1.0, b, -1.0);
  }
  friend Rev operator*(const Rev& a, const Rev& b) {
    if (a.id < 0) return TimesConstant(b, ConstantPart(a.v));
    if (b.id < 0) return TimesConstant(a, ConstantPart(b.v));
    return Binary(a.v * b.v, a, b.v, b, a.v);
  }
  friend Rev operator/(const Rev& a, const Rev& b) {
    const V inv = 1.0 / b.v;
    const V q = a.v * inv;
    if (b.id < 0) return UnaryLinear(q, a, ConstantPart(inv));
    return Binary(q, a, inv, b, -(q * inv));
  }
  friend Rev operator-(const Rev& a) { return UnaryLinear(-a.v, a, -1.0); }
  friend Rev operator+(const Rev& a, double b) { return b == 0 ? a : UnaryLinear(a.v + b, a, 1.0); }
  friend Rev operator+(double b, const Rev& a) { return b == 0 ? a : UnaryLinear(a.v + b, a, 1.0); }
  friend Rev operator-(const Rev& a, double b) { return b == 0 ? a : UnaryLinear(a.v - b, a, 1.0); }
  friend Rev operator-(double b, const Rev& a) { return UnaryLinear(b - a.v, a, -1.0); }
  friend Rev operator*(const Rev& a, double b) { return TimesConstant(a, b); }
  friend Rev operator*(double b, const Rev& a) { return TimesConstant(a, b); }
  friend Rev operator/(const Rev& a, double b) { return UnaryLinear(a.v * (1.0 / b), a, 1.0 / b); }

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
