// spatula scenario-fields: the reference of every scenario field, as
// Markdown (scenarios/FIELDS.md is its output).
#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "scenarios/scenario_schema.h"

namespace spatula::cli {

void AddScenarioFieldsCommand(CLI::App* app, int* exit_code) {
  CLI::App* cmd = app->add_subcommand(
      "scenario-fields", "Print every scenario field (path, type, unit, allowed values, default, meaning) as "
                         "Markdown; scenarios/FIELDS.md is this output");
  cmd->callback([exit_code] {
    const std::string md = scenarios::ScenarioFieldsMarkdown();
    std::fwrite(md.data(), 1, md.size(), stdout);
    *exit_code = std::fflush(stdout) == 0 ? 0 : 1;
  });
}

}  // namespace spatula::cli
