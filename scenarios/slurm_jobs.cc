// The job array and merge scripts, their sbatch arguments, and the job id
// sbatch prints.
#include "scenarios/slurm_jobs.h"

#include <sstream>
#include <utility>

#include <fmt/format.h>

namespace spatula::scenarios {
namespace {

// Whether every character of `text` is one of `allowed` or alphanumeric.
bool OnlyOf(const std::string& text, const std::string& allowed) {
  for (const char c : text) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!alnum && allowed.find(c) == std::string::npos) return false;
  }
  return true;
}

// Why `path` (of `flag`) cannot be written into a script or a Slurm
// filename pattern, or empty.
std::string PathRefusal(const std::string& flag, const std::string& path) {
  if (path.empty() || path[0] != '/') return flag + " '" + path + "' must be an absolute path";
  if (path.find('\n') != std::string::npos || path.find('%') != std::string::npos) {
    return flag + " '" + path + "' holds a newline or '%' (a Slurm filename pattern); choose another path";
  }
  return "";
}

// The variables every script starts with: the paths, each quoted.
std::string ScriptHead(const SlurmJobOptions& o) {
  return "set -eu\n"
         "SPATULA=" + ShellQuote(o.spatula_path) + "\n"
         "SCENARIO=" + ShellQuote(o.scenario_path) + "\n"
         "OUT=" + ShellQuote(o.out_dir) + "\n";
}

}  // namespace

bool SlurmJobOptions::IsValid(std::string* error) const {
  std::string why;
  if (command != "run" && command != "service" && command != "sweep") {
    why = "the command '" + command + "' is not run, service or sweep";
  } else if (tasks < 1 || tasks > kMaxSlurmTasks) {
    why = fmt::format("--tasks = {} must be in [1, {}]", tasks, kMaxSlurmTasks);
  } else if (cpus_per_task < 1 || cpus_per_task > 256) {
    why = fmt::format("--cpus-per-task = {} must be in [1, 256]", cpus_per_task);
  } else if (!OnlyOf(partition, "_.-,")) {
    why = "--partition '" + partition + "' may hold only letters, digits and _ . - ,";
  } else if (!OnlyOf(account, "_.-")) {
    why = "--account '" + account + "' may hold only letters, digits and _ . -";
  } else if (time.find_first_not_of("0123456789:-") != std::string::npos &&
             time != "UNLIMITED" && time != "INFINITE") {
    why = "--time '" + time + "' is not a Slurm time (minutes, MM:SS, HH:MM:SS, D-HH[:MM[:SS]], UNLIMITED)";
  } else {
    for (const auto& [flag, path] : {std::pair<std::string, std::string>{"the spatula program", spatula_path},
                                     {"SCENARIO", scenario_path}, {"--out", out_dir}}) {
      if (why.empty()) why = PathRefusal(flag, path);
    }
  }
  if (error) *error = why;
  return why.empty();
}

std::string ShellQuote(const std::string& text) {
  std::string q = "'";
  for (const char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string SlurmScriptDir(const SlurmJobOptions& options) { return options.out_dir + "/slurm"; }

std::string SlurmArrayScript(const SlurmJobOptions& o) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "#SBATCH --array=0-" << o.tasks - 1 << "\n"
    << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --requeue\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.time.empty()) s << "#SBATCH --time=" << o.time << "\n";
  if (!o.account.empty()) s << "#SBATCH --account=" << o.account << "\n";
  s << "# Shard $SLURM_ARRAY_TASK_ID of " << o.tasks << " of the run. --resume: a requeued or resubmitted task\n"
    << "# (sbatch --array=I this script) finishes the " << (o.command == "service" ? "shifts" : "trials")
    << " its folder lacks.\n"
    << ScriptHead(o)
    << "exec \"$SPATULA\" " << o.command << " \"$SCENARIO\" --out \"$OUT/shard-$SLURM_ARRAY_TASK_ID\" --shard \"$SLURM_ARRAY_TASK_ID/"
    << o.tasks << "\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\" --resume\n";
  return s.str();
}

std::string SlurmMergeScript(const SlurmJobOptions& o) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --requeue\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.time.empty()) s << "#SBATCH --time=" << o.time << "\n";
  if (!o.account.empty()) s << "#SBATCH --account=" << o.account << "\n";
  s << "# The " << o.tasks << " shards merged into one run folder, once every array task has succeeded.\n"
    << ScriptHead(o) << "shards=()\n"
    << "for i in $(seq 0 " << o.tasks - 1 << "); do shards+=(\"$OUT/shard-$i\"); done\n"
    << "# A merge cut short (a requeue) is done again from the shards.\n"
    << "rm -rf -- \"$OUT/merged\"\n"
    << "exec \"$SPATULA\" merge \"$OUT/merged\" \"${shards[@]}\"\n";
  return s.str();
}

std::vector<std::string> SbatchArrayArgv(const SlurmJobOptions& o, const std::string& script_path) {
  return {"sbatch", "--parsable", "--job-name=spatula-shards", "--output=" + SlurmScriptDir(o) + "/shard-%a.out",
          script_path};
}

std::vector<std::string> SbatchMergeArgv(const SlurmJobOptions& o, const std::string& script_path,
                                         const std::string& array_job_id) {
  return {"sbatch", "--parsable", "--job-name=spatula-merge", "--dependency=afterok:" + array_job_id,
          "--kill-on-invalid-dep=yes", "--output=" + SlurmScriptDir(o) + "/merge.out", script_path};
}

bool ParseSbatchJobId(const std::string& output, std::string* job_id) {
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    const std::string id = line.substr(0, line.find(';'));
    if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos) {
      *job_id = id;
      return true;
    }
  }
  return false;
}

}  // namespace spatula::scenarios
