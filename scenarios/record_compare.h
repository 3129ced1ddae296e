#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spatula::scenarios {

/// Fields of a record (at any depth) that a clock measures: they differ
/// from one run of a trial to the next, and "bit-identical" means every
/// other field is. The one list replay's comparison and the tests use.
const std::vector<std::string>& WallClockFields();

/// Fields only a trial with frames or a video writes (where its files went,
/// why they could not be written): not part of what the trial did.
const std::vector<std::string>& ArtifactFields();

/// Whether `key` is one of WallClockFields or ArtifactFields.
bool IsUncomparedField(const std::string& key);

/// `record` without the fields IsUncomparedField names, at any depth.
nlohmann::json ComparableRecord(const nlohmann::json& record);

/// One field where two records differ: its JSON pointer ("/chain/flip"),
/// and each record's value as JSON text ("(absent)" when it has none).
struct FieldDifference {
  std::string pointer;
  std::string stored;
  std::string replayed;
};

/// The fields where `stored` and `replayed` differ, the uncompared fields
/// aside, in JSON pointer order; empty when they match bit for bit (numbers
/// compare exactly, as the JSON parser reads them back).
std::vector<FieldDifference> CompareRecords(const nlohmann::json& stored, const nlohmann::json& replayed);

}  // namespace spatula::scenarios
