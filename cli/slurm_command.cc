// spatula slurm SCENARIO --out DIR --tasks N: the run as a Slurm job array
// of N shards and a merge job after them, written into DIR/slurm and
// submitted with sbatch (or printed, with --dry-run).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "common/atomic_file.h"
#include "common/resources.h"
#include "common/subprocess.h"
#include "scenarios/scenario.h"
#include "scenarios/slurm_jobs.h"

namespace spatula::cli {
namespace fs = std::filesystem;
namespace {

struct SlurmArgs {
  std::string scenario;
  std::string out;
  int tasks = 0;
  int cpus_per_task = 1;
  std::string partition, time, account;
  bool dry_run = false;
};

int Fail(const std::string& message, int code) {
  std::fprintf(stderr, "spatula slurm: %s\n", message.c_str());
  return code;
}

// The command line of `argv`, each word quoted as a shell would need it.
std::string CommandLine(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& a : argv) line += (line.empty() ? "" : " ") + scenarios::ShellQuote(a);
  return line;
}

// Runs sbatch with `argv`; the job id it printed, or empty with `*error`.
std::string Submit(const std::vector<std::string>& argv, std::string* error) {
  const ProcessResult ran = RunProcess(argv);
  std::string id;
  if (!ran.ok() || !scenarios::ParseSbatchJobId(ran.output, &id)) {
    *error = (ran.started ? "sbatch failed (exit " + std::to_string(ran.exit_code) + "): "
                          : "cannot run sbatch (is Slurm installed here?): ") +
             ran.output + "\n  command: " + CommandLine(argv);
    return "";
  }
  return id;
}

// The job options from the command line, the paths made absolute.
int JobOptions(const SlurmArgs& args, scenarios::SlurmJobOptions* o) {
  std::string error;
  const std::optional<std::string> text = scenarios::ReadScenarioText(args.scenario, &error);
  if (!text) return Fail(error, 2);
  const std::optional<scenarios::Scenario> scenario = scenarios::ParseScenario(*text, args.scenario, &error);
  if (!scenario) return Fail(error, 2);
  // A scenario's sweep: section makes it a sweep; a service scenario runs shifts.
  o->command = !scenario->sweep.empty()                              ? "sweep"
               : scenario->behavior == scenarios::Behavior::kService ? "service"
                                                                     : "run";
  o->spatula_path = fs::read_symlink("/proc/self/exe").string();
  o->scenario_path = fs::absolute(args.scenario).lexically_normal().string();
  o->out_dir = fs::absolute(args.out).lexically_normal().string();
  if (o->out_dir.size() > 1 && o->out_dir.back() == '/') o->out_dir.pop_back();
  o->tasks = args.tasks;
  o->cpus_per_task = args.cpus_per_task;
  o->partition = args.partition;
  o->time = args.time;
  o->account = args.account;
  if (!o->IsValid(&error)) return Fail(error, 2);
  return 0;
}

int RunSlurmCommand(const SlurmArgs& args) {
  scenarios::SlurmJobOptions o;
  if (const int status = JobOptions(args, &o); status != 0) return status;
  const fs::path scripts = scenarios::SlurmScriptDir(o);
  const std::string array_path = (scripts / "array.sh").string(), merge_path = (scripts / "merge.sh").string();
  const std::string array = scenarios::SlurmArrayScript(o), merge = scenarios::SlurmMergeScript(o);
  if (args.dry_run) {
    std::printf("# %s\n%s\n# %s\n%s\n", array_path.c_str(), array.c_str(), merge_path.c_str(), merge.c_str());
    std::printf("# submitted with:\n%s\n%s\n", CommandLine(scenarios::SbatchArrayArgv(o, array_path)).c_str(),
                CommandLine(scenarios::SbatchMergeArgv(o, merge_path, "ARRAY_JOB_ID")).c_str());
    return 0;
  }
  std::error_code ec;
  fs::create_directories(scripts, ec);
  std::string error;
  if (ec) return Fail("cannot create " + scripts.string() + ": " + ec.message(), 1);
  if (!WriteFileAtomically(array_path, array, &error) || !WriteFileAtomically(merge_path, merge, &error)) {
    return Fail(error, 1);
  }
  const std::string array_id = Submit(scenarios::SbatchArrayArgv(o, array_path), &error);
  if (array_id.empty()) return Fail(error, 1);
  const std::string merge_id = Submit(scenarios::SbatchMergeArgv(o, merge_path, array_id), &error);
  if (merge_id.empty()) return Fail(error + "\n  (the array job " + array_id + " was submitted)", 1);
  const std::string report = o.command == "run" ? "report.md" : o.command == "sweep" ? "sweep.md" : "service.md";
  std::printf("array job %s: %d tasks, shard I into %s/shard-I (output: %s/shard-I.out)\n", array_id.c_str(),
              o.tasks, o.out_dir.c_str(), scripts.string().c_str());
  std::printf("merge job %s: after every task succeeds; merged report: %s/merged/%s\n", merge_id.c_str(),
              o.out_dir.c_str(), report.c_str());
  std::printf("a failed task resumes where it stopped: sbatch --array=I %s\n", scenarios::ShellQuote(array_path).c_str());
  return 0;
}

}  // namespace

void AddSlurmCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<SlurmArgs>();
  CLI::App* cmd = app->add_subcommand(
      "slurm", "Run a scenario on a Slurm cluster: a job array of --tasks shards, then a job that merges them");
  cmd->add_option("scenario", args->scenario, "scenario file (YAML): run, service, or sweep (its sweep: section)")
      ->required();
  cmd->add_option("--out", args->out, "run folder on the shared filesystem: shard-I/, merged/, slurm/")->required();
  cmd->add_option("--tasks", args->tasks, "shards, one array task each")
      ->required()
      ->check(CLI::Range(1, scenarios::kMaxSlurmTasks));
  cmd->add_option("--cpus-per-task", args->cpus_per_task, "cores per task, its --jobs")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--partition", args->partition, "Slurm partition (default: the cluster's)");
  cmd->add_option("--time", args->time, "time limit per task, Slurm's format (e.g. 2:00:00)");
  cmd->add_option("--account", args->account, "Slurm account to charge");
  cmd->add_flag("--dry-run", args->dry_run, "print the scripts and sbatch commands; write and submit nothing");
  cmd->callback([args, exit_code] { *exit_code = RunSlurmCommand(*args); });
}

}  // namespace spatula::cli
