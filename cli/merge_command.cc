// spatula merge OUT SHARD_DIR...: the folders of a run's shards (run or
// service --shard I/N) made into the one run folder the unsharded run writes.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "scenarios/run_merge.h"

namespace spatula::cli {
namespace {

struct MergeArgs {
  std::string out;
  std::vector<std::string> shards;
  bool allow_missing = false;
  bool quiet = false;
};

int RunMergeCommand(const MergeArgs& args) {
  scenarios::MergeOptions options;
  options.out_dir = args.out;
  options.shard_dirs = args.shards;
  options.allow_missing = args.allow_missing;
  scenarios::MergeOutcome outcome;
  std::string error;
  if (const int code = scenarios::MergeShards(options, &outcome, &error); code != 0) {
    std::fprintf(stderr, "spatula merge: %s\n", error.c_str());
    return code;
  }
  const std::filesystem::path dir(args.out);
  const bool service = outcome.log_name == "shifts.jsonl";
  if (!args.quiet) {
    std::ifstream md(dir / (outcome.sweep ? "sweep.md" : service ? "service.md" : "report.md"));
    std::printf("%s", std::string(std::istreambuf_iterator<char>(md), {}).c_str());
  }
  if (!outcome.note.empty()) std::fprintf(stderr, "spatula merge: %s\n", outcome.note.c_str());
  std::printf("merged %zu shards of %d: %lld %s -> %s\n", args.shards.size(), outcome.shard_count,
              outcome.log.written, service ? "shifts" : "trials", args.out.c_str());
  if (outcome.sweep) {
    // A sweep's cells are each judged in their report; a sweep gates only with --gate.
    std::printf("wrote %s/{sweep_spec.json, sweep.json, sweep.csv, sweep.md, sweep.png, cell_NN/}\n", args.out.c_str());
    return 0;
  }
  std::printf("wrote %s/{%s, scenario.json, merge.json, %s}\n", args.out.c_str(), outcome.log_name.c_str(),
              service ? "service.{json,csv,md}, timeline.png, report.html" : "report.{json,csv,md,html}, run.json");
  return ExpectationsStatus("merge", outcome.report_path);
}

}  // namespace

void AddMergeCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app->add_subcommand(
      "merge", "Merge the folders of a run's shards (run|service|sweep --shard I/N) into one run folder and its reports");
  cmd->add_option("out", args->out, "the merged run folder (new, or empty)")->required();
  cmd->add_option("shard_dirs", args->shards, "the shard folders, every shard of the run once")->required();
  cmd->add_flag("--allow-missing", args->allow_missing,
                "merge even when trials are missing (a shard not finished or not given): partial reports that say so");
  cmd->add_flag("--quiet", args->quiet, "no report on stdout");
  cmd->callback([args, exit_code] { *exit_code = RunMergeCommand(*args); });
}

}  // namespace spatula::cli
