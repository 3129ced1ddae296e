// What the schema table drives: reading a file's mappings, the scenario's
// JSON and fingerprint, and setting one field by its path.
#include <algorithm>

#include <yaml-cpp/yaml.h>

#include "common/demand.h"
#include "scenarios/scenario_schema.h"
#include "scenarios/scenario_values.h"

namespace spatula::scenarios {
namespace {

using Json = nlohmann::json;

// The fields of the mapping at table path `parent`, in table order.
std::vector<const ScenarioField*> FieldsOf(const std::string& parent) {
  std::vector<const ScenarioField*> out;
  for (const ScenarioField& f : ScenarioFields()) {
    if (f.parent() == parent) out.push_back(&f);
  }
  return out;
}

// Why a scenario of `behavior` may not set `f`; empty when it may.
const std::string& Refusal(const ScenarioField& f, Behavior behavior) {
  return f.refusal[static_cast<size_t>(behavior)];
}

bool TakenByAll(const ScenarioField& f) {
  return std::all_of(f.refusal.begin(), f.refusal.end(), [](const std::string& r) { return r.empty(); });
}

// One present field: a mapping's fields (or its other form), else its value.
void ReadField(const ScenarioField& f, const YAML::Node& node, const std::string& field, Scenario* s) {
  if (f.kind == FieldKind::kMapping && node.IsMap()) {
    ReadScenarioMapping(node, f.path, field + ".", s);
  } else if (f.read) {
    f.read(node, field, s);
  } else {
    Throw(node, field, "expected a mapping, got " + Show(node));
  }
  if (f.finish) f.finish(node, field, s);
}

// The profile's per-joint nominal friction: in its JSON, not set by a file.
void AddNominalJointFriction(const trials::RealismProfile& p, Json* realism) {
  Json viscous = Json::array(), coulomb = Json::array();
  for (int i = 0; i < kNumJoints; ++i) {
    viscous.push_back(p.joint_viscous_nm_s_per_rad[i]);
    coulomb.push_back(p.joint_coulomb_nm[i]);
  }
  (*realism)["joint_viscous_nm_s_per_rad"] = viscous;
  (*realism)["joint_coulomb_nm"] = coulomb;
}

// The JSON of the fields under `parent`, by key; unset ones null if
// `with_unset` (except those in the JSON only when set).
Json SectionJson(const Scenario& s, const std::string& parent, bool with_unset) {
  Json j = Json::object();
  for (const ScenarioField* f : FieldsOf(parent)) {
    if (!f->json) continue;
    if (const std::optional<Json> v = f->json(s)) {
      j[f->key()] = *v;
    } else if (with_unset && f->in_json != InJson::kWhenSet) {
      j[f->key()] = nullptr;
    }
  }
  return j;
}

// "PATH: not a field ...; allowed: ..." with the nearest sweepable path.
std::string NotSweepable(const std::string& path) {
  const std::vector<std::string> paths = SweepableFieldPaths();
  std::string message = UnknownKeyMessage(path, paths);
  return path + ": not a field a sweep may vary: " + message;
}

}  // namespace

void ReadScenarioMapping(const YAML::Node& map, const std::string& parent, const std::string& prefix, Scenario* s) {
  const std::vector<const ScenarioField*> fields = FieldsOf(parent);
  std::vector<std::string> keys;
  for (const ScenarioField* f : fields) keys.push_back(f->key());
  CheckKeys(map, prefix, keys);
  // A field every behaviour needs is reported where it is missing; one that
  // only this behaviour needs, after the keys the behaviour refuses (a
  // flip file with waypoints is told about them, not only that it lacks
  // locations).
  const ScenarioField* missing = nullptr;
  for (const ScenarioField* f : fields) {
    const std::string key = f->key(), field = prefix + key;
    const std::string& refusal = Refusal(*f, s->behavior);
    const YAML::Node node = map[key];
    if (!node) {
      if (f->required.empty() || !refusal.empty()) continue;
      if (TakenByAll(*f)) Throw(map, field, f->required);
      if (missing == nullptr) missing = f;
      continue;
    }
    if (!refusal.empty()) Throw(node, field, refusal);
    ReadField(*f, node, field, s);
  }
  if (missing != nullptr) Throw(map, prefix + missing->key(), missing->required);
}

void ReadScenarioFields(const YAML::Node& root, Scenario* s) { ReadScenarioMapping(root, "", "", s); }

nlohmann::json ScenarioJson(const Scenario& s) {
  Json j;
  for (const ScenarioField& f : ScenarioFields()) {
    if (f.in_json == InJson::kNever || !f.json) continue;
    if (f.in_json == InJson::kWhenTaken && !Refusal(f, s.behavior).empty()) continue;
    const std::optional<Json> v = f.json(s);
    if (!v && f.in_json == InJson::kWhenSet) continue;
    std::string pointer = f.json_pointer;
    if (pointer.empty()) {
      pointer = "/" + f.path;
      std::replace(pointer.begin(), pointer.end(), '.', '/');
    }
    j[Json::json_pointer(pointer)] = v ? *v : Json();
  }
  AddNominalJointFriction(s.realism, &j["realism"]);
  return j;
}

std::string ScenarioFingerprint(const Scenario& s) {
  // Replace, not throw: the parser admits only UTF-8, but a Scenario may be
  // built by other code.
  return ScenarioJson(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

nlohmann::json PlannerSpecJson(const PlannerSpec& spec, bool with_unset) {
  Scenario s;
  s.planner = spec;
  return SectionJson(s, "planner", with_unset);
}

nlohmann::json RealismProfileJson(const trials::RealismProfile& profile) {
  Scenario s;
  s.realism = profile;
  Json j = SectionJson(s, "realism", /*with_unset=*/true);
  AddNominalJointFriction(profile, &j);
  return j;
}

nlohmann::json ServiceSpecJson(const Scenario& s) {
  if (s.behavior != Behavior::kService) return Json::object();
  return ScenarioJson(s)["service"];
}

std::vector<std::string> SweepableFieldPaths() {
  std::vector<std::string> paths;
  for (const ScenarioField& f : ScenarioFields()) {
    if (f.sweepable) paths.push_back(f.path);
  }
  return paths;
}

bool SetScenarioField(Scenario* scenario, const std::string& path, const YAML::Node& value, std::string* error) {
  SPATULA_DEMAND(scenario != nullptr && error != nullptr);
  const ScenarioField* field = FindScenarioField(path);
  if (field == nullptr || !field->sweepable) {
    *error = NotSweepable(path);
    return false;
  }
  // On a copy: a refused value leaves the scenario as it was.
  Scenario s = *scenario;
  try {
    const ScenarioField* section = FindScenarioField(field->parent());
    for (const ScenarioField* f : {section, field}) {
      if (f != nullptr && !Refusal(*f, s.behavior).empty()) {
        throw ScenarioError{0, 0, f->path, Refusal(*f, s.behavior)};
      }
    }
    field->read(value, path, &s);
    if (field->finish) field->finish(value, path, &s);
    if (section != nullptr && section->finish) section->finish(value, section->path, &s);
  } catch (const ScenarioError& e) {
    *error = e.field + ": " + e.what;
    return false;
  } catch (const YAML::Exception& e) {
    *error = path + ": " + e.msg;
    return false;
  }
  *scenario = std::move(s);
  return true;
}

bool SetScenarioFieldFromText(Scenario* scenario, const std::string& path, const std::string& value,
                              std::string* error) {
  SPATULA_DEMAND(error != nullptr);
  YAML::Node node;
  try {
    node = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    *error = path + ": the value is not valid YAML: " + e.msg;
    return false;
  }
  return SetScenarioField(scenario, path, node, error);
}

}  // namespace spatula::scenarios
