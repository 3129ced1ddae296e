// The reference of every scenario field, generated from the schema table
// (scenarios/FIELDS.md; `spatula scenario-fields`).
#include <sstream>

#include <fmt/format.h>

#include "scenarios/scenario_schema.h"

namespace spatula::scenarios {
namespace {

using Json = nlohmann::json;

// A default as the reference writes it: numbers short, lists in brackets.
std::string ValueText(const Json& v) {
  if (v.is_number_float()) return fmt::format("{:g}", v.get<double>());
  if (v.is_string()) return v.get<std::string>().empty() ? "empty" : v.get<std::string>();
  if (v.is_array()) {
    if (v.empty()) return "none";
    std::string out = "[";
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + ValueText(v[i]);
    return out + "]";
  }
  return v.dump();
}

std::string DefaultText(const ScenarioField& f) {
  if (!f.default_text.empty()) return f.default_text;
  if (!f.required.empty()) return "required";
  if (!f.json) return "";
  const std::optional<Json> v = f.json(Scenario{});
  return v ? ValueText(*v) : "unset";
}

std::string UnitText(const ScenarioField& f) { return f.quantity != nullptr ? f.quantity->unit : ""; }

// The allowed values, without the unit (it has its own column).
std::string AllowedText(const ScenarioField& f) {
  if (!f.choices.empty()) {
    std::string out;
    for (const std::string& c : f.choices) out += (out.empty() ? "" : ", ") + c;
    return out;
  }
  if (f.quantity == nullptr) return "";
  Quantity bare = *f.quantity;
  bare.unit = "";
  return RangeText(bare) + (f.kind == FieldKind::kPoint || f.kind == FieldKind::kPoints ? " each" : "");
}

// The behaviours that take the field: "all", or "flip, service".
std::string BehaviorsText(const ScenarioField& f) {
  std::string out;
  int taken = 0;
  for (const Behavior b : {Behavior::kFlip, Behavior::kTranslate, Behavior::kService}) {
    if (!f.refusal[static_cast<size_t>(b)].empty()) continue;
    out += (out.empty() ? "" : ", ") + std::string(BehaviorName(b));
    ++taken;
  }
  return taken == 3 ? "all" : out;
}

// A table cell: '|' would end it.
std::string Cell(std::string text) {
  for (size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2)) text.replace(at, 1, "\\|");
  return text;
}

}  // namespace

std::string ScenarioFieldsMarkdown() {
  std::ostringstream md;
  md << "# Scenario fields\n\n"
        "Every field of a scenario file (`scenarios/*.yaml`), as the parser reads it. Generated from the schema "
        "table in `scenarios/scenario_schema.cc`: regenerate with `spatula scenario-fields > scenarios/FIELDS.md`.\n\n"
        "A field under a mapping is written nested (`perturb:` then `  blade_friction: [0.35, 0.5]`); a list's "
        "fields are written in each of its elements (`burgers[].at_s`). A range `[lo, hi]` is drawn uniformly per "
        "trial; one number is a fixed value. A file of a behaviour the field is not for is refused. The fields "
        "of `perturb`, `belief`, `realism` and `planner` may also be set by path on a parsed scenario "
        "(`SetScenarioField`, for sweeps). Realism values default to the `paper` profile's.\n\n"
        "| field | type | unit | allowed | default | for | what it is |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const ScenarioField& f : ScenarioFields()) {
    md << "| `" << f.path << "` | " << FieldKindName(f.kind) << " | " << UnitText(f) << " | " << Cell(AllowedText(f))
       << " | " << Cell(DefaultText(f)) << " | " << BehaviorsText(f) << " | " << Cell(f.doc) << " |\n";
  }
  return md.str();
}

}  // namespace spatula::scenarios
