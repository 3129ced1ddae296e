// RunScenario: the process pool, trials.jsonl, --resume, the progress line.
#include <algorithm>
#include <chrono>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <poll.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "common/atomic_file.h"
#include "trials/plots.h"
#include "scenarios/runner.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

struct Running {
  pid_t pid = -1;
  int fd = -1;
  TrialSpec spec;
  std::string output;
  std::chrono::steady_clock::time_point started;
  bool timed_out = false;
};

bool WriteAll(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// Reads DIR/trials.jsonl: every complete, parseable line. A line cut short by
// a kill is dropped (and truncated away) so that the trial runs again.
std::vector<nlohmann::json> ReadFinished(const std::string& path, std::string* error) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  std::string line;
  std::streamoff good_end = 0, pos = 0;
  while (std::getline(in, line)) {
    pos += static_cast<std::streamoff>(line.size()) + 1;
    if (in.eof()) break;  // no newline: cut short
    try {
      nlohmann::json j = nlohmann::json::parse(line);
      if (j.contains("trial")) {
        out.push_back(std::move(j));
        good_end = pos;
      }
    } catch (const nlohmann::json::exception&) {
      break;
    }
  }
  in.close();
  std::error_code ec;
  if (fs::file_size(path, ec) != static_cast<uintmax_t>(good_end) && !ec) fs::resize_file(path, good_end, ec);
  if (ec && error) *error = "cannot repair " + path + ": " + ec.message();
  return out;
}

std::string Clock(double s) {
  char buf[32];
  const int t = static_cast<int>(s + 0.5);
  std::snprintf(buf, sizeof buf, "%d:%02d", t / 60, t % 60);
  return buf;
}

}  // namespace

