#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "common/demand.h"

// The loops over a row of kDirs doubles, unrolled.
#define SPATULA_TAPE_LOOP _Pragma("GCC unroll 32")

namespace spatula::planner {

/// Rows of kDirs doubles: out = sum c_i x_i, or out += it once `set`. The
/// rows never overlap (a parent's row is never its child's), and saying so
/// (__restrict) is what lets the compiler use packed arithmetic on them.
template <int kDirs>
struct TapeRows {
  static void Set(double* __restrict out, double c, const double* __restrict x) {
    SPATULA_TAPE_LOOP for (int d = 0; d < kDirs; ++d) out[d] = c * x[d];
  }
  static void Set(double* __restrict out, double c, const double* __restrict x, double e,
                  const double* __restrict y) {
    SPATULA_TAPE_LOOP for (int d = 0; d < kDirs; ++d) out[d] = c * x[d] + e * y[d];
  }
  static void Accumulate(double* __restrict out, char* set, double c, const double* __restrict x) {
    if (*set) {
      SPATULA_TAPE_LOOP for (int d = 0; d < kDirs; ++d) out[d] += c * x[d];
    } else {
      Set(out, c, x);
      *set = 1;
    }
  }
  static void Accumulate(double* __restrict out, char* set, double c, const double* __restrict x, double e,
                         const double* __restrict y) {
    if (*set) {
      SPATULA_TAPE_LOOP for (int d = 0; d < kDirs; ++d) out[d] += c * x[d] + e * y[d];
    } else {
      Set(out, c, x, e, y);
      *set = 1;
    }
  }
  static void Accumulate(double* __restrict out, char* set, double c, const double* __restrict x, double e,
                         const double* __restrict y, double f, const double* __restrict z) {
    if (*set) {
      SPATULA_TAPE_LOOP for (int d = 0; d < kDirs; ++d) out[d] += c * x[d] + e * y[d] + f * z[d];
    } else {
      SPATULA_TAPE_LOOP for (int d = 0; d < kDirs; ++d) out[d] = c * x[d] + e * y[d] + f * z[d];
      *set = 1;
    }
  }
};

/// A tape of plain numbers for exact first and second derivatives of a
/// function of kDirs inputs (one collocation node's q, qd, qdd).
///
/// Recording (Taped arithmetic) stores, per elementary operation, its two
/// parents, their partials and, for the nonlinear operations only, the three
/// second partials. The derivatives then come from two tight loops over flat
/// arrays:
/// - Forward(): the tangents dv_k/dx (kDirs per entry): the Jacobian rows.
/// - Reverse(w): forward-over-reverse, the adjoint of sum_r w_r f_r and its
///   tangent, whose rows at the inputs are the Hessian of sum_r w_r f_r.
/// This is the same forward-over-reverse as Rev<Jet1<kDirs>> (reverse_ad.h),
/// with the forward jets computed from the tape instead of carried through
/// every overloaded operation: per node about 2.5x faster, same results to
/// round-off (tested against it).
template <int kDirs>
class HessianTape {
 public:
  struct Entry {
    int a = -1, b = -1;  ///< parents, -1 for none (inputs have none)
    int second = -1;     ///< index of (d2/da2, d2/dadb, d2/db2) in second_, or -1: linear
    double da = 0, db = 0;
  };

  void Clear() {
    entries_.clear();
    second_.clear();
  }
  int size() const { return static_cast<int>(entries_.size()); }
  int Push(int a, double da, int b, double db) {
    entries_.push_back(Entry{a, b, -1, da, db});
    return size() - 1;
  }
  int PushSecond(int a, double da, int b, double db, double daa, double dab, double dbb) {
    entries_.push_back(Entry{a, b, static_cast<int>(second_.size()), da, db});
    second_.push_back(daa);
    second_.push_back(dab);
    second_.push_back(dbb);
    return size() - 1;
  }
  /// An input: its tangent is the unit vector of direction `dir`.
  int PushInput(int dir) {
    entries_.push_back(Entry{-1, -1, -1, static_cast<double>(dir), 0.0});
    return size() - 1;
  }

