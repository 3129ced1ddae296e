// spatula: plans and tests nonprehensile burger manipulation.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "planner/blas_threads.h"

int main(int argc, char** argv) {
  // One BLAS thread per process (planner/blas_threads.h): the planner's
  // figures are one core's, and `run --jobs N` shares the cores by process.
  spatula::planner::LimitBlasThreads(1);
  CLI::App app{"spatula: direct-collocation planning and simulation of burger flipping"};
  app.require_subcommand(1);
  int exit_code = 0;
  spatula::cli::AddModelCommand(&app, &exit_code);
  spatula::cli::AddPlanCommand(&app, &exit_code);
  spatula::cli::AddBenchCommand(&app, &exit_code);
  spatula::cli::AddBenchVisionCommand(&app, &exit_code);
  spatula::cli::AddExportGoToCommand(&app, &exit_code);
  spatula::cli::AddLibraryCommand(&app, &exit_code);
  spatula::cli::AddRenderCommand(&app, &exit_code);
  spatula::cli::AddDetectCommand(&app, &exit_code);
  spatula::cli::AddTrialCommand(&app, &exit_code);
  spatula::cli::AddRunCommand(&app, &exit_code);
  spatula::cli::AddReplayCommand(&app, &exit_code);
  spatula::cli::AddSweepCommand(&app, &exit_code);
  spatula::cli::AddServiceCommand(&app, &exit_code);
  spatula::cli::AddMergeCommand(&app, &exit_code);
  spatula::cli::AddSlurmCommand(&app, &exit_code);
  spatula::cli::AddCompareCommand(&app, &exit_code);
  spatula::cli::AddFiguresCommand(&app, &exit_code);
  spatula::cli::AddScenarioFieldsCommand(&app, &exit_code);
  // The subcommands run inside parse(). Whatever they did not expect is a
  // message and exit 1, never an abort that leaves a half-written folder
  // without a word.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spatula: unexpected error: %s\n", e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "spatula: unexpected error (not a std::exception)\n");
    return 1;
  }
  return exit_code;
}
