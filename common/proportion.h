#pragma once

#include <string>

namespace spatula {

/// The normal quantile of a two-sided 95 % interval, z = Phi^-1(0.975).
inline constexpr double kZ95 = 1.959963984540054;

/// A success rate k/n with its Wilson score interval (Wilson 1927): the
/// rates p whose normal test |k/n - p| <= z sqrt(p (1 - p) / n) accepts.
/// Unlike the Wald interval it stays inside [0, 1] and is not empty at
/// k = 0 or k = n (10 of 10 is consistent with a true rate down to 0.72).
struct Proportion {
  int successes = 0;
  int trials = 0;
  double rate = 0;  ///< k / n; NaN when n = 0
  double lo = 0;    ///< lower end of the interval; 0 when n = 0
  double hi = 1;    ///< upper end; 1 when n = 0
};

/// k of n with its Wilson interval at normal quantile z (kZ95: 95 %).
/// Demands 0 <= k <= n and z > 0.
Proportion WilsonInterval(int successes, int trials, double z = kZ95);

/// "99/100 (94.6-99.8 %)": k of n with its 95 % Wilson score interval in
/// percent, one decimal; "-" when n <= 0 or k is outside [0, n]. Every
/// report cell of a rate is written by it.
std::string RateWithInterval(int successes, int trials);

}  // namespace spatula
