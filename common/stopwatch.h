#pragma once

#include <chrono>

namespace spatula {

/// Wall time since a start, on the steady clock (never set back): for the
/// durations a run records and reports (`wall_time_s`), not for timestamps.
class Stopwatch {
 public:
  /// Starts now.
  Stopwatch() : start_(Clock::now()) {}
  /// Starts again now.
  void Restart() { start_ = Clock::now(); }
  /// Seconds since the start, s.
  double ElapsedS() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

}  // namespace spatula
