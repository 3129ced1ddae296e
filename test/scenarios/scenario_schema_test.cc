// The scenario schema table: every field reads from a file into the place
// its JSON reads from, setting a field by path is writing it in the file,
// the shipped scenarios keep their fingerprints, and scenarios/FIELDS.md is
// the table's current reference.
#include "scenarios/scenario_schema.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/resources.h"
#include "scenarios/scenario.h"

namespace spatula::scenarios {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// The smallest file of each behaviour (Behavior's order): its required fields only.
const char* const kBase[] = {
    "name: t\nbehavior: flip\nlocations: [[0.75, 0.0, 0.072]]\n",
    "name: t\nbehavior: translate\nwaypoints: [[0.70, -0.30, 0.13], [0.80, -0.10, 0.13]]\n",
    "name: t\nbehavior: service\nburgers: [{at_s: 0, location: [0.75, 0.0, 0.072]}]\n",
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A value within the field's allowed values, as YAML, that no default has
// (the middle of a range; a choice other than the first).
std::string SampleValue(const ScenarioField& f) {
  const Quantity* q = f.quantity;
  const double hi = q == nullptr ? 0 : std::isfinite(q->hi) ? q->hi : q->lo + 3;
  const double mid = q == nullptr ? 0 : q->lo + 0.37 * (hi - q->lo);
  switch (f.kind) {
    case FieldKind::kNumber: return nlohmann::json(mid).dump();
    case FieldKind::kRange: return "[" + nlohmann::json(mid).dump() + ", " + nlohmann::json(hi).dump() + "]";
    case FieldKind::kInteger: return std::to_string(static_cast<long long>(std::ceil(mid)));
    case FieldKind::kIntegerRange: return "[" + std::to_string(static_cast<int>(q->lo)) + ", 3]";
    case FieldKind::kBool: return "false";
    case FieldKind::kChoice: return f.choices.back();
    case FieldKind::kPair: return "[" + nlohmann::json(mid).dump() + ", " + nlohmann::json(hi).dump() + "]";
    default: return "";
  }
}

// The file `base` with `path: value` written in (nested under its mapping).
std::string WithField(const std::string& base, const std::string& path, const std::string& value) {
  const size_t dot = path.find('.');
  if (dot == std::string::npos) return base + path + ": " + value + "\n";
  return base + path.substr(0, dot) + ":\n  " + path.substr(dot + 1) + ": " + value + "\n";
}

// The first behaviour that takes `f`.
int TakingBehavior(const ScenarioField& f) {
  for (int b = 0; b < 3; ++b) {
    if (f.refusal[b].empty()) return b;
  }
  return -1;
}

std::string Pointer(const ScenarioField& f) {
  if (!f.json_pointer.empty()) return f.json_pointer;
  std::string p = "/" + f.path;
  for (char& c : p) c = c == '.' ? '/' : c;
  return p;
}

TEST(ScenarioSchemaTest, EveryFieldReadsIntoThePlaceItsJsonReadsFrom) {
  int checked = 0;
  for (const ScenarioField& f : ScenarioFields()) {
    const std::string value = SampleValue(f);
    const int b = TakingBehavior(f);
    if (value.empty() || f.path == "behavior" || b < 0 || f.path.find("[]") != std::string::npos) continue;
    const std::string text = WithField(kBase[b], f.path, value);
    std::string error;
    const std::optional<Scenario> s = ParseScenario(text, "t.yaml", &error);
    ASSERT_TRUE(s.has_value()) << f.path << ": " << error << "\n" << text;
    ASSERT_TRUE(f.json) << f.path;
    const std::optional<nlohmann::json> got = f.json(*s);
    ASSERT_TRUE(got.has_value()) << f.path;
    // What the file says, as JSON (a fixed number and [lo, hi] alike).
    const nlohmann::json written = f.kind == FieldKind::kChoice ? nlohmann::json(value) : nlohmann::json::parse(value);
    EXPECT_EQ(got->dump(), written.dump()) << f.path;
    EXPECT_NE(f.json(Scenario{}), got) << f.path << ": the sample is the default, so nothing is checked";
    if (f.in_json == InJson::kAlways || f.in_json == InJson::kWhenTaken || f.in_json == InJson::kWhenSet) {
      EXPECT_EQ(ScenarioJson(*s).at(nlohmann::json::json_pointer(Pointer(f))), *got) << f.path;
    }
    ++checked;
  }
  EXPECT_GE(checked, 40);
}

TEST(ScenarioSchemaTest, SettingAFieldByPathIsWritingItInTheFile) {
  const std::vector<std::string> paths = SweepableFieldPaths();
  for (const std::string& path : paths) {
    const ScenarioField* f = FindScenarioField(path);
    ASSERT_NE(f, nullptr) << path;
    const int b = TakingBehavior(*f);
    const std::string value = SampleValue(*f);
    ASSERT_FALSE(value.empty()) << path;
    std::string error;
    std::optional<Scenario> set = ParseScenario(kBase[b], "t.yaml", &error);
    ASSERT_TRUE(set.has_value()) << error;
    ASSERT_TRUE(SetScenarioFieldFromText(&*set, path, value, &error)) << path << ": " << error;
    const std::optional<Scenario> written = ParseScenario(WithField(kBase[b], path, value), "t.yaml", &error);
    ASSERT_TRUE(written.has_value()) << path << ": " << error;
    EXPECT_EQ(ScenarioFingerprint(*set), ScenarioFingerprint(*written)) << path;
  }
}

TEST(ScenarioSchemaTest, SweepsVaryTheFieldsOfPerturbBeliefRealismAndPlanner) {
  const std::vector<std::string> paths = SweepableFieldPaths();
  const std::set<std::string> all(paths.begin(), paths.end());
  EXPECT_EQ(all.size(), paths.size());
  for (const char* path : {"perturb.blade_friction", "belief.grill_height_m", "realism.profile",
                           "realism.control_delay_steps", "realism.burger_thickness_m", "planner.flip_max_height_m",
                           "planner.linear_solver"}) {
    EXPECT_EQ(all.count(path), 1u) << path;
  }
  for (const char* path : {"trials", "seed", "perturb", "burgers[].at_s", "model", "name"}) {
    EXPECT_EQ(all.count(path), 0u) << path;
  }
}

TEST(ScenarioSchemaTest, ABadValueByPathIsRefusedWithTheParsersMessageAndChangesNothing) {
  std::string error;
  std::optional<Scenario> s = ParseScenario(kBase[0], "t.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  const std::string before = ScenarioFingerprint(*s);
  EXPECT_FALSE(SetScenarioFieldFromText(&*s, "perturb.blade_friction", "[0.35, 5]", &error));
  EXPECT_EQ(error, "perturb.blade_friction[1]: blade_friction = 5 is out of range [0.05, 2]");
  EXPECT_FALSE(SetScenarioFieldFromText(&*s, "perturb.blade_friction", "[0.5, 0.35]", &error));
  EXPECT_THAT(error, StartsWith("perturb.blade_friction: [0.5, 0.35] is inverted"));
  EXPECT_FALSE(SetScenarioFieldFromText(&*s, "planner.cost", "cheap", &error));
  EXPECT_EQ(error, "planner.cost: expected natural or paper, got 'cheap'");
  EXPECT_FALSE(SetScenarioFieldFromText(&*s, "realism.control_delay_steps", "11", &error));
  EXPECT_THAT(error, HasSubstr("control_delay_steps = 11 is out of range [0, 10]"));
  EXPECT_FALSE(SetScenarioFieldFromText(&*s, "belief.burger_mass_kg", "[0.1", &error));
  EXPECT_THAT(error, StartsWith("belief.burger_mass_kg: the value is not valid YAML"));
  EXPECT_FALSE(SetScenarioFieldFromText(&*s, "perturb.blade_fricton", "0.4", &error));
  EXPECT_THAT(error, AllOf(StartsWith("perturb.blade_fricton: not a field a sweep may vary"),
                           HasSubstr("did you mean 'perturb.blade_friction'?")));
  EXPECT_FALSE(SetScenarioFieldFromText(&*s, "trials", "3", &error));
  EXPECT_THAT(error, AllOf(StartsWith("trials: not a field a sweep may vary"), HasSubstr("allowed: perturb.")));
  EXPECT_EQ(ScenarioFingerprint(*s), before);
  // A translate scenario takes no planner options, as in its file.
  std::optional<Scenario> t = ParseScenario(kBase[1], "t.yaml", &error);
  ASSERT_TRUE(t.has_value()) << error;
  EXPECT_FALSE(SetScenarioFieldFromText(&*t, "planner.scoop_press_m", "0.001", &error));
  EXPECT_EQ(error, "planner: is for flip and service scenarios (it sets flip options)");
}

// What a command line may pass: any text either sets the field or is
// refused with a message that names it; nothing throws.
TEST(ScenarioSchemaTest, AnyValueByPathIsSetOrRefusedWithTheFieldNamed) {
  const std::string deep = std::string(5000, '[') + std::string(5000, ']');
  const std::vector<std::string> values = {"", "~", ".nan", "-.inf", "1e400", "[", "{a: 1}", "[1, 2, 3]", "[2, 1]",
                                           "\"\\x1b\"", "\xff", std::string(100000, '7'), deep, "yes", "paper"};
  std::string error;
  const std::optional<Scenario> base = ParseScenario(kBase[0], "t.yaml", &error);
  ASSERT_TRUE(base.has_value()) << error;
  for (const std::string& path : SweepableFieldPaths()) {
    for (const std::string& value : values) {
      Scenario s = *base;
      bool set = false;
      EXPECT_NO_THROW(set = SetScenarioFieldFromText(&s, path, value, &error)) << path << " = " << value.substr(0, 40);
      if (!set) {
        EXPECT_THAT(error, StartsWith(path.substr(0, path.find('.')))) << value.substr(0, 40);
        EXPECT_LT(error.size(), 600u) << path;
        EXPECT_EQ(ScenarioFingerprint(s), ScenarioFingerprint(*base)) << path;
      }
    }
  }
}

TEST(ScenarioSchemaTest, ARealismValueByPathOverridesTheProfileAndAProfileReplacesIt) {
  std::string error;
  std::optional<Scenario> s = ParseScenario(kBase[0], "t.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  ASSERT_TRUE(SetScenarioFieldFromText(&*s, "realism.pixel_noise_grey", "4", &error)) << error;
  ASSERT_TRUE(SetScenarioFieldFromText(&*s, "realism.control_delay_steps", "[0, 3]", &error)) << error;
  EXPECT_EQ(s->realism.name, "paper+overrides");
  EXPECT_EQ(s->realism.pixel_noise_grey, 4);
  EXPECT_EQ(s->realism.control_delay_max_steps, 3);
  ASSERT_TRUE(SetScenarioFieldFromText(&*s, "realism.profile", "ideal", &error)) << error;
  EXPECT_EQ(s->realism.name, "ideal");
  EXPECT_EQ(s->realism.pixel_noise_grey, 0);
  EXPECT_FALSE(SetScenarioFieldFromText(&*s, "realism.profile", "perfect", &error));
  EXPECT_EQ(error, "realism.profile: 'perfect' is not a realism profile; allowed: paper, ideal, industrial");
}

// Run folders are resumed by fingerprint: the shipped scenarios' must not
// change. test/scenarios/shipped_fingerprints.json holds them as released.
TEST(ScenarioSchemaTest, TheShippedScenariosKeepTheirFingerprints) {
  const nlohmann::json recorded =
      nlohmann::json::parse(ReadFile(FindResource("test/scenarios/shipped_fingerprints.json")));
  ASSERT_GE(recorded.size(), 9u);
  for (const auto& [name, fingerprint] : recorded.items()) {
    std::string error;
    const std::optional<Scenario> s = LoadScenario(FindResource("scenarios/" + name), &error);
    ASSERT_TRUE(s.has_value()) << error;
    EXPECT_EQ(ScenarioFingerprint(*s), fingerprint.get<std::string>())
        << name << ": its fingerprint changed, so `spatula run --resume` refuses its existing run folders";
  }
}

TEST(ScenarioSchemaTest, TheCommittedReferenceIsCurrent) {
  const std::string committed = ReadFile(FindResource("scenarios/FIELDS.md"));
  EXPECT_EQ(committed, ScenarioFieldsMarkdown())
      << "scenarios/FIELDS.md is not the schema table's reference; regenerate it with: "
         "build/release/spatula scenario-fields > scenarios/FIELDS.md";
}

TEST(ScenarioSchemaTest, TheReferenceNamesEveryFieldWithItsRangeAndDefault) {
  const std::string md = ScenarioFieldsMarkdown();
  for (const ScenarioField& f : ScenarioFields()) EXPECT_THAT(md, HasSubstr("| `" + f.path + "` |"));
  EXPECT_THAT(md, HasSubstr("| `perturb.blade_friction` | number or [lo, hi] |  | [0.05, 2] | the model's | all |"));
  EXPECT_THAT(md, HasSubstr("| `trials` | integer |  | [1, 1000] | 1 | flip, translate |"));
  EXPECT_THAT(md, HasSubstr("| `planner.flip_max_height_m` | number | m | [0.15, 1] | the planner's, 0.27 |"));
  EXPECT_THAT(md, HasSubstr("| `realism.control_delay_steps` | integer or [lo, hi] |  | [0, 10] | [1, 2] |"));
}

}  // namespace
}  // namespace spatula::scenarios
