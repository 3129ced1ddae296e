// The JSONL logs of a run's shards merged into one log in unit order,
// streaming: what `spatula merge` does to trials.jsonl and shifts.jsonl.
#pragma once

#include <string>
#include <vector>

namespace spatula::scenarios {

/// Units named in a merge's messages at most; the rest are counted.
inline constexpr size_t kMaxNamedUnits = 20;

/// Units of a merge: how many, and the first kMaxNamedUnits of them.
struct NamedUnits {
  long long count = 0;
  std::vector<long long> first;  ///< ascending, at most kMaxNamedUnits
  void Add(long long index);
  /// "3 (7, 11, 15)" or "25 (0, 4, ..., and 5 more)"; "none" when count is 0.
  std::string Describe() const;
};

/// What a merge of logs found and wrote.
struct LogMergeResult {
  long long written = 0;   ///< records in the merged log
  NamedUnits missing;      ///< indices in [0, num_units) no log holds
  NamedUnits duplicated;   ///< indices more than one record holds (the first is kept)
  NamedUnits out_of_range; ///< indices outside [0, num_units) (left out)
  long long unreadable_lines = 0;  ///< lines that are not a JSON object holding the index key (left out)
};

/// Writes `out_path`, the records of every log of `logs` in ascending order
/// of their `index_key` field ("trial", "shift"), each line as it stands in
/// its log; the units' indices are expected in [0, num_units). Streams: a
/// k-way merge holding one line per log; a log whose records are not in
/// ascending order (a shard run with --jobs > 1 logs them as they finish)
/// is read through a sorted table of its lines' (index, offset), 16 bytes
/// per record, never the records. A line cut short (no newline) or not
/// JSON is left out and counted. False, with `*error` naming the file, when
/// a log cannot be read or `out_path` written.
bool MergeLogs(const std::vector<std::string>& logs, const std::string& index_key, long long num_units,
               const std::string& out_path, LogMergeResult* result, std::string* error);

}  // namespace spatula::scenarios
