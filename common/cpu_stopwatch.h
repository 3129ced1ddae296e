#pragma once

#include <ctime>

namespace spatula {

/// CPU time this process has used since a start, all its threads together
/// (CLOCK_PROCESS_CPUTIME_ID): what a trial costs a core, `cpu_time_s`,
/// whatever else the machine runs beside it. A trial runs in a process of
/// its own, so the process's CPU is the trial's.
class CpuStopwatch {
 public:
  /// Starts now.
  CpuStopwatch() : start_s_(NowS()) {}
  /// CPU seconds since the start, s.
  double ElapsedS() const { return NowS() - start_s_; }

 private:
  static double NowS() {
    timespec t{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  double start_s_;
};

}  // namespace spatula