  /// Tangents of every entry into `tangent` (size() x kDirs, row-major).
  void Forward(std::vector<double>* tangent) const {
    tangent->resize(static_cast<size_t>(size()) * kDirs);
    double* t = tangent->data();
    for (int k = 0; k < size(); ++k) {
      const Entry& e = entries_[k];
      double* tk = t + static_cast<size_t>(k) * kDirs;
      if (e.a < 0) {  // an input
        SPATULA_TAPE_LOOP for (int d = 0; d < kDirs; ++d) tk[d] = 0.0;
        tk[static_cast<int>(e.da)] = 1.0;
        continue;
      }
      const double* ta = t + static_cast<size_t>(e.a) * kDirs;
      if (e.b < 0) {
        Row::Set(tk, e.da, ta);
      } else {
        Row::Set(tk, e.da, ta, e.db, t + static_cast<size_t>(e.b) * kDirs);
      }
    }
  }

  /// From `adjoint` (size() entries, the outputs' weights seeded, the rest
  /// zero) and the tangents of Forward(): propagates the adjoints to the
  /// inputs, and their tangents into `adjoint_tangent` (size() x kDirs). At
  /// input entry k, adjoint_tangent row k is row dir(k) of the Hessian; rows
  /// of entries nothing flowed back to are left unset (`touched` says which
  /// were set: entries no output depends on have none).
  void Reverse(const std::vector<double>& tangent, std::vector<double>* adjoint,
               std::vector<double>* adjoint_tangent, std::vector<char>* touched) const {
    SPATULA_DEMAND(static_cast<int>(adjoint->size()) == size());
    SPATULA_DEMAND(tangent.size() == static_cast<size_t>(size()) * kDirs);
    // A row is written whole the first time something flows into it and
    // added to after: zeroing the whole array first cost a fifth of a sweep.
    adjoint_tangent->resize(static_cast<size_t>(size()) * kDirs);
    touched->assign(size(), 0);
    double* w = adjoint->data();
    double* wt = adjoint_tangent->data();
    char* set = touched->data();
    const double* t = tangent.data();
    for (int k = size() - 1; k >= 0; --k) {
      const Entry& e = entries_[k];
      if (e.a < 0) continue;
      const double wk = w[k];
      const bool has_tangent = set[k] != 0;
      if (!has_tangent && wk == 0.0) continue;  // nothing flows through k
      const double* wtk = wt + static_cast<size_t>(k) * kDirs;
      const double da = e.da, db = e.db;
      double* row_a = wt + static_cast<size_t>(e.a) * kDirs;
      double* row_b = e.b >= 0 ? wt + static_cast<size_t>(e.b) * kDirs : nullptr;
      w[e.a] += da * wk;
      if (e.b >= 0) w[e.b] += db * wk;
      if (e.second < 0 || wk == 0.0) {
        if (!has_tangent) continue;
        Row::Accumulate(row_a, &set[e.a], da, wtk);
        if (e.b >= 0) Row::Accumulate(row_b, &set[e.b], db, wtk);
        continue;
      }
      const double* s = second_.data() + e.second;
      const double* ta = t + static_cast<size_t>(e.a) * kDirs;
      const double waa = wk * s[0];
      if (e.b < 0) {
        if (has_tangent) {
          Row::Accumulate(row_a, &set[e.a], da, wtk, waa, ta);
        } else {
          Row::Accumulate(row_a, &set[e.a], waa, ta);
        }
        continue;
      }
      const double* tb = t + static_cast<size_t>(e.b) * kDirs;
      const double wab = wk * s[1], wbb = wk * s[2];
      if (s[0] == 0.0 && s[2] == 0.0) {  // a product a b: no second partials in a or b alone
        if (has_tangent) {
          Row::Accumulate(row_a, &set[e.a], da, wtk, wab, tb);
          Row::Accumulate(row_b, &set[e.b], db, wtk, wab, ta);
        } else {
          Row::Accumulate(row_a, &set[e.a], wab, tb);
          Row::Accumulate(row_b, &set[e.b], wab, ta);
        }
        continue;
      }
      if (has_tangent) {
        Row::Accumulate(row_a, &set[e.a], da, wtk, waa, ta, wab, tb);
        Row::Accumulate(row_b, &set[e.b], db, wtk, wab, ta, wbb, tb);
      } else {
        Row::Accumulate(row_a, &set[e.a], waa, ta, wab, tb);
        Row::Accumulate(row_b, &set[e.b], wab, ta, wbb, tb);
      }
    }
  }

