// A shard: one of N parts of a run's units (trials, shifts, a sweep's cells
// x trials), so that N machines can run one scenario between them.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spatula::scenarios {

/// A shard folder's record of which part of the run it holds.
inline constexpr const char* kShardFileName = "shard.json";

/// Shard `index` of `count`: the units whose run-wide index is index mod
/// count. A unit's draws depend on its index alone (scenarios/draws.h), so
/// a shard's records are the unsharded run's records of those units.
struct Shard {
  int index = 0;  ///< 0 <= index < count
  int count = 1;  ///< >= 1; 1 is the whole run
  bool whole() const { return count == 1; }
  bool IsValid(std::string* error) const;
  bool operator==(const Shard& other) const { return index == other.index && count == other.count; }
};

/// Parses `--shard I/N` ("2/4"). False with a message naming --shard, the
/// value and the allowed range when it is not two integers with
/// 0 <= I < N, N >= 1.
bool ParseShard(const std::string& text, Shard* shard, std::string* error);

/// "I/N".
std::string ShardText(const Shard& shard);

/// Whether the unit of run-wide index `global_index` belongs to `shard`.
bool InShard(const Shard& shard, long long global_index);

/// The units among `indices` that are `shard`'s, in their order; a unit's
/// run-wide index is `first_global_index` + its index (a sweep cell's
/// trial t is cell * trials_per_cell + t run-wide).
std::vector<int> ShardShare(const Shard& shard, const std::vector<int>& indices, long long first_global_index = 0);

/// shard.json's content: {"shard": I, "shards": N, "first_global_index",
/// "build": {"version", "executable_digest"}} (common/build_info.h), what
/// `spatula merge` checks of each shard folder.
nlohmann::json ShardJson(const Shard& shard, long long first_global_index);
/// The shard a shard.json names; false with a message when it names none.
bool ShardFromJson(const nlohmann::json& j, Shard* shard, std::string* error);

/// Why a run folder that holds a log, and whose shard.json says `recorded`
/// (null: none), cannot resume as `shard` with `first_global_index`, or
/// empty: a shard resumes only as the same shard of the same count, and a
/// whole run never resumes into a shard's folder nor the other way round.
std::string ShardRefusal(const nlohmann::json& recorded, const Shard& shard, long long first_global_index);

}  // namespace spatula::scenarios
