// The `expect:` section of the schema table: per stage, the least success
// rate a run must reach, in total or at every location.
#include <algorithm>

#include <yaml-cpp/yaml.h>

#include "scenarios/scenario_schema.h"
#include "scenarios/scenario_values.h"

namespace spatula::scenarios {
namespace {

constexpr const char* kEntryForm = "{min_rate: R, on: point or lower}";

// One stage's {min_rate: R, on: point | lower}.
StageExpectation ReadExpectation(const YAML::Node& e, const std::string& at, const std::string& stage,
                                 bool per_location) {
  if (!e.IsMap()) Throw(e, at, std::string("expected a mapping ") + kEntryForm + ", got " + Show(e));
  CheckKeys(e, at + ".", {"min_rate", "on"});
  StageExpectation x;
  x.per_location = per_location;
  x.stage = stage;
  x.line = e.Mark().line + 1;
  if (!e["min_rate"]) Throw(e, at + ".min_rate", "is required: the least success rate, a number in [0, 1]");
  x.min_rate = Number(e["min_rate"], at + ".min_rate", kMinSuccessRate);
  if (const YAML::Node on = e["on"]) {
    const std::string text = Text(on, at + ".on");
    if (text != "point" && text != "lower") {
      Throw(on, at + ".on", Show(on) + " is not a bound; allowed: point (the measured rate k/n) or lower (the "
                                       "lower end of its 95 % Wilson interval)");
    }
    x.on_lower = text == "lower";
  }
  return x;
}

// {STAGE: {min_rate: R, on: ...}, ...} into scenario->expect, replacing the
// entries of the same scope.
void ReadExpectations(const YAML::Node& n, const std::string& field, bool per_location, Scenario* s) {
  if (!n.IsMap() || n.size() == 0) {
    Throw(n, field, std::string("expected a mapping {STAGE: ") + kEntryForm + ", ...}, got " + Show(n));
  }
  CheckKeys(n, field + ".", ExpectationStages(s->behavior));
  auto& all = s->expect;
  all.erase(std::remove_if(all.begin(), all.end(),
                           [per_location](const StageExpectation& x) { return x.per_location == per_location; }),
            all.end());
  for (const auto& entry : n) {
    const std::string stage = entry.first.Scalar();
    all.push_back(ReadExpectation(entry.second, field + "." + stage, stage, per_location));
  }
}

ScenarioField ExpectScope(const std::string& path, bool per_location, const std::string& doc) {
  ScenarioField f;
  f.path = path;
  f.kind = FieldKind::kExpectations;
  f.doc = doc;
  f.default_text = "none";
  f.in_json = InJson::kNever;  // it decides the exit status, not what runs
  f.read = [per_location](const YAML::Node& n, const std::string& field, Scenario* s) {
    ReadExpectations(n, field, per_location, s);
  };
  return f;
}

}  // namespace

std::vector<std::string> ExpectationStages(Behavior behavior) {
  switch (behavior) {
    case Behavior::kFlip: return {"scoop", "pickup", "flip", "flip_paper"};
    case Behavior::kTranslate: return {"legs_passed", "runs_passed"};
    case Behavior::kService: return {"flipped", "transferred"};
  }
  return {};
}

void AddExpectFields(std::vector<ScenarioField>* t) {
  ScenarioField expect;
  expect.path = "expect";
  expect.kind = FieldKind::kMapping;
  expect.in_json = InJson::kNever;
  expect.doc = "what a run must achieve: `spatula run` and `spatula service` exit 3 when an expectation fails "
               "(not in the fingerprint)";
  t->push_back(expect);
  const std::string stages =
      "stages as the report counts them: flip scoop, pickup, flip, flip_paper (chained, as Table I); translate "
      "legs_passed, runs_passed; service flipped, transferred. min_rate in [0, 1]; on: point (k/n, the default) "
      "or lower (the lower end of the 95 % Wilson interval)";
  t->push_back(ExpectScope("expect.total", false, "per stage, the least success rate of the whole run; " + stages));
  ScenarioField per_location = ExpectScope(
      "expect.per_location", true, "per stage, the least success rate at every location (each Table I row)");
  per_location.refusal[static_cast<size_t>(Behavior::kTranslate)] =
      "is for flip (a row per location); a translate run has one path: use expect.total";
  per_location.refusal[static_cast<size_t>(Behavior::kService)] =
      "is for flip (a row per location); a service run is judged over its patties: use expect.total";
  t->push_back(per_location);
}

}  // namespace spatula::scenarios
