// spatula: plans and tests nonprehensile burger manipulation.
#include <CLI/CLI.hpp>

#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"spatula: direct-collocation planning and simulation of burger flipping"};
  app.require_subcommand(1);
  int exit_code = 0;
  spatula::cli::AddModelCommand(&app, &exit_code);
  spatula::cli::AddPlanCommand(&app, &exit_code);
  spatula::cli::AddBenchCommand(&app, &exit_code);
  spatula::cli::AddRenderCommand(&app, &exit_code);
  spatula::cli::AddDetectCommand(&app, &exit_code);
  spatula::cli::AddTrialCommand(&app, &exit_code);
  spatula::cli::AddRunCommand(&app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return exit_code;
}