int RunScenario(const Scenario& scenario, const std::string& scenario_text, const RunOptions& options,
                std::string* error) {
  error->clear();
  const fs::path dir(options.out_dir);
  const fs::path jsonl = dir / "trials.jsonl", meta = dir / "scenario.json";
  const std::string fingerprint = ScenarioFingerprint(scenario);
  std::error_code ec;
  if (fs::exists(jsonl, ec) && !options.resume) {
    *error = jsonl.string() + " exists: pass --resume to finish that run, or choose another --out";
    return 2;
  }
  if (options.resume && fs::exists(meta, ec)) {
    std::ifstream in(meta);
    nlohmann::json m;
    try {
      in >> m;
    } catch (const nlohmann::json::exception&) {
    }
    if (m.value("fingerprint", std::string()) != fingerprint) {
      *error = "--resume: " + meta.string() + " is from a different scenario (or another version of " +
               scenario.file + "); choose another --out";
      return 2;
    }
  }
  fs::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create " + dir.string() + ": " + ec.message();
    return 1;
  }
  nlohmann::json m = {{"scenario", scenario.name}, {"file", scenario.file}, {"fingerprint", fingerprint},
                      {"text", scenario_text}};
  // Bytes that are not UTF-8 (the file's path comes from the command line) are replaced, not thrown on.
  const auto kReplace = nlohmann::json::error_handler_t::replace;
  if (!WriteFileAtomically(meta.string(), m.dump(2, ' ', false, kReplace) + "\n", error)) return 1;

  std::vector<nlohmann::json> finished = ReadFinished(jsonl.string(), error);
  if (!error->empty()) return 1;
  std::set<int> done;
  for (const nlohmann::json& j : finished) done.insert(j["trial"].get<int>());
  std::vector<TrialSpec> pending;
  const std::vector<TrialSpec> all = DrawTrials(scenario);
  for (const TrialSpec& t : all) {
    if (!done.count(t.index)) pending.push_back(t);
  }
  const int out_fd = ::open(jsonl.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (out_fd < 0) {
    *error = "cannot open " + jsonl.string() + ": " + std::strerror(errno);
    return 1;
  }

  const bool tty = options.progress && ::isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  const size_t total = all.size(), resumed = done.size();
  size_t finished_now = 0, flips_ok = 0, judged = 0;
  for (const nlohmann::json& j : finished) {
    if (j.contains("flip")) ++judged, flips_ok += j["flip"].value("success", false) ? 1 : 0;
  }
  if (resumed > 0 && options.progress) {
    std::fprintf(stderr, "spatula run: resuming: %zu of %zu trials already in %s\n", resumed, total, jsonl.c_str());
  }
  std::map<int, Running> running;  // by fd
  size_t next = 0;
  const int jobs = std::max(1, options.jobs);
  std::fflush(stdout);
  std::fflush(stderr);
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < jobs) {
      int fds[2];
      if (::pipe2(fds, O_CLOEXEC) != 0) {
        *error = std::string("pipe: ") + std::strerror(errno);
        return 1;
      }
      const TrialSpec spec = pending[next++];
      const pid_t pid = ::fork();
      if (pid == 0) {
        // The child: one trial, its record on the pipe, then out without
        // running the parent's atexit handlers.
        ::close(fds[0]);
        ::signal(SIGPIPE, SIG_DFL);
        std::string frames;
        if (options.save_frames) {
          char name[32];
          std::snprintf(name, sizeof name, "trial_%04d", spec.index);
          frames = (dir / "frames" / name).string();
        }
        std::string text;
        try {
          text = RunOneTrial(scenario, spec, frames).dump(-1, ' ', false, kReplace);
        } catch (const std::exception& e) {
          nlohmann::json j = {{"trial", spec.index}, {"status", "error"}, {"failure", e.what()}};
          text = j.dump();
        }
        WriteAll(fds[1], text);
        ::close(fds[1]);
        std::fflush(nullptr);
        ::_exit(0);
      }
      ::close(fds[1]);
      if (pid < 0) {
        ::close(fds[0]);
        *error = std::string("fork: ") + std::strerror(errno);
        return 1;
      }
      Running r;
      r.pid = pid;
      r.fd = fds[0];
      r.spec = spec;
      r.started = std::chrono::steady_clock::now();
      running[fds[0]] = std::move(r);
    }
    std::vector<pollfd> polls;
    for (const auto& [fd, r] : running) polls.push_back({fd, POLLIN, 0});
    ::poll(polls.data(), polls.size(), 200);
    const auto now = std::chrono::steady_clock::now();
    for (const pollfd& p : polls) {
      Running& r = running[p.fd];
      bool eof = false;
      if (p.revents & (POLLIN | POLLHUP | POLLERR)) {
        char buf[65536];
        const ssize_t n = ::read(p.fd, buf, sizeof buf);
        if (n > 0) {
          r.output.append(buf, static_cast<size_t>(n));
        } else if (n == 0 || errno != EINTR) {
          eof = true;
        }
      }
      if (!eof && std::chrono::duration<double>(now - r.started).count() > scenario.trial_timeout_s && !r.timed_out) {
        ::kill(r.pid, SIGKILL);
        r.timed_out = true;
      }
      if (!eof) continue;
      int status = 0;
      ::waitpid(r.pid, &status, 0);
      ::close(p.fd);
      nlohmann::json rec;
      try {
        rec = nlohmann::json::parse(r.output);
      } catch (const nlohmann::json::exception&) {
        rec = nlohmann::json();
      }
      if (!rec.is_object() || !rec.contains("trial")) {
        std::string why = r.timed_out ? "timed out after " + std::to_string(scenario.trial_timeout_s) + " s"
                          : WIFSIGNALED(status)
                              ? std::string("trial process died: ") + ::strsignal(WTERMSIG(status))
                              : "trial process exited with status " + std::to_string(WEXITSTATUS(status)) +
                                    " and no record";
        rec = {{"trial", r.spec.index}, {"location_index", r.spec.location_index}, {"repeat", r.spec.repeat},
               {"seed", r.spec.seed}, {"status", "crashed"}, {"failed_stage", "process"}, {"failure", why}};
      }
      if (!WriteAll(out_fd, rec.dump() + "\n")) {
        *error = "cannot append to " + jsonl.string();
        return 1;
      }
      ::fsync(out_fd);
      ++finished_now;
      if (rec.contains("flip")) ++judged, flips_ok += rec["flip"].value("success", false) ? 1 : 0;
      if (options.progress) {
        const double elapsed = std::chrono::duration<double>(now - t0).count();
        const size_t left = pending.size() - finished_now;
        const double eta = finished_now > 0 ? elapsed / finished_now * left : 0;
        std::string verdict = rec.value("failed_stage", nlohmann::json()).is_null()
                                  ? "ok"
                                  : rec["failed_stage"].get<std::string>() + " failed";
        std::fprintf(stderr, "%s[%zu/%zu] %s elapsed, ~%s left; flips %zu/%zu; trial %d: %s%s",
                     tty ? "\r\033[K" : "", resumed + finished_now, total, Clock(elapsed).c_str(),
                     Clock(eta).c_str(), flips_ok, judged, r.spec.index, verdict.c_str(), tty ? "" : "\n");
      }
      running.erase(p.fd);
    }
  }
  ::close(out_fd);
  if (tty) std::fprintf(stderr, "\n");

  // The reports, from everything trials.jsonl holds.
  std::string read_error;
  const std::vector<nlohmann::json> records = ReadFinished(jsonl.string(), &read_error);
  nlohmann::json report = BuildReport(scenario, records);
  report["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report["jobs"] = jobs;
  report["resumed_trials"] = resumed;
  if (!WriteFileAtomically((dir / "report.json").string(), report.dump(2, ' ', false, kReplace) + "\n", error) ||
      !WriteFileAtomically((dir / "report.csv").string(), ReportCsv(report), error) ||
      !WriteFileAtomically((dir / "report.md").string(), ReportMarkdown(report), error)) {
    return 1;
  }
  // The map of the grill (matplotlib); a missing plotter costs the picture only.
  if (scenario.behavior == Behavior::kFlip) {
    std::string plot_error;
    if (!trials::RunPlotScript("plot_map.py", {(dir / "report.json").string(), (dir / "map.png").string()}, &plot_error)) {
      std::fprintf(stderr, "spatula run: no map.png: %s\n", plot_error.c_str());
    }
  }
  return 0;
}

}  // namespace spatula::scenarios
