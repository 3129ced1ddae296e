// RunProcessPool: each job in a forked child, a few at a time; its output on
// a pipe, a timeout that kills it, and its end told to the parent.
#include "scenarios/process_pool.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <sstream>

#include <fcntl.h>
#include <poll.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "common/atomic_file.h"
#include "common/stopwatch.h"

namespace spatula::scenarios {
namespace {


pid_t WaitFor(pid_t pid, int* status) {
  pid_t r;
  do {
    r = ::waitpid(pid, status, 0);
  } while (r < 0 && errno == EINTR);
  return r;
}

// One child the pool is waiting for.
struct Child {
  size_t index = 0;
  pid_t pid = -1;
  int fd = -1;  // the read end of its pipe
  std::string output;
  Stopwatch since_fork;
  bool timed_out = false;
};

// The child's side: the job, its output on the pipe, then out through
// _exit, so that the parent's atexit handlers and stdio buffers stay the
// parent's.
[[noreturn]] void RunChild(const PoolJob& job, int write_fd) {
  ::signal(SIGPIPE, SIG_DFL);
  int status = 0;
  std::string text;
  try {
    text = job();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "process pool job threw: %s\n", e.what());
    status = kJobThrewExitStatus;
  } catch (...) {
    std::fprintf(stderr, "process pool job threw\n");
    status = kJobThrewExitStatus;
  }
  if (status == 0) WriteAllToFd(write_fd, text);
  ::close(write_fd);
  std::fflush(nullptr);
  ::_exit(status);
}

class Pool {
 public:
  Pool(const std::vector<PoolJob>& jobs, const ProcessPoolOptions& options, const OnJobDone& on_done)
      : jobs_(jobs), options_(options), on_done_(on_done) {}

  ProcessPoolResult Run() {
    size_t next = 0;
    while (next < jobs_.size() || !running_.empty()) {
      // Keep max_jobs children running while jobs are left.
      while (next < jobs_.size() && static_cast<int>(running_.size()) < options_.max_jobs) {
        if (!Start(next++)) return Abandon();
      }
      if (!PollOnce()) {
        result_.stopped = true;
        result_.message = "stopped after " + std::to_string(result_.finished) + " of " +
                          std::to_string(jobs_.size()) + " jobs";
        return Abandon();
      }
    }
    result_.success = true;
    return result_;
  }

