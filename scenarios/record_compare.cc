#include "scenarios/record_compare.h"

#include <algorithm>
#include <map>

namespace spatula::scenarios {
namespace {

// JSON pointer -> value text of every leaf (scalars, empty arrays and
// objects) of `j`.
void Flatten(const nlohmann::json& j, const std::string& pointer, std::map<std::string, std::string>* out) {
  if (j.is_object() && !j.empty()) {
    for (const auto& [key, value] : j.items()) Flatten(value, pointer + "/" + key, out);
  } else if (j.is_array() && !j.empty()) {
    for (size_t i = 0; i < j.size(); ++i) Flatten(j[i], pointer + "/" + std::to_string(i), out);
  } else {
    (*out)[pointer.empty() ? "/" : pointer] = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
}

}  // namespace

const std::vector<std::string>& WallClockFields() {
  static const std::vector<std::string> fields = {
      "solve_time_s",     "wall_time_s",        "forward_model_s", "planning_time_s",   "plan_s",
      "landing_aim_replans_s", "total_s",       "process_wall_s",  "longest_planning_s", "trial_wall_time_s",
      "planning_s",       "wall_s",             "run_wall_s",      "longest_plan_wait_s",
      "cpu_time_s",       "trial_cpu_time_s",
      // service.json's totals: the shifts' planning and wall times, summarised.
      "planning_s_per_shift", "wall_s_per_shift"};
  return fields;
}

const std::vector<std::string>& ArtifactFields() {
  static const std::vector<std::string> fields = {"frames_error", "plots", "fig7", "records_csv",
                                                  "video", "video_error"};
  return fields;
}

bool IsUncomparedField(const std::string& key) {
  const auto has = [&key](const std::vector<std::string>& v) { return std::find(v.begin(), v.end(), key) != v.end(); };
  return has(WallClockFields()) || has(ArtifactFields());
}

nlohmann::json ComparableRecord(const nlohmann::json& j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : j.items()) {
      if (!IsUncomparedField(key)) out[key] = ComparableRecord(value);
    }
    return out;
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const nlohmann::json& v : j) out.push_back(ComparableRecord(v));
    return out;
  }
  return j;
}

std::vector<FieldDifference> CompareRecords(const nlohmann::json& stored, const nlohmann::json& replayed) {
  std::map<std::string, std::string> a, b;
  Flatten(ComparableRecord(stored), "", &a);
  Flatten(ComparableRecord(replayed), "", &b);
  std::vector<FieldDifference> out;
  const std::string kAbsent = "(absent)";
  for (const auto& [pointer, value] : a) {
    const auto it = b.find(pointer);
    if (it == b.end()) {
      out.push_back({pointer, value, kAbsent});
    } else if (it->second != value) {
      out.push_back({pointer, value, it->second});
    }
  }
  for (const auto& [pointer, value] : b) {
    if (!a.count(pointer)) out.push_back({pointer, kAbsent, value});
  }
  std::sort(out.begin(), out.end(), [](const FieldDifference& x, const FieldDifference& y) { return x.pointer < y.pointer; });
  return out;
}

}  // namespace spatula::scenarios
