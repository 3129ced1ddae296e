// Shards: the --shard text, each shard's share of the units, shard.json.
#include "scenarios/shard.h"

#include <cerrno>
#include <cstdlib>

#include "common/build_info.h"

namespace spatula::scenarios {
namespace {

// The integer `text` holds in full, or false.
bool WholeNumber(const std::string& text, long long* value) {
  if (text.empty() || text.size() > 12) return false;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
  }
  errno = 0;
  *value = std::strtoll(text.c_str(), nullptr, 10);
  return errno == 0;
}

}  // namespace

bool Shard::IsValid(std::string* error) const {
  std::string why;
  if (count < 1) {
    why = "--shard: the count N = " + std::to_string(count) + " must be at least 1";
  } else if (index < 0 || index >= count) {
    why = "--shard: the index I = " + std::to_string(index) + " must be in [0, " + std::to_string(count - 1) + "]";
  }
  if (error) *error = why;
  return why.empty();
}

bool ParseShard(const std::string& text, Shard* shard, std::string* error) {
  const size_t slash = text.find('/');
  long long i = 0, n = 0;
  const bool numbers = slash != std::string::npos && WholeNumber(text.substr(0, slash), &i) &&
                       WholeNumber(text.substr(slash + 1), &n);
  if (!numbers || n < 1 || n > 1000000 || i >= n) {
    *error = "--shard '" + text + "': expected I/N with N in [1, 1000000] and I in [0, N-1] (e.g. --shard 0/4)";
    return false;
  }
  shard->index = static_cast<int>(i);
  shard->count = static_cast<int>(n);
  return true;
}

std::string ShardText(const Shard& shard) { return std::to_string(shard.index) + "/" + std::to_string(shard.count); }

bool InShard(const Shard& shard, long long global_index) { return global_index % shard.count == shard.index; }

std::vector<int> ShardShare(const Shard& shard, const std::vector<int>& indices, long long first_global_index) {
  std::vector<int> share;
  for (const int i : indices) {
    if (InShard(shard, first_global_index + i)) share.push_back(i);
  }
  return share;
}

nlohmann::json ShardJson(const Shard& shard, long long first_global_index) {
  const BuildInfo& build = CurrentBuild();
  return {{"shard", shard.index},
          {"shards", shard.count},
          {"first_global_index", first_global_index},
          {"build", {{"version", build.version}, {"executable_digest", build.executable_digest}}}};
}

bool ShardFromJson(const nlohmann::json& j, Shard* shard, std::string* error) {
  if (!j.is_object() || !j.value("shard", nlohmann::json()).is_number_integer() ||
      !j.value("shards", nlohmann::json()).is_number_integer()) {
    *error = "names no shard (expected \"shard\" and \"shards\")";
    return false;
  }
  shard->index = j["shard"].get<int>();
  shard->count = j["shards"].get<int>();
  return shard->IsValid(error);
}

std::string ShardRefusal(const nlohmann::json& recorded, const Shard& shard, long long first_global_index) {
  if (recorded.is_null()) {
    return shard.whole() ? "" : "holds a whole run, not shard " + ShardText(shard) + "; choose another --out";
  }
  Shard was;
  std::string error;
  if (!ShardFromJson(recorded, &was, &error)) return std::string(kShardFileName) + " " + error;
  if (shard.whole()) {
    return "holds shard " + ShardText(was) + " of a run; merge the shards with spatula merge, or choose another --out";
  }
  if (!(was == shard) || recorded.value("first_global_index", 0LL) != first_global_index) {
    return "holds shard " + ShardText(was) + ", not " + ShardText(shard) + "; choose another --out";
  }
  return "";
}

}  // namespace spatula::scenarios
