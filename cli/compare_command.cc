// spatula compare RUN_A RUN_B [--alpha A] [--json FILE]: two runs of trials,
// stage by stage, in total and per location, with exact tests; exit 3 on a
// significant regression of B against A.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "common/atomic_file.h"
#include "scenarios/run_compare.h"
#include "scenarios/run_log.h"

namespace spatula::cli {
namespace {

struct CompareArgs {
  std::string run_a, run_b;
  double alpha = 0.05;
  std::string json;
};

int RunCompareCommand(const CompareArgs& args) {
  scenarios::CompareOptions options;
  options.alpha = args.alpha;
  scenarios::RunComparison comparison;
  std::string error;
  if (!scenarios::CompareRuns(args.run_a, args.run_b, options, &comparison, &error)) {
    std::fprintf(stderr, "spatula compare: %s\n", error.c_str());
    return 2;
  }
  std::printf("%s", scenarios::ComparisonMarkdown(comparison).c_str());
  if (!args.json.empty()) {
    const std::string text =
        scenarios::ComparisonJson(comparison).dump(2, ' ', false, scenarios::kReplaceInvalidUtf8) + "\n";
    if (!WriteFileAtomically(args.json, text, &error)) {
      std::fprintf(stderr, "spatula compare: --json: %s\n", error.c_str());
      return 1;
    }
  }
  return comparison.regression ? 3 : 0;
}

}  // namespace

void AddCompareCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app->add_subcommand(
      "compare", "Compare two runs of a scenario stage by stage (paired exact test when they drew the same trials); "
                 "exit 3 on a significant regression of RUN_B against RUN_A");
  cmd->add_option("run_a", args->run_a, "the reference run's folder (spatula run --out DIR)")->required();
  cmd->add_option("run_b", args->run_b, "the run judged against it")->required();
  cmd->add_option("--alpha", args->alpha, "significance level of the regression gate, in (0, 0.5] (default 0.05)");
  cmd->add_option("--json", args->json, "also write the comparison as JSON to FILE");
  cmd->callback([args, exit_code] { *exit_code = RunCompareCommand(*args); });
}

}  // namespace spatula::cli