 private:
  // Forks the child of job `index`; false with the message on failure.
  bool Start(size_t index) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
      result_.message = std::string("pipe: ") + std::strerror(errno);
      return false;
    }
    // Buffered output would otherwise be written again by the child.
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
      // The other children's pipes are not this one's business.
      ::close(fds[0]);
      for (const auto& [fd, child] : running_) ::close(fd);
      RunChild(jobs_[index], fds[1]);
    }
    const int fork_errno = errno;
    ::close(fds[1]);
    if (pid < 0) {
      ::close(fds[0]);
      result_.message = std::string("fork: ") + std::strerror(fork_errno);
      return false;
    }
    Child c;
    c.index = index;
    c.pid = pid;
    c.fd = fds[0];
    running_[c.fd] = std::move(c);
    ++result_.started;
    return true;
  }

  // Waits up to one poll period for output; reads what came, kills the
  // children past the timeout, and hands on every child whose pipe closed.
  // False when on_done asked to stop.
  bool PollOnce() {
    std::vector<pollfd> polls;
    for (const auto& [fd, c] : running_) polls.push_back({fd, POLLIN, 0});
    const int period_ms = std::max(1, static_cast<int>(std::lround(1000 * options_.poll_period_s)));
    ::poll(polls.data(), polls.size(), period_ms);
    for (const pollfd& p : polls) {
      Child& c = running_.at(p.fd);
      bool eof = false;
      if (p.revents & (POLLIN | POLLHUP | POLLERR)) {
        char buf[65536];
        const ssize_t n = ::read(p.fd, buf, sizeof buf);
        if (n > 0) {
          c.output.append(buf, static_cast<size_t>(n));
        } else if (n == 0 || errno != EINTR) {
          eof = true;
        }
      }
      if (!eof && !c.timed_out && c.since_fork.ElapsedS() > options_.timeout_s) {
        ::kill(c.pid, SIGKILL);
        c.timed_out = true;
      }
      if (!eof) continue;
      const JobResult r = Reap(&c);
      running_.erase(p.fd);
      ++result_.finished;
      if (!on_done_(r)) return false;
    }
    return true;
  }

  // The child's pipe closed: waits for it and says how it ended.
  static JobResult Reap(Child* c) {
    int status = 0;
    WaitFor(c->pid, &status);
    ::close(c->fd);
    JobResult r;
    r.index = c->index;
    r.output = std::move(c->output);
    r.wall_time_s = c->since_fork.ElapsedS();
    if (WIFSIGNALED(status)) {
      r.signal = WTERMSIG(status);
    } else if (WIFEXITED(status)) {
      r.exit_status = WEXITSTATUS(status);
    }
    r.status = c->timed_out           ? JobStatus::kTimedOut
               : r.signal != 0        ? JobStatus::kKilledBySignal
               : r.exit_status != 0   ? JobStatus::kExitStatus
               : r.output.empty()     ? JobStatus::kNoOutput
                                      : JobStatus::kOk;
    return r;
  }

  // Kills and reaps every child still running, so that none is left behind.
  ProcessPoolResult Abandon() {
    for (auto& [fd, c] : running_) {
      ::kill(c.pid, SIGKILL);
      int status = 0;
      WaitFor(c.pid, &status);
      ::close(fd);
    }
    running_.clear();
    return result_;
  }

  const std::vector<PoolJob>& jobs_;
  const ProcessPoolOptions& options_;
  const OnJobDone& on_done_;
  std::map<int, Child> running_;  // by the read end of its pipe
  ProcessPoolResult result_;
};

}  // namespace

const char* JobStatusName(JobStatus status) {
  switch (status) {
    case JobStatus::kOk: return "ok";
    case JobStatus::kTimedOut: return "timed_out";
    case JobStatus::kKilledBySignal: return "killed_by_signal";
    case JobStatus::kExitStatus: return "exit_status";
    case JobStatus::kNoOutput: return "no_output";
  }
  return "?";
}

std::string JobResult::Describe() const {
  std::ostringstream s;
  switch (status) {
    case JobStatus::kOk: s << "ok"; break;
    case JobStatus::kTimedOut:
      s.precision(2);
      s << std::fixed << "timed out: killed after " << wall_time_s << " s";
      break;
    case JobStatus::kKilledBySignal: s << "killed by signal: " << ::strsignal(signal); break;
    case JobStatus::kExitStatus: s << "exited with status " << exit_status; break;
    case JobStatus::kNoOutput: s << "exited with status 0 and no output"; break;
  }
  return s.str();
}

bool ProcessPoolOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (max_jobs < 1) {
    msg << "process pool max_jobs = " << max_jobs << " must be at least 1";
  } else if (!(timeout_s > 0)) {
    msg << "process pool timeout_s = " << timeout_s << " s must be > 0 (infinity: none)";
  } else if (!(poll_period_s >= 0.001 && poll_period_s <= 10)) {
    msg << "process pool poll_period_s = " << poll_period_s << " s must be in [0.001, 10]";
  }
  if (error) *error = msg.str();
  return msg.str().empty();
}

ProcessPoolResult RunProcessPool(const std::vector<PoolJob>& jobs, const ProcessPoolOptions& options,
                                 const OnJobDone& on_done) {
  ProcessPoolResult result;
  if (!options.IsValid(&result.message)) return result;
  return Pool(jobs, options, on_done).Run();
}

}  // namespace spatula::scenarios
