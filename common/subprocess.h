#pragma once

#include <string>
#include <vector>

namespace spatula {

/// What a child process did.
struct ProcessResult {
  bool started = false;  ///< false: the program could not be run (see output)
  int exit_code = -1;    ///< its exit status; -1 when it died of a signal or did not start
  std::string output;    ///< its standard output and standard error, interleaved
  bool ok() const { return started && exit_code == 0; }
};

/// Runs `argv[0]` (a path, or a name looked up on PATH) with the arguments
/// `argv[1..]`, each passed as one argument as it is: no shell ever sees
/// them, so quotes, semicolons and `$(...)` in an argument are plain text.
/// Waits for it and collects its output. Standard input is /dev/null.
ProcessResult RunProcess(const std::vector<std::string>& argv);

}  // namespace spatula
