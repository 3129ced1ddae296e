#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace spatula::scenarios {

/// A job of the pool: runs in a forked child; what it returns is its output,
/// handed to the parent over a pipe. A job that throws ends its child with
/// kJobThrewExitStatus (the exception's message on stderr) and no output.
using PoolJob = std::function<std::string()>;

/// Exit status of a child whose job threw.
inline constexpr int kJobThrewExitStatus = 70;

/// How a job's child ended, in this order of precedence.
enum class JobStatus {
  kOk,              ///< exited with status 0 after writing output
  kTimedOut,        ///< the pool killed it (SIGKILL) past ProcessPoolOptions::timeout_s
  kKilledBySignal,  ///< a signal other than the pool's ended it (SIGSEGV, abort, ...)
  kExitStatus,      ///< exited with a status other than 0
  kNoOutput,        ///< exited with status 0 but wrote nothing
};
const char* JobStatusName(JobStatus status);

/// One finished job, as the parent sees it.
struct JobResult {
  size_t index = 0;  ///< into the jobs given to RunProcessPool
  JobStatus status = JobStatus::kOk;
  /// Everything the child wrote, whatever its status (a timed-out or crashed
  /// child may have written part of its output).
  std::string output;
  int exit_status = 0;  ///< when the child exited (not by a signal)
  int signal = 0;       ///< the signal that ended the child, or 0
  double wall_time_s = 0;  ///< from fork to the end of its output, s
  /// One line: "ok", "timed out: killed after 0.30 s", "killed by signal:
  /// Segmentation fault", "exited with status 3", "exited with status 0 and
  /// no output".
  std::string Describe() const;
};

struct ProcessPoolOptions {
  int max_jobs = 1;  ///< children at once, >= 1
  /// A child running longer is killed (SIGKILL) and reported kTimedOut, s.
  double timeout_s = std::numeric_limits<double>::infinity();
  /// How often the pool looks at the clock while no child writes, s (the
  /// timeout's resolution).
  double poll_period_s = 0.2;
  bool IsValid(std::string* error) const;
};

/// What the pool did.
struct ProcessPoolResult {
  bool success = false;  ///< every job ran and was handed to on_done
  bool stopped = false;  ///< on_done asked to stop
  size_t started = 0;    ///< children forked
  size_t finished = 0;   ///< results handed to on_done
  std::string message;   ///< why not success (bad options, pipe or fork failed, stopped)
};

/// Called in the parent once per finished job, in the order they finish;
/// returning false stops the pool (the children still running are killed
/// and reaped, no more are started, and their results are not delivered).
using OnJobDone = std::function<bool(const JobResult&)>;

/// Runs every job in a forked child of its own, at most options.max_jobs at
/// a time in the order given, and hands each one's result to `on_done`.
/// Every child is reaped before it returns, whatever happened. Output
/// buffered in stdio is flushed before each fork so that no child repeats
/// it. Not for concurrent use from several threads.
ProcessPoolResult RunProcessPool(const std::vector<PoolJob>& jobs, const ProcessPoolOptions& options,
                                 const OnJobDone& on_done);

}  // namespace spatula::scenarios
