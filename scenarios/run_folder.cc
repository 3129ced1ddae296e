#include "scenarios/run_folder.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "scenarios/run_log.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

// The fingerprint DIR's scenario.json names; empty when it names none.
std::string RecordedFingerprint(const fs::path& meta) {
  std::ifstream in(meta);
  nlohmann::json m;
  try {
    in >> m;
  } catch (const nlohmann::json::exception&) {
  }
  return m.is_object() ? m.value("fingerprint", std::string()) : std::string();
}

// Why DIR cannot take this run, or empty.
std::string Refusal(const RunFolder& folder, const Scenario& scenario, bool resume) {
  std::error_code ec;
  if (fs::exists(folder.dir, ec) && !fs::is_directory(folder.dir, ec)) {
    return folder.dir.string() + " exists and is not a folder; choose another --out";
  }
  for (const char* name : {kTrialLogName, kShiftLogName}) {
    const fs::path other = folder.dir / name;
    if (other != folder.log && fs::exists(other, ec)) {
      return other.string() + " exists (another kind of run is there); choose another --out";
    }
  }
  if (fs::exists(folder.log, ec) && !resume) {
    return folder.log.string() + " exists: pass --resume to finish that run, or choose another --out";
  }
  if (resume && fs::exists(folder.meta, ec) && RecordedFingerprint(folder.meta) != ScenarioFingerprint(scenario)) {
    return "--resume: " + folder.meta.string() + " is from a different scenario (or another version of " +
           scenario.file + "); choose another --out";
  }
  return "";
}

}  // namespace

RunFolder::RunFolder(const std::string& out_dir, const std::string& log_name)
    : dir(out_dir), log(dir / log_name), meta(dir / "scenario.json") {}

int PrepareRunFolder(const RunFolder& folder, const Scenario& scenario, const std::string& scenario_text, bool resume,
                     std::string* error) {
  *error = Refusal(folder, scenario, resume);
  if (!error->empty()) return 2;
  std::error_code ec;
  fs::create_directories(folder.dir, ec);
  if (ec) {
    *error = "cannot create " + folder.dir.string() + ": " + ec.message();
    return 1;
  }
  const nlohmann::json m = {{"scenario", scenario.name}, {"file", scenario.file},
                            {"fingerprint", ScenarioFingerprint(scenario)}, {"text", scenario_text}};
  // Bytes that are not UTF-8 (the file's path comes from the command line) are replaced, not thrown on.
  return WriteFileAtomically(folder.meta.string(), m.dump(2, ' ', false, kReplaceInvalidUtf8) + "\n", error) ? 0 : 1;
}

}  // namespace spatula::scenarios
