#pragma once

#include <string>
#include <vector>

namespace spatula::trials {

/// Runs the plot script scenarios/plots/SCRIPT with python3 and `args`, each
/// passed as one argument (never through a shell); false with the script's
/// output when it fails (no python3, no matplotlib, bad data).
bool RunPlotScript(const std::string& script, const std::vector<std::string>& args, std::string* error);

}  // namespace spatula::trials
