// One JSON file read, with an error that names it.
#include "scenarios/json_file.h"

#include <fstream>

namespace spatula::scenarios {

bool ReadJsonFile(const std::filesystem::path& path, nlohmann::json* out, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read " + path.string() + ": no such file, or not readable";
    return false;
  }
  try {
    in >> *out;
  } catch (const nlohmann::json::exception& e) {
    *error = "cannot read " + path.string() + ": not JSON: " + e.what();
    return false;
  }
  return true;
}

}  // namespace spatula::scenarios
