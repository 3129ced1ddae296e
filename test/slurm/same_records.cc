// same_records A/trials.jsonl B/trials.jsonl: whether two logs hold the same
// records, trial by trial, the wall-clock and artifact fields aside
// (scenarios/record_compare.h); each difference printed. Exit 0 same, 1 not,
// 2 unreadable.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "scenarios/record_compare.h"
#include "scenarios/run_log.h"

namespace {

std::vector<nlohmann::json> SortedRecords(const std::string& path, std::string* error) {
  std::vector<nlohmann::json> r = spatula::scenarios::ReadRunLog(path, "trial", error);
  std::sort(r.begin(), r.end(), [](const auto& a, const auto& b) { return a["trial"] < b["trial"]; });
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: same_records A.jsonl B.jsonl\n");
    return 2;
  }
  std::string error;
  const std::vector<nlohmann::json> a = SortedRecords(argv[1], &error), b = SortedRecords(argv[2], &error);
  if (!error.empty()) {
    std::fprintf(stderr, "same_records: %s\n", error.c_str());
    return 2;
  }
  if (a.size() != b.size() || a.empty()) {
    std::fprintf(stderr, "same_records: %zu records in %s, %zu in %s\n", a.size(), argv[1], b.size(), argv[2]);
    return 1;
  }
  int differ = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    for (const spatula::scenarios::FieldDifference& d : spatula::scenarios::CompareRecords(a[i], b[i])) {
      std::fprintf(stderr, "record %zu %s: %s vs %s\n", i, d.pointer.c_str(), d.stored.c_str(), d.replayed.c_str());
      ++differ;
    }
  }
  std::printf("same_records: %zu records, %d fields differ (wall-clock fields aside)\n", a.size(), differ);
  return differ == 0 ? 0 : 1;
}
