#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spatula::scenarios {

/// Text from a scenario file or the command line is serialised with bytes
/// that are not UTF-8 replaced, never thrown on.
inline constexpr auto kReplaceInvalidUtf8 = nlohmann::json::error_handler_t::replace;

/// The records of a run's JSONL log (trials.jsonl, shifts.jsonl): every
/// complete, parseable line holding `index_key` ("trial", "shift"), in file
/// order. A last line cut short by a kill (no newline, or not JSON) is
/// dropped and truncated away, so that its unit runs again and the next
/// append starts a line of its own. A missing file holds no records.
/// `*error` is set when the file cannot be repaired.
std::vector<nlohmann::json> ReadRunLog(const std::string& path, const std::string& index_key, std::string* error);

/// A run's JSONL log open for appending: one line per record, each on the
/// disk (fsync) before the next, so that a killed run loses at most the line
/// being written.
class RunLog {
 public:
  RunLog() = default;
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;
  ~RunLog() { Close(); }
  /// Opens (creating) `path` for appending; false with a message naming it.
  bool Open(const std::string& path, std::string* error);
  /// Appends `record` as one line; false with a message naming the file.
  bool Append(const nlohmann::json& record, std::string* error);
  void Close();

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace spatula::scenarios
