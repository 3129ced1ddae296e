// The scenario file's schema: one table of every field, which the parser,
// the unknown-key check, the scenario's JSON (its fingerprint), the
// reference (`spatula scenario-fields`, scenarios/FIELDS.md) and field
// setting by path (a sweep's --vary) all go through.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/quantities.h"
#include "scenarios/scenario.h"

namespace YAML {
class Node;
}

namespace spatula::scenarios {

/// The kind of value a field takes.
enum class FieldKind {
  kText,          ///< one line of text
  kLongText,      ///< text, several lines allowed
  kChoice,        ///< one of the field's `choices`
  kBool,          ///< true or false
  kInteger,       ///< an integer within the quantity's range
  kIntegerRange,  ///< [lo, hi] of integers or one integer (a fixed value)
  kNumber,        ///< a number within the quantity's range
  kRange,         ///< [lo, hi] or one number (a fixed value), drawn uniformly
  kPair,          ///< two numbers
  kPoint,         ///< [x, y, z], m, world
  kPoints,        ///< a list of [x, y, z], m, world
  kPath,          ///< a file, relative to the scenario file's folder
  kMapping,       ///< a mapping of the fields whose paths it prefixes
  kList,          ///< a list of mappings of the fields under PATH[]
  kSweepLevels,   ///< a mapping of sweepable field paths to lists of levels
  kExpectations,  ///< a mapping of stage names to {min_rate: R, on: point | lower}
};
/// "number", "[lo, hi] or number", ... as the reference names a kind.
const char* FieldKindName(FieldKind kind);

/// When a field is part of the scenario's JSON (ScenarioJson, and so of
/// its fingerprint).
enum class InJson {
  kNever,      ///< it does not decide the results (description, timeouts)
  kAlways,     ///< always, null when unset
  kWhenTaken,  ///< only in a scenario whose behaviour takes it (service fields)
  kWhenSet,    ///< only when set (a field added later: older fingerprints hold)
};

/// One field of a scenario file.
struct ScenarioField {
  /// "trials", "perturb.blade_friction"; a list element's field is
  /// "burgers[].at_s".
  std::string path;
  FieldKind kind = FieldKind::kNumber;
  /// Range and unit of a numeric field (and each coordinate of a point);
  /// null for the others.
  const Quantity* quantity = nullptr;
  std::vector<std::string> choices;  ///< a kChoice field's names
  std::string doc;                   ///< one line for the reference
  /// Per Behavior (flip, translate, service): why a file of that behaviour
  /// may not set the field; empty: it takes it.
  std::array<std::string, 3> refusal;
  /// What is said when a file whose behaviour takes the field lacks it;
  /// empty: the field is optional.
  std::string required;
  /// The default as the reference says it; empty: the field's JSON in a
  /// default Scenario.
  std::string default_text;
  /// A sweep may set it on a parsed scenario (SetScenarioField).
  bool sweepable = false;
  InJson in_json = InJson::kAlways;
  /// Where ScenarioJson puts it (a JSON pointer); empty: at `path`.
  std::string json_pointer;
  /// Reads the value at `node` into `*scenario`; `field` names it in
  /// messages (a list element's has its index). Throws the parser's error
  /// with the field, the value and what is allowed. Unset for a mapping
  /// that has no other form.
  std::function<void(const YAML::Node& node, const std::string& field, Scenario* scenario)> read;
  /// After the field (a mapping: after its fields) is read: checks of the
  /// whole (the realism profile's IsValid).
  std::function<void(const YAML::Node& node, const std::string& field, Scenario* scenario)> finish;
  /// Its value as ScenarioJson records it; nullopt: unset.
  std::function<std::optional<nlohmann::json>(const Scenario& scenario)> json;

  /// The last part of the path, as it is written in the file.
  std::string key() const;
  /// The path of the mapping that holds it ("" at the top level).
  std::string parent() const;
};

/// Every field, in the order the parser reads them and the reference lists
/// them: a mapping's or list's fields follow it.
const std::vector<ScenarioField>& ScenarioFields();
/// Appends the `expect:` section's fields to the table (expect_fields.cc).
void AddExpectFields(std::vector<ScenarioField>* table);
/// The field at `path`, or null.
const ScenarioField* FindScenarioField(const std::string& path);

/// Reads every field of the file's top-level mapping `root` into
/// `*scenario` (whose `file` is set), as the table says. Throws the
/// parser's error (scenarios/scenario_values.h).
void ReadScenarioFields(const YAML::Node& root, Scenario* scenario);

/// Reads the fields whose table parent is `parent` ("" : the top level,
/// "burgers[]": a patty's) from `map` into `*scenario`, after checking its
/// keys; `prefix` is what messages put before a key ("burgers[2]."). A
/// field's behaviour refusal, a missing required field and a bad value
/// throw the parser's error.
void ReadScenarioMapping(const YAML::Node& map, const std::string& parent, const std::string& prefix,
                         Scenario* scenario);

/// The fields of `scenario` that decide its results, as JSON; the
/// fingerprint is its text.
nlohmann::json ScenarioJson(const Scenario& scenario);

/// The paths a sweep may vary: every field of `perturb`, `belief`,
/// `realism` and `planner`.
std::vector<std::string> SweepableFieldPaths();

/// Sets the field at `path` (one of SweepableFieldPaths) of a parsed
/// scenario to `value`, with the parser's checks: false, with "PATH: what
/// is wrong; allowed: ..." in `*error` and `*scenario` unchanged, on a bad
/// value, an unknown path (with a "did you mean") or a field the
/// scenario's behaviour does not take. A realism field other than
/// `realism.profile` marks the profile "+overrides"; `realism.profile`
/// replaces the whole profile.
bool SetScenarioField(Scenario* scenario, const std::string& path, const YAML::Node& value, std::string* error);
/// The same with the value as YAML text ("0.4", "[0.3, 0.5]", "paper").
bool SetScenarioFieldFromText(Scenario* scenario, const std::string& path, const std::string& value,
                              std::string* error);

/// The reference of every field as Markdown (scenarios/FIELDS.md is this
/// text; `spatula scenario-fields` prints it).
std::string ScenarioFieldsMarkdown();

}  // namespace spatula::scenarios
