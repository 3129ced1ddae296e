// MergeLogs: each log a cursor yielding its lines in index order (straight
// through the file, or through a sorted offset table when the log is out of
// order), and a k-way merge over the cursors into the merged log.
#include "scenarios/log_merge.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <queue>
#include <utility>

#include <nlohmann/json.hpp>

namespace spatula::scenarios {
namespace {

// The unit index a log line holds under `key`, or false (a torn or foreign line).
bool LineIndex(const std::string& line, const std::string& key, long long* index) {
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return false;
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number_integer()) return false;
  *index = it->get<long long>();
  return true;
}

// One log's lines in ascending index order.
class LogCursor {
 public:
  LogCursor(std::string path, std::string key) : path_(std::move(path)), key_(std::move(key)) {}

  // Opens the log and finds whether its lines are in order; builds the
  // offset table when they are not. False when it cannot be read.
  bool Open(long long* unreadable, std::string* error) {
    in_.open(path_, std::ios::binary);
    if (!in_) {
      *error = "cannot read " + path_;
      return false;
    }
    std::string line;
    long long last = -1, index = 0;
    bool ascending = true;
    while (ReadLine(&line)) {
      if (LineIndex(line, key_, &index)) {
        ascending = ascending && index >= last;
        last = index;
      } else {
        ++*unreadable;
      }
    }
    if (in_.bad()) {
      *error = "cannot read " + path_;
      return false;
    }
    if (!ascending) {
      // Every line's offset again, now that the log is known to need them.
      Rewind();
      std::vector<std::pair<long long, std::streamoff>> table;
      std::streamoff at = 0;
      while (ReadLine(&line)) {
        if (LineIndex(line, key_, &index)) table.emplace_back(index, at);
        at = in_.tellg();
      }
      std::stable_sort(table.begin(), table.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      table_ = std::move(table);
      sorted_ = true;
    }
    Rewind();
    return true;
  }

  // The next line in index order and its index; false at the end.
  bool Next(std::string* line, long long* index) {
    if (sorted_) {
      if (next_ >= table_.size()) return false;
      in_.clear();
      in_.seekg(table_[next_].second);
      *index = table_[next_++].first;
      return ReadLine(line);
    }
    while (ReadLine(line)) {
      if (LineIndex(*line, key_, index)) return true;
    }
    return false;
  }

 private:
  // A whole line (one that ends in a newline); a last line cut short is none.
  bool ReadLine(std::string* line) {
    if (!std::getline(in_, *line)) return false;
    return !in_.eof();
  }
  void Rewind() {
    in_.clear();
    in_.seekg(0);
  }

  std::string path_, key_;
  std::ifstream in_;
  bool sorted_ = false;
  std::vector<std::pair<long long, std::streamoff>> table_;
  size_t next_ = 0;
};

// A cursor's current line, ordered for the merge's min-heap by index, then log.
struct Head {
  long long index;
  size_t log;
  std::string line;
  bool operator>(const Head& o) const { return index != o.index ? index > o.index : log > o.log; }
};

}  // namespace

void NamedUnits::Add(long long index) {
  ++count;
  if (first.size() < kMaxNamedUnits) first.push_back(index);
}

std::string NamedUnits::Describe() const {
  if (count == 0) return "none";
  std::string s = std::to_string(count) + " (";
  for (size_t k = 0; k < first.size(); ++k) s += (k ? ", " : "") + std::to_string(first[k]);
  if (count > static_cast<long long>(first.size())) {
    s += ", and " + std::to_string(count - static_cast<long long>(first.size())) + " more";
  }
  return s + ")";
}

bool MergeLogs(const std::vector<std::string>& logs, const std::string& index_key, long long num_units,
               const std::string& out_path, LogMergeResult* result, std::string* error) {
  *result = LogMergeResult();
  std::vector<std::unique_ptr<LogCursor>> cursors;
  std::priority_queue<Head, std::vector<Head>, std::greater<Head>> heads;
  for (size_t k = 0; k < logs.size(); ++k) {
    cursors.push_back(std::make_unique<LogCursor>(logs[k], index_key));
    if (!cursors.back()->Open(&result->unreadable_lines, error)) return false;
    Head h{0, k, {}};
    if (cursors.back()->Next(&h.line, &h.index)) heads.push(std::move(h));
  }
  std::ofstream out(out_path, std::ios::binary | std::ios::trunc);
  if (!out) {
    *error = "cannot write " + out_path;
    return false;
  }
  // The smallest head goes out; a gap before it is missing units, a repeat
  // of the last index written is a duplicate.
  long long next_expected = 0, last_written = -1;
  while (!heads.empty()) {
    Head h = heads.top();
    heads.pop();
    if (h.index < 0 || h.index >= num_units) {
      result->out_of_range.Add(h.index);
    } else if (h.index == last_written) {
      result->duplicated.Add(h.index);
    } else {
      for (; next_expected < h.index; ++next_expected) result->missing.Add(next_expected);
      out << h.line << '\n';
      ++result->written;
      last_written = h.index;
      next_expected = h.index + 1;
    }
    if (cursors[h.log]->Next(&h.line, &h.index)) heads.push(std::move(h));
  }
  for (; next_expected < num_units; ++next_expected) result->missing.Add(next_expected);
  out.flush();
  if (!out) {
    *error = "cannot write " + out_path;
    return false;
  }
  return true;
}

}  // namespace spatula::scenarios
