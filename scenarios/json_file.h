#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace spatula::scenarios {

/// Reads the JSON document in `path` (a run folder's report.json,
/// scenario.json, run.json, a sweep cell's report). False, with `*error`
/// naming the path and what was wrong (missing or unreadable, or not JSON
/// with the parser's message), and `*out` untouched in meaning.
bool ReadJsonFile(const std::filesystem::path& path, nlohmann::json* out, std::string* error);

}  // namespace spatula::scenarios
