#include "trials/plots.h"

#include <filesystem>

#include "common/subprocess.h"
#include "sim/model_loader.h"

namespace spatula::trials {

bool RunPlotScript(const std::string& script, const std::vector<std::string>& args, std::string* error) {
  // Debian's interpreter, which python3-matplotlib is installed for (a
  // python3 earlier on PATH may lack it).
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::vector<std::string> argv = {python, sim::ResolveRepoPath("scenarios/plots/" + script)};
  argv.insert(argv.end(), args.begin(), args.end());
  const ProcessResult r = RunProcess(argv);
  if (!r.ok()) {
    *error = script + " failed: " + r.output;
    return false;
  }
  return true;
}

}  // namespace spatula::trials
