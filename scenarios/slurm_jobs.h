// The Slurm jobs of a sharded run: a job array of `spatula run|service|sweep
// --shard I/N --resume`, one task per shard, and a job that merges the
// shards once every task has succeeded. Text and argument lists only: the
// caller writes the scripts and runs sbatch.
#pragma once

#include <string>
#include <vector>

namespace spatula::scenarios {

/// What the jobs run, and what they ask Slurm for.
struct SlurmJobOptions {
  std::string spatula_path;   ///< the installed spatula every task runs, absolute
  std::string command = "run";  ///< "run" (trials), "service" (shifts) or "sweep" (its sweep: section)
  std::string scenario_path;  ///< absolute
  std::string out_dir;        ///< DIR, absolute: DIR/shard-I, DIR/merged, DIR/slurm
  int tasks = 1;              ///< shards, one array task each, in [1, kMaxSlurmTasks]
  int cpus_per_task = 1;      ///< each task's --jobs, in [1, 256]
  std::string partition;      ///< empty: the cluster's default
  std::string time;           ///< per task, Slurm's time format ("2:00:00", "1-0"); empty: the partition's
  std::string account;        ///< empty: the user's default
  /// False with a message naming the flag, its value and what is allowed.
  bool IsValid(std::string* error) const;
};

/// The most array tasks a run is split into.
inline constexpr int kMaxSlurmTasks = 10000;

/// `text` as one word of a POSIX shell: in single quotes, each ' written
/// as '\'' ("it's" -> 'it'\''s').
std::string ShellQuote(const std::string& text);

/// DIR/slurm/array.sh: #SBATCH --array=0-(N-1), --cpus-per-task, --requeue
/// and the optional partition, time and account; task I runs shard I/N
/// into DIR/shard-I with --jobs from SLURM_CPUS_PER_TASK and --resume, so a
/// requeued or resubmitted task finishes what it lacks.
std::string SlurmArrayScript(const SlurmJobOptions& options);
/// DIR/slurm/merge.sh: spatula merge DIR/merged DIR/shard-0 ... DIR/shard-(N-1).
std::string SlurmMergeScript(const SlurmJobOptions& options);

/// The folder of the scripts and the tasks' output: DIR/slurm.
std::string SlurmScriptDir(const SlurmJobOptions& options);

/// sbatch's arguments (argv, sbatch first) to submit the array script at
/// `script_path`, printing only the job id (--parsable).
std::vector<std::string> SbatchArrayArgv(const SlurmJobOptions& options, const std::string& script_path);
/// ... and the merge script, to start after every task of job
/// `array_job_id` has succeeded (--dependency=afterok).
std::vector<std::string> SbatchMergeArgv(const SlurmJobOptions& options, const std::string& script_path,
                                         const std::string& array_job_id);

/// The job id in what `sbatch --parsable` printed ("123" or "123;cluster",
/// after any warnings); false when there is none.
bool ParseSbatchJobId(const std::string& output, std::string* job_id);

}  // namespace spatula::scenarios
