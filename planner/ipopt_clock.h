#pragma once

// Ipopt 3.11 times every task it runs (each function evaluation, each KKT
// factorisation and solve, each line search, ...) with Ipopt::CpuTime and
// Ipopt::SysTime, and each of those is a getrusage system call: on the
// condensed segments, about 12 % of a plan went to them (kernel and libc in
// the profile). Ipopt 3.13 stopped collecting these timings by default (its
// option timing_statistics); 3.11.9 has no such option.
//
// planner/ipopt_clock.cc, built against 3.11.9 only, defines the two in the
// executable, where libipopt's calls bind (they go through its PLT): CpuTime
// reads the monotonic clock (no system call) and SysTime is 0. So Ipopt's
// own CPU-time figures, and its max_cpu_time limit, count wall time since
// the first call; the planner uses neither (its time limit,
// SolverOptions::max_wall_time_s, keeps its own clock).

namespace spatula::planner {

/// Whether Ipopt's timing calls resolve to planner/ipopt_clock.cc's
/// definitions in this process (false in a build without them).
bool IpoptClockIsCheap();

}  // namespace spatula::planner
