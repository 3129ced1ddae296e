// spatula figures: the README's current-figures tables from finished run
// folders and bench files (scenarios/figures.h), printed, or written into
// the README's figures block.
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "common/atomic_file.h"
#include "scenarios/figures.h"

namespace spatula::cli {
namespace {

struct FiguresArgs {
  std::vector<std::string> inputs;
  std::string readme;
  std::string block = "figures";
};

int RunFigures(const FiguresArgs& args) {
  std::vector<scenarios::FiguresInput> inputs;
  std::string error;
  for (const std::string& path : args.inputs) {
    scenarios::FiguresInput in;
    if (!scenarios::ReadFiguresInput(path, &in, &error)) {
      std::fprintf(stderr, "spatula figures: %s\n", error.c_str());
      return 2;
    }
    inputs.push_back(std::move(in));
  }
  const std::string table = scenarios::FiguresMarkdown(inputs);
  if (args.readme.empty()) {
    std::fputs(table.c_str(), stdout);
    return 0;
  }
  std::ifstream in(args.readme);
  std::stringstream text;
  text << in.rdbuf();
  std::string updated;
  if (!in || !scenarios::ReplaceFiguresBlock(text.str(), table, &updated, &error, args.block)) {
    std::fprintf(stderr, "spatula figures: --readme %s: %s\n", args.readme.c_str(),
                 in ? error.c_str() : "cannot read it");
    return 2;
  }
  if (!WriteFileAtomically(args.readme, updated, &error)) {
    std::fprintf(stderr, "spatula figures: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote the %s block of %s\n", args.block.c_str(), args.readme.c_str());
  return 0;
}

}  // namespace

void AddFiguresCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<FiguresArgs>();
  CLI::App* cmd = app->add_subcommand(
      "figures", "The current-figures tables (rates with 95 % intervals) from run folders and bench files");
  cmd->add_option("inputs", args->inputs,
                  "run folders (report.json or service.json), sweep folders (sweep.json) and bench JSON files")
      ->required();
  cmd->add_option("--readme", args->readme,
                  "write the tables between the lines <!-- BLOCK:begin --> and <!-- BLOCK:end --> of this file");
  cmd->add_option("--block", args->block, "the block --readme writes (default: figures)")
      ->check([](const std::string& name) {
        const bool ok = !name.empty() && name.size() <= 40 &&
                        name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_-") == std::string::npos;
        return ok ? std::string() : "--block = '" + name + "' must be 1-40 of a-z, '_' and '-'";
      });
  cmd->callback([args, exit_code] { *exit_code = RunFigures(*args); });
}

}  // namespace spatula::cli