 private:
  using Row = TapeRows<kDirs>;

  std::vector<Entry> entries_;
  std::vector<double> second_;
};

/// The tape Taped operations record on (one per thread).
template <int kDirs>
inline thread_local HessianTape<kDirs>* g_hessian_tape = nullptr;

/// Makes `tape` the active tape for its lifetime.
template <int kDirs>
class ScopedHessianTape {
 public:
  explicit ScopedHessianTape(HessianTape<kDirs>* tape) : previous_(g_hessian_tape<kDirs>) {
    g_hessian_tape<kDirs> = tape;
  }
  ~ScopedHessianTape() { g_hessian_tape<kDirs> = previous_; }
  ScopedHessianTape(const ScopedHessianTape&) = delete;
  ScopedHessianTape& operator=(const ScopedHessianTape&) = delete;

 private:
  HessianTape<kDirs>* previous_;
};

/// A scalar recorded on the active HessianTape: its value and its entry, or
/// id -1 for constants, which are not recorded. As with Rev (reverse_ad.h),
/// exact zeros and ones among constants record nothing: x * 0 is the
/// constant 0, x * 1 and x + 0 are x.
template <int kDirs>
struct Taped {
  double v;  // uninitialised by default, like a double
  int id = -1;

  Taped() {}  // NOLINT(modernize-use-equals-default)
  Taped(double c) : v(c) {}  // NOLINT(runtime/explicit): constants
  Taped(double value, int index) : v(value), id(index) {}
  /// The input for tangent direction `dir`, with value `value`.
  static Taped Input(double value, int dir) { return Taped(value, Tape()->PushInput(dir)); }

  static HessianTape<kDirs>* Tape() { return g_hessian_tape<kDirs>; }
  static Taped Linear(double value, const Taped& x, double dx, const Taped& y, double dy) {
    if (x.id < 0 && y.id < 0) return Taped(value);
    if (x.id < 0) return Taped(value, Tape()->Push(y.id, dy, -1, 0.0));
    if (y.id < 0) return Taped(value, Tape()->Push(x.id, dx, -1, 0.0));
    return Taped(value, Tape()->Push(x.id, dx, y.id, dy));
  }
  static Taped Unary(double value, const Taped& x, double dx) {
    if (x.id < 0) return Taped(value);
    return Taped(value, Tape()->Push(x.id, dx, -1, 0.0));
  }
  static Taped Unary2(double value, const Taped& x, double dx, double dxx) {
    if (x.id < 0) return Taped(value);
    return Taped(value, Tape()->PushSecond(x.id, dx, -1, 0.0, dxx, 0.0, 0.0));
  }
  // Both operands recorded (the caller checks).
  static Taped Binary2(double value, const Taped& x, double dx, const Taped& y, double dy, double dxx,
                       double dxy, double dyy) {
    return Taped(value, Tape()->PushSecond(x.id, dx, y.id, dy, dxx, dxy, dyy));
  }
  static Taped TimesConstant(const Taped& x, double c) {
    if (c == 0) return Taped(0.0);
    if (c == 1) return x;
    return Unary(x.v * c, x, c);
  }

  Taped& operator+=(const Taped& b) { return *this = *this + b; }
  Taped& operator-=(const Taped& b) { return *this = *this - b; }
  Taped& operator*=(const Taped& b) { return *this = *this * b; }
  Taped& operator/=(const Taped& b) { return *this = *this / b; }

