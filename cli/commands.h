#pragma once

#include <CLI/CLI.hpp>

namespace spatula::cli {

/// Each subcommand registers its options on `app` and sets its callback. The
/// callback's exit code goes to `*exit_code` (0 ok, 1 failure, 2 bad input).
void AddModelCommand(CLI::App* app, int* exit_code);

}  // namespace spatula::cli