  static bool IsConstant(const Taped& x, double c) { return x.id < 0 && x.v == c; }
  friend Taped operator+(const Taped& a, const Taped& b) {
    if (IsConstant(a, 0.0)) return b;
    if (IsConstant(b, 0.0)) return a;
    return Linear(a.v + b.v, a, 1.0, b, 1.0);
  }
  friend Taped operator-(const Taped& a, const Taped& b) {
    if (IsConstant(b, 0.0)) return a;
    return Linear(a.v - b.v, a, 1.0, b, -1.0);
  }
  friend Taped operator*(const Taped& a, const Taped& b) {
    if (a.id < 0) return TimesConstant(b, a.v);
    if (b.id < 0) return TimesConstant(a, b.v);
    if (a.id == b.id) return Unary2(a.v * a.v, a, 2 * a.v, 2.0);  // a^2: one parent
    return Binary2(a.v * b.v, a, b.v, b, a.v, 0.0, 1.0, 0.0);
  }
  friend Taped operator/(const Taped& a, const Taped& b) {
    const double inv = 1.0 / b.v;
    const double q = a.v * inv;
    if (b.id < 0) return Unary(q, a, inv);
    if (a.id < 0) return Unary2(q, b, -q * inv, 2 * q * inv * inv);  // c / b
    if (a.id == b.id) return Taped(1.0);
    return Binary2(q, a, inv, b, -q * inv, 0.0, -inv * inv, 2 * q * inv * inv);
  }
  friend Taped operator-(const Taped& a) { return Unary(-a.v, a, -1.0); }
  friend Taped operator+(const Taped& a, double b) { return b == 0 ? a : Unary(a.v + b, a, 1.0); }
  friend Taped operator+(double b, const Taped& a) { return b == 0 ? a : Unary(a.v + b, a, 1.0); }
  friend Taped operator-(const Taped& a, double b) { return b == 0 ? a : Unary(a.v - b, a, 1.0); }
  friend Taped operator-(double b, const Taped& a) { return Unary(b - a.v, a, -1.0); }
  friend Taped operator*(const Taped& a, double b) { return TimesConstant(a, b); }
  friend Taped operator*(double b, const Taped& a) { return TimesConstant(a, b); }
  friend Taped operator/(const Taped& a, double b) { return Unary(a.v * (1.0 / b), a, 1.0 / b); }

  friend bool operator<(const Taped& a, const Taped& b) { return a.v < b.v; }
  friend bool operator>(const Taped& a, const Taped& b) { return a.v > b.v; }
  friend bool operator<=(const Taped& a, const Taped& b) { return a.v <= b.v; }
  friend bool operator>=(const Taped& a, const Taped& b) { return a.v >= b.v; }
  friend bool operator==(const Taped& a, const Taped& b) { return a.v == b.v; }
  friend bool operator!=(const Taped& a, const Taped& b) { return a.v != b.v; }

  friend Taped sin(const Taped& x) {
    const double s = std::sin(x.v), c = std::cos(x.v);
    return Unary2(s, x, c, -s);
  }
  friend Taped cos(const Taped& x) {
    const double s = std::sin(x.v), c = std::cos(x.v);
    return Unary2(c, x, -s, -c);
  }
  friend Taped sqrt(const Taped& x) {
    const double r = std::sqrt(x.v);
    return Unary2(r, x, 0.5 / r, -0.25 / (r * x.v));
  }
  friend Taped abs(const Taped& x) { return x.v < 0 ? -x : x; }
  friend Taped atan2(const Taped& y, const Taped& x) {
    const double r2 = x.v * x.v + y.v * y.v, r4 = r2 * r2;
    const double value = std::atan2(y.v, x.v);
    const double dy = x.v / r2, dx = -y.v / r2;
    const double dyy = -2 * x.v * y.v / r4, dyx = (y.v * y.v - x.v * x.v) / r4, dxx = 2 * x.v * y.v / r4;
    if (x.id < 0) return Unary2(value, y, dy, dyy);
    if (y.id < 0) return Unary2(value, x, dx, dxx);
    if (x.id == y.id) {
      // atan2(z, z): constant pi/4 or -3pi/4 where defined.
      return Taped(value);
    }
    return Binary2(value, y, dy, x, dx, dyy, dyx, dxx);
  }
};

}  // namespace spatula::planner

namespace Eigen {
template <int kDirs>
struct NumTraits<spatula::planner::Taped<kDirs>> : NumTraits<double> {
  using Real = spatula::planner::Taped<kDirs>;
  using NonInteger = spatula::planner::Taped<kDirs>;
  using Nested = spatula::planner::Taped<kDirs>;
  using Literal = spatula::planner::Taped<kDirs>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 4,
    MulCost = 8,
  };
};
}  // namespace Eigen
