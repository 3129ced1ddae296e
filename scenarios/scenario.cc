#include "scenarios/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "common/demand.h"
#include "common/quantities.h"
#include "common/utf8.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"  // kDefaultModelPath
#include "trials/reachability.h"

namespace spatula::scenarios {
namespace {

// A problem with the file: where, which field, what.
struct ScenarioError {
  int line = 0, column = 0;  // 1-based; 0 = not known (reported at the file's start)
  std::string field, what;
};

// Lists of points longer than this are refused: every location is checked
// for reach (every waypoint by inverse kinematics) before a run starts.
constexpr size_t kMaxPoints = 1000;
// Values quoted in messages are cut to this many bytes.
constexpr size_t kMaxQuotedBytes = 60;
// Keys longer than this get no "did you mean" (the edit distance is quadratic).
constexpr size_t kMaxSuggestedKeyBytes = 64;
// The kitchen's side table that finished patties go on (sim/models/kitchen.xml).
constexpr const char* kTrayGeomName = "tray";

// The 1-based line and column (in bytes, as yaml-cpp counts) of byte `offset`.
ScenarioError At(const std::string& text, size_t offset, const std::string& field, const std::string& what) {
  ScenarioError e{1, 1, field, what};
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++e.line;
      e.column = 1;
    } else {
      ++e.column;
    }
  }
  return e;
}

// What yaml-cpp is given must be text a person wrote: at most
// kMaxScenarioBytes, valid UTF-8 (anything else would be read by yaml-cpp,
// then fail to serialise into DIR/scenario.json), and free of control
// characters (YAML forbids them; yaml-cpp reads 0x04 as the end of the file).
void CheckText(const std::string& text) {
  if (text.size() > kMaxScenarioBytes) {
    throw At(text, kMaxScenarioBytes, "(file)",
             "the file is longer than " + std::to_string(kMaxScenarioBytes) +
                 " bytes (it has " + std::to_string(text.size()) + "); a scenario file is a few kilobytes");
  }
  const size_t bad = FindInvalidUtf8(text);
  if (bad != std::string::npos) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[bad]));
    throw At(text, bad, "(file)",
             std::string("the text is not valid UTF-8 (byte ") + byte +
                 "); save the file as UTF-8 (YAML is Unicode text, and the file's text is copied into the run's "
                 "scenario.json)");
  }
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    // C0 controls other than tab and line ends, DEL, and C1 controls (U+0080..U+009F, UTF-8 0xC2 0x80..0x9F).
    const bool c1 = c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) <= 0x9F;
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F || c1) {
      char code[16];
      std::snprintf(code, sizeof code, "U+%04X", c1 ? static_cast<unsigned char>(text[i + 1]) : c);
      throw At(text, i, "(file)",
               std::string("control character ") + code + " is not allowed in a scenario file (YAML text is "
               "printable characters, tabs and line breaks)");
    }
  }
}

[[noreturn]] void Throw(const YAML::Node& at, const std::string& field, const std::string& what) {
  const YAML::Mark m = at.Mark();
  throw ScenarioError{m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, field, what};
}

std::string Show(const YAML::Node& node) {
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    const std::string_view quoted = Utf8Prefix(s, kMaxQuotedBytes);
    if (quoted.size() == s.size()) return "'" + s + "'";
    return "'" + std::string(quoted) + "...' (" + std::to_string(s.size()) + " bytes)";
  }
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

// Levenshtein distance, for "did you mean".
int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

void CheckKeys(const YAML::Node& map, const std::string& prefix, const std::vector<std::string>& allowed) {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) Throw(key, prefix.empty() ? "(key)" : prefix, "keys must be plain names");
    const std::string k = key.Scalar();
    if (!seen.insert(k).second) Throw(key, prefix + k, "appears twice");
    bool known = false;
    std::string best;
    int best_d = 1 << 20;
    for (const std::string& a : allowed) {
      if (a == k) known = true;
      if (k.size() > kMaxSuggestedKeyBytes) continue;
      const int d = EditDistance(a, k);
      if (d < best_d) best_d = d, best = a;
    }
    if (!known) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Throw(key, prefix + std::string(Utf8Prefix(k, kMaxQuotedBytes)) + (k.size() > kMaxQuotedBytes ? "..." : ""),
            "unknown key" + (best_d <= 3 ? " (did you mean '" + best + "'?)" : std::string()) + "; allowed: " + list);
    }
  }
}

// A number within `q`'s range (common/quantities.h), with its message.
double Number(const YAML::Node& node, const std::string& field, const Quantity& q) {
  const std::string range = RangeText(q);
  if (!node.IsScalar()) Throw(node, field, "expected a number in " + range + ", got " + Show(node));
  const std::string& s = node.Scalar();
  double v = 0;
  if (s == ".nan" || s == ".NaN" || s == ".NAN") {
    v = std::nan("");
  } else if (s == ".inf" || s == "+.inf" || s == ".Inf") {
    v = INFINITY;
  } else if (s == "-.inf" || s == "-.Inf") {
    v = -INFINITY;
  } else {
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size()) {
      Throw(node, field, "expected a number in " + range + ", got " + Show(node));
    }
  }
  std::string why;
  if (!CheckInRange(q, v, &why)) Throw(node, field, why);
  return v;
}

long long Integer(const YAML::Node& node, const std::string& field, const Quantity& q) {
  const std::string range = "an integer in " + RangeText(q);
  if (!node.IsScalar()) Throw(node, field, "expected " + range + ", got " + Show(node));
  const std::string& s = node.Scalar();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno != 0) {
    Throw(node, field, "expected " + range + ", got " + Show(node));
  }
  std::string why;
  if (!CheckInRange(q, static_cast<double>(v), &why)) Throw(node, field, why);
  return v;
}

bool Bool(const YAML::Node& node, const std::string& field) {
  const std::string s = node.IsScalar() ? node.Scalar() : "";
  if (s == "true" || s == "True" || s == "yes") return true;
  if (s == "false" || s == "False" || s == "no") return false;
  Throw(node, field, "expected true or false, got " + Show(node));
}

// Text on one line (or, with `multiline`, several), without control
// characters; an escape such as "\x1b" or "\0" in a quoted string would
// make one.
std::string Text(const YAML::Node& node, const std::string& field, bool multiline = false) {
  if (!node.IsScalar()) Throw(node, field, "expected text, got " + Show(node));
  const std::string& s = node.Scalar();
  if (FindInvalidUtf8(s) != std::string::npos) Throw(node, field, "is not valid UTF-8 text");
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\t' && !(multiline && c == '\n')) || c == 0x7F) {
      char code[16];
      std::snprintf(code, sizeof code, "U+%04X", c);
      Throw(node, field, std::string("contains the control character ") + code +
                             (multiline ? "" : "; it is one line of text"));
    }
  }
  return s;
}

// A number (a fixed value) or [lo, hi], both within `q`'s range.
Range RangeOf(const YAML::Node& node, const std::string& field, const Quantity& q) {
  if (node.IsScalar()) {
    const double v = Number(node, field, q);
    return {v, v};
  }
  if (!node.IsSequence() || node.size() != 2) {
    Throw(node, field, "expected [lo, hi] (or one number) within " + RangeText(q) + ", got " +
                           (node.IsSequence() ? "a list of " + std::to_string(node.size()) : Show(node)));
  }
  Range r{Number(node[0], field + "[0]", q), Number(node[1], field + "[1]", q)};
  if (r.lo > r.hi) {
    Throw(node, field, "[" + node[0].Scalar() + ", " + node[1].Scalar() + "] is inverted; need lo <= hi");
  }
  return r;
}

std::vector<Eigen::Vector3d> Points(const YAML::Node& node, const std::string& field, std::vector<int>* lines) {
  if (!node.IsSequence() || node.size() == 0) {
    Throw(node, field, "expected a non-empty list of [x, y, z] in m, got " + Show(node));
  }
  if (node.size() > kMaxPoints) {
    Throw(node, field, "lists " + std::to_string(node.size()) + " points; allowed: at most " +
                           std::to_string(kMaxPoints));
  }
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < node.size(); ++i) {
    const YAML::Node p = node[i];
    const std::string f = field + "[" + std::to_string(i) + "]";
    if (!p.IsSequence() || p.size() != 3) Throw(p, f, "expected [x, y, z] in m, got " + Show(p));
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = Number(p[k], f + "." + "xyz"[k], kPointCoordinateM);
    out.push_back(v);
    lines->push_back(p.Mark().line + 1);
  }
  return out;
}

// belief: {blade_friction, grill_friction, burger_mass_kg, burger_diameter_m,
// burger_thickness_m, grill_height_m}, each one number.
void ParseBelief(const YAML::Node& b, trials::Belief* belief) {
  if (!b.IsMap()) Throw(b, "belief", "expected a mapping, got " + Show(b));
  struct Key {
    const Quantity* quantity;
    double trials::Belief::*field;
  };
  using B = trials::Belief;
  const Key keys[] = {{&kBladeFriction, &B::blade_friction},       {&kGrillFriction, &B::grill_friction},
                      {&kBurgerMassKg, &B::burger_mass_kg},        {&kBurgerDiameterM, &B::burger_diameter_m},
                      {&kBurgerThicknessM, &B::burger_thickness_m}, {&kBeliefGrillHeightM, &B::grill_height_m}};
  std::vector<std::string> names;
  for (const Key& k : keys) names.push_back(k.quantity->name);
  CheckKeys(b, "belief.", names);
  for (const Key& k : keys) {
    if (b[k.quantity->name]) {
      belief->*k.field = Number(b[k.quantity->name], std::string("belief.") + k.quantity->name, *k.quantity);
    }
  }
}

// realism: a profile's name, or {profile: NAME, FIELD: value, ...}.
trials::RealismProfile ParseRealism(const YAML::Node& r) {
  auto by_name = [](const YAML::Node& node, const std::string& field) {
    const std::string name = Text(node, field);
    trials::RealismProfile profile;
    if (!trials::ProfileByName(name, &profile)) {
      Throw(node, field, "'" + name + "' is not a realism profile; allowed: paper, ideal");
    }
    return profile;
  };
  if (r.IsScalar()) return by_name(r, "realism");
  if (!r.IsMap()) {
    Throw(r, "realism", "expected a profile name (paper, ideal) or a mapping {profile: paper, ...}, got " + Show(r));
  }
  std::vector<std::string> keys = {"profile", "control_delay_steps", "velocity_from_encoder"};
  for (const trials::RealismSetting& k : trials::RealismSettings()) keys.push_back(k.key);
  CheckKeys(r, "realism.", keys);
  trials::RealismProfile p = r["profile"] ? by_name(r["profile"], "realism.profile") : trials::PaperProfile();
  for (const trials::RealismSetting& k : trials::RealismSettings()) {
    const YAML::Node v = r[k.key];
    if (!v) continue;
    const Quantity& q = *k.quantity;
    const std::string field = std::string("realism.") + k.key;
    if (k.hi == nullptr) {
      p.*k.lo = Number(v, field, q);
    } else {
      const Range range = RangeOf(v, field, q);
      p.*k.lo = range.lo;
      p.*k.hi = range.hi;
    }
  }
  if (const YAML::Node v = r["control_delay_steps"]) {
    const Quantity& q = kControlDelaySteps;
    if (v.IsSequence() && v.size() == 2) {
      p.control_delay_min_steps = static_cast<int>(Integer(v[0], "realism.control_delay_steps[0]", q));
      p.control_delay_max_steps = static_cast<int>(Integer(v[1], "realism.control_delay_steps[1]", q));
      if (p.control_delay_min_steps > p.control_delay_max_steps) {
        Throw(v, "realism.control_delay_steps", "[" + v[0].Scalar() + ", " + v[1].Scalar() + "] is inverted; need lo <= hi");
      }
    } else {
      p.control_delay_min_steps = p.control_delay_max_steps =
          static_cast<int>(Integer(v, "realism.control_delay_steps", q));
    }
  }
  if (r["velocity_from_encoder"]) p.velocity_from_encoder = Bool(r["velocity_from_encoder"], "realism.velocity_from_encoder");
  if (r.size() > (r["profile"] ? 1u : 0u)) p.name += "+overrides";
  std::string why;
  if (!p.IsValid(&why)) Throw(r, "realism", why);
  return p;
}

// One [x, y, z] in m, world.
Eigen::Vector3d Point(const YAML::Node& p, const std::string& field) {
  if (!p.IsSequence() || p.size() != 3) Throw(p, field, "expected [x, y, z] in m, got " + Show(p));
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = Number(p[k], field + "." + "xyz"[k], kPointCoordinateM);
  return v;
}

// The keys a flip or translate scenario has and a service one does not, and
// the other way round, each with why.
struct BehaviorKey {
  const char* key;
  const char* why;
};
constexpr BehaviorKey kNotForService[] = {
    {"trials", "is for flip and translate; a service scenario repeats whole shifts: use shifts"},
    {"locations", "is for flip; a service scenario lists burgers: [{at_s: s, location: [x, y, z]}, ...]"},
    {"waypoints", "is for translate; a service scenario lists burgers: [{at_s: s, location: [x, y, z]}, ...]"},
    {"vision", "is for flip; a service robot always locates its patties through the overhead camera"},
    {"trial_timeout_s", "is for flip and translate; a service scenario's limit is shift_timeout_s"},
};
constexpr const char* kServiceOnlyKeys[] = {"shifts", "cook_s", "burgers", "tray", "shift_timeout_s"};

// behavior: service: shifts, cook_s, burgers (when and where each patty is
// put down), tray, shift_timeout_s. Reach, spacing and the tray's face are
// CheckReachable's (they need the model).
void ParseService(const YAML::Node& root, Scenario* s) {
  for (const BehaviorKey& k : kNotForService) {
    if (root[k.key]) Throw(root[k.key], k.key, k.why);
  }
  if (root["shifts"]) s->shifts = static_cast<int>(Integer(root["shifts"], "shifts", kShifts));
  if (const YAML::Node c = root["cook_s"]) {
    if (!c.IsSequence() || c.size() != 2) {
      Throw(c, "cook_s", "expected [first side, second side], two numbers in " + RangeText(kCookTimeS) + ", got " +
                             (c.IsSequence() ? "a list of " + std::to_string(c.size()) : Show(c)));
    }
    s->cook_side1_s = Number(c[0], "cook_s[0]", kCookTimeS);
    s->cook_side2_s = Number(c[1], "cook_s[1]", kCookTimeS);
  }
  const YAML::Node list = root["burgers"];
  if (!list) {
    Throw(root, "burgers", "is required for behavior service: a list of {at_s: s, location: [x, y, z]}");
  }
  if (!list.IsSequence() || list.size() == 0) {
    Throw(list, "burgers", "expected a non-empty list of {at_s: s, location: [x, y, z]}, got " + Show(list));
  }
  if (list.size() > static_cast<size_t>(kMaxServiceBurgers)) {
    Throw(list, "burgers", "lists " + std::to_string(list.size()) + " patties; allowed: 1 to " +
                               std::to_string(kMaxServiceBurgers) + " (what one grill holds)");
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node b = list[i];
    const std::string f = "burgers[" + std::to_string(i) + "]";
    if (!b.IsMap()) Throw(b, f, "expected a mapping {at_s: s, location: [x, y, z]}, got " + Show(b));
    CheckKeys(b, f + ".", {"at_s", "location"});
    if (!b["at_s"]) Throw(b, f + ".at_s", "is required: when the patty is put down, s in " + RangeText(kPutDownTimeS));
    if (!b["location"]) Throw(b, f + ".location", "is required: where the patty is put down, [x, y, z] in m");
    ServiceBurgerSpec burger;
    burger.at_s = Number(b["at_s"], f + ".at_s", kPutDownTimeS);
    burger.location_W = Point(b["location"], f + ".location");
    burger.line = b.Mark().line + 1;
    // One grill: the height the robot is told is one number.
    if (!s->burgers.empty() && burger.location_W.z() != s->burgers.front().location_W.z()) {
      std::ostringstream why;
      why << burger.location_W.z() << " m differs from burgers[0]'s " << s->burgers.front().location_W.z()
          << " m; allowed: the same z for every patty (the one grill's height)";
      Throw(b["location"][2], f + ".location.z", why.str());
    }
    s->burgers.push_back(burger);
  }
  if (const YAML::Node t = root["tray"]) {
    s->tray_W = Point(t, "tray");
    s->tray_line = t.Mark().line + 1;
  }
  if (root["shift_timeout_s"]) {
    s->shift_timeout_s = Number(root["shift_timeout_s"], "shift_timeout_s", kShiftTimeoutS);
  }
}

Scenario Parse(const YAML::Node& root, const std::string& file) {
  Scenario s;
  s.file = file;
  if (!root.IsMap()) {
    Throw(root, "(file)",
          std::string(root.IsNull() ? "holds no scenario (it is empty, all comments or null); " : "") +
              "a scenario is a mapping of keys (name, behavior, trials, ...)");
  }
  CheckKeys(root, "", {"name", "description", "behavior", "trials", "seed", "locations", "waypoints", "perturb",
                       "belief", "realism", "planner", "vision", "model", "landing_margin_m",
                       "trial_timeout_s", "shifts", "cook_s", "burgers", "tray", "shift_timeout_s"});
  if (!root["name"]) Throw(root, "name", "is required (text)");
  s.name = Text(root["name"], "name");
  if (s.name.empty()) Throw(root["name"], "name", "must not be empty");
  if (root["description"]) s.description = Text(root["description"], "description", /*multiline=*/true);
  if (!root["behavior"]) Throw(root, "behavior", "is required: flip, translate or service");
  const std::string behavior = Text(root["behavior"], "behavior");
  if (behavior == "flip") {
    s.behavior = Behavior::kFlip;
  } else if (behavior == "translate") {
    s.behavior = Behavior::kTranslate;
  } else if (behavior == "service") {
    s.behavior = Behavior::kService;
  } else {
    Throw(root["behavior"], "behavior", "'" + behavior + "' is not a behaviour; allowed: flip, translate, service");
  }
  if (s.behavior != Behavior::kService) {
    for (const char* key : kServiceOnlyKeys) {
      if (root[key]) Throw(root[key], key, std::string("is for behavior service; a ") + BehaviorName(s.behavior) +
                                               " scenario does not take it");
    }
  }
  if (root["trials"] && s.behavior != Behavior::kService) {
    s.trials = static_cast<int>(Integer(root["trials"], "trials", kTrialsPerLocation));
  }
  if (root["seed"]) s.seed = static_cast<uint64_t>(Integer(root["seed"], "seed", kSeed));
  if (s.behavior == Behavior::kService) {
    ParseService(root, &s);
  } else if (s.behavior == Behavior::kFlip) {
    if (root["waypoints"]) Throw(root["waypoints"], "waypoints", "is for translate; a flip scenario lists locations");
    if (!root["locations"]) Throw(root, "locations", "is required for behavior flip: a list of [x, y, z], m");
    s.locations = Points(root["locations"], "locations", &s.point_lines);
  } else {
    if (root["locations"]) Throw(root["locations"], "locations", "is for flip; a translate scenario lists waypoints");
    if (!root["waypoints"]) Throw(root, "waypoints", "is required for behavior translate: a list of [x, y, z], m");
    s.waypoints = Points(root["waypoints"], "waypoints", &s.point_lines);
    if (s.waypoints.size() < 2) Throw(root["waypoints"], "waypoints", "needs at least 2 points (a start and a goal)");
  }
  if (const YAML::Node p = root["perturb"]) {
    if (!p.IsMap()) Throw(p, "perturb", "expected a mapping, got " + Show(p));
    CheckKeys(p, "perturb.", {"position_m", "grill_height_m", "blade_friction", "grill_friction", "burger_mass_kg",
                              "burger_diameter_m"});
    PerturbSpec& q = s.perturb;
    if (p["position_m"]) q.position_m = Number(p["position_m"], "perturb.position_m", kPlacementRadiusM);
    if (p["grill_height_m"]) q.grill_height_m = Number(p["grill_height_m"], "perturb.grill_height_m", kGrillHeightSpreadM);
    if (p["blade_friction"]) q.blade_friction = RangeOf(p["blade_friction"], "perturb.blade_friction", kBladeFriction);
    if (p["grill_friction"]) q.grill_friction = RangeOf(p["grill_friction"], "perturb.grill_friction", kGrillFriction);
    if (p["burger_mass_kg"]) q.burger_mass_kg = RangeOf(p["burger_mass_kg"], "perturb.burger_mass_kg", kBurgerMassKg);
    if (p["burger_diameter_m"]) {
      q.burger_diameter_m = RangeOf(p["burger_diameter_m"], "perturb.burger_diameter_m", kBurgerDiameterM);
    }
  }
  if (const YAML::Node b = root["belief"]) ParseBelief(b, &s.belief);
  if (const YAML::Node r = root["realism"]) s.realism = ParseRealism(r);
  if (const YAML::Node p = root["planner"]) {
    if (!p.IsMap()) Throw(p, "planner", "expected a mapping, got " + Show(p));
    if (s.behavior == Behavior::kTranslate) {
      Throw(p, "planner", "is for flip and service scenarios (it sets flip options)");
    }
    std::vector<std::string> keys;
    for (const PlannerSetting& k : PlannerSettings()) keys.push_back(k.key);
    keys.push_back("cost");
    keys.push_back("transcription");
    keys.push_back("linear_solver");
    CheckKeys(p, "planner.", keys);
    if (const YAML::Node l = p["linear_solver"]) {
      planner::LinearSolver solver;
      const std::string name = Text(l, "planner.linear_solver");
      if (!planner::ParseLinearSolver(name, &solver)) {
        Throw(l, "planner.linear_solver", "expected mumps, dense or auto, got " + Show(l));
      }
      s.planner.linear_solver = solver;
    }
    if (const YAML::Node t = p["transcription"]) {
      planner::Transcription transcription;
      const std::string name = Text(t, "planner.transcription");
      if (!planner::ParseTranscription(name, &transcription)) {
        Throw(t, "planner.transcription", "expected paper, condensed or auto, got " + Show(t));
      }
      s.planner.transcription = transcription;
    }
    if (const YAML::Node c = p["cost"]) {
      planner::CostModel cost;
      const std::string name = Text(c, "planner.cost");
      if (!planner::ParseCostModel(name, &cost)) {
        Throw(c, "planner.cost", "expected natural or paper, got " + Show(c));
      }
      s.planner.cost = cost;
    }
    for (const PlannerSetting& k : PlannerSettings()) {
      if (p[k.key]) s.planner.*k.spec = Number(p[k.key], std::string("planner.") + k.key, *k.quantity);
    }
  }
  if (root["vision"]) s.vision = Bool(root["vision"], "vision");
  if (root["landing_margin_m"]) {
    s.landing_margin_m = Number(root["landing_margin_m"], "landing_margin_m", kLandingMarginM);
  }
  if (root["trial_timeout_s"]) s.trial_timeout_s = Number(root["trial_timeout_s"], "trial_timeout_s", kTrialTimeoutS);
  if (root["model"]) {
    s.model = Text(root["model"], "model");
    // Relative to the scenario file's folder.
    std::filesystem::path m(s.model);
    if (m.is_relative()) m = std::filesystem::path(file).parent_path() / m;
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(m, ec);
    if (!std::filesystem::exists(st)) {
      Throw(root["model"], "model", "no such file: " + m.string() + (ec ? " (" + ec.message() + ")" : ""));
    }
    if (!std::filesystem::is_regular_file(st)) Throw(root["model"], "model", m.string() + " is not a regular file");
    s.model = m.string();
  } else {
    s.model = sim::kDefaultModelPath;
  }
  return s;
}

// The largest patty a scenario's shifts may draw, m: the top of
// perturb.burger_diameter_m, else the believed one, else the model's.
double LargestBurgerDiameterM(const Scenario& s, const mjModel* model) {
  if (s.perturb.burger_diameter_m) return s.perturb.burger_diameter_m->hi;
  if (!std::isnan(s.belief.burger_diameter_m)) return s.belief.burger_diameter_m;
  return sim::BurgerFromModel(model).diameter_m;
}

// A service's patties keep apart and its tray point lies on the tray: what
// a shift needs of its layout beyond each patty's reach. The grill holds
// every patty at once in the worst case (the simplest sufficient rule: any
// two may be on the grill together).
bool CheckServiceLayout(const Scenario& s, std::string* error) {
  sim::ModelPtr model = sim::LoadModelFromFile(s.model, error);
  if (!model) return false;
  const double diameter_m = LargestBurgerDiameterM(s, model.get());
  // Each patty may lie perturb.position_m off its location, towards the other.
  const double min_gap_m = diameter_m + kServiceBurgerGapM + 2 * s.perturb.position_m;
  for (size_t j = 1; j < s.burgers.size(); ++j) {
    for (size_t i = 0; i < j; ++i) {
      const double d_m = (s.burgers[j].location_W - s.burgers[i].location_W).head<2>().norm();
      if (d_m >= min_gap_m) continue;
      *error = fmt::format(
          "{}:{}: burgers[{}].location: ({:g}, {:g}) m is {:.3f} m from burgers[{}]'s ({:g}, {:g}) m; allowed: at "
          "least {:.3f} m apart (the largest patty's diameter {:g} m + {:g} m{})",
          s.file, s.burgers[j].line, j, s.burgers[j].location_W.x(), s.burgers[j].location_W.y(), d_m, i,
          s.burgers[i].location_W.x(), s.burgers[i].location_W.y(), min_gap_m, diameter_m, kServiceBurgerGapM,
          s.perturb.position_m > 0 ? fmt::format(" + 2 x perturb.position_m {:g} m", s.perturb.position_m) : "");
      return false;
    }
  }
  // The tray point, in the tray box's frame: on its top face, the largest
  // patty wholly on it.
  const int tray = mj_name2id(model.get(), mjOBJ_GEOM, kTrayGeomName);
  if (tray < 0 || model->geom_type[tray] != mjGEOM_BOX) {
    *error = fmt::format("{}:{}: tray: the model {} has no box geom named '{}' to put finished patties on", s.file,
                         std::max(s.tray_line, 1), s.model, kTrayGeomName);
    return false;
  }
  sim::DataPtr data = sim::MakeData(model.get());
  mj_kinematics(model.get(), data.get());
  const Eigen::Vector3d p_WT = Eigen::Map<const Eigen::Vector3d>(data->geom_xpos + 3 * tray);
  const Eigen::Matrix3d R_WT = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data->geom_xmat + 9 * tray);
  const Eigen::Vector3d half_m = Eigen::Map<const Eigen::Vector3d>(model->geom_size + 3 * tray);
  const Eigen::Vector3d p_T = R_WT.transpose() * (s.tray_W - p_WT);
  const double reach_x_m = half_m.x() - diameter_m / 2, reach_y_m = half_m.y() - diameter_m / 2;
  if (std::abs(p_T.x()) > reach_x_m || std::abs(p_T.y()) > reach_y_m ||
      std::abs(p_T.z() - half_m.z()) > kTrayHeightToleranceM) {
    const Eigen::Vector3d top_W = p_WT + R_WT.col(2) * half_m.z();
    *error = fmt::format(
        "{}:{}: tray: ({:g}, {:g}, {:g}) m is not on the tray's top face; allowed: x within +-{:g} m and y within +-{:g} m of its "
        "centre ({:g}, {:g}, {:g}) m (the face shrunk by the largest patty's radius) and z within {:g} m of {:g} m",
        s.file, std::max(s.tray_line, 1), s.tray_W.x(), s.tray_W.y(), s.tray_W.z(), std::max(reach_x_m, 0.0),
        std::max(reach_y_m, 0.0), top_W.x(), top_W.y(), top_W.z(), kTrayHeightToleranceM, top_W.z());
    return false;
  }
  return true;
}

std::string Format(const std::string& file, const ScenarioError& e) {
  // Every message names a line; one about the whole file names its first.
  std::ostringstream out;
  out << file << ":" << std::max(e.line, 1) << ":" << std::max(e.column, 1) << ": " << e.field << ": " << e.what;
  return out.str();
}

}  // namespace

const char* BehaviorName(Behavior b) {
  switch (b) {
    case Behavior::kFlip: return "flip";
    case Behavior::kTranslate: return "translate";
    case Behavior::kService: return "service";
  }
  return "?";
}

std::optional<Scenario> ParseScenario(const std::string& text, const std::string& file, std::string* error) {
  SPATULA_DEMAND(error != nullptr);
  try {
    CheckText(text);
    const YAML::Node root = YAML::Load(text);
    return Parse(root, file);
  } catch (const ScenarioError& e) {
    *error = Format(file, e);
  } catch (const YAML::DeepRecursion& e) {
    ScenarioError se{e.mark.line + 1, e.mark.column + 1, "(YAML)",
                     "lists or mappings are nested " + std::to_string(e.depth()) +
                         " deep, deeper than the YAML reader goes (a scenario nests three deep)"};
    *error = Format(file, se);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's own message carries its position; say it in our form.
    ScenarioError se{e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0,
                     "(YAML)", "not valid YAML: " + e.msg};
    *error = Format(file, se);
  }
  return std::nullopt;
}

std::optional<std::string> ReadScenarioText(const std::string& path, std::string* error) {
  SPATULA_DEMAND(error != nullptr);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    *error = path + ": cannot read the scenario file: it is a folder";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot read the scenario file";
    return std::nullopt;
  }
  // One byte past the limit is enough for ParseScenario to refuse a huge
  // file, and a device such as /dev/zero is not read for ever.
  std::string text(kMaxScenarioBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) {
    *error = path + ": cannot read the scenario file";
    return std::nullopt;
  }
  text.resize(static_cast<size_t>(in.gcount()));
  return text;
}

std::optional<Scenario> LoadScenario(const std::string& path, std::string* error) {
  SPATULA_DEMAND(error != nullptr);
  const std::optional<std::string> text = ReadScenarioText(path, error);
  if (!text) return std::nullopt;
  return ParseScenario(*text, path, error);
}

bool CheckReachable(const Scenario& s, std::string* error) {
  SPATULA_DEMAND(error != nullptr);
  const bool service = s.behavior == Behavior::kService;
  trials::ReachabilityQuery query;
  query.burger_locations_W = s.locations;
  if (service) {
    for (const ServiceBurgerSpec& b : s.burgers) query.burger_locations_W.push_back(b.location_W);
  }
  query.placement_radius_m = s.perturb.position_m;
  query.waypoints_W = s.waypoints;
  const trials::ReachabilityReport report = trials::FindUnreachable(s.model, query);
  if (!report.model_loaded) {
    *error = report.message;
    return false;
  }
  auto where = [&](size_t i, const char* field) {
    if (service) {
      const int line = i < s.burgers.size() ? s.burgers[i].line : 0;
      return s.file + ":" + std::to_string(line) + ": burgers[" + std::to_string(i) + "].location: ";
    }
    return s.file + ":" + std::to_string(i < s.point_lines.size() ? s.point_lines[i] : 0) + ": " + field + "[" +
           std::to_string(i) + "]: ";
  };
  // The first unreachable point, named by its file line, with the allowed region.
  std::ostringstream what;
  if (!report.locations.empty()) {
    const trials::UnreachablePoint& u = report.locations.front();
    const Eigen::Vector3d& p = query.burger_locations_W[u.index];
    if (u.problem == trials::UnreachablePoint::Problem::kNotAtGrillHeight) {
      what << "z = " << p.z() << " m ";
    } else {
      what << "(" << p.x() << ", " << p.y() << ") m" << (s.perturb.position_m > 0 ? " grown by perturb.position_m" : "")
           << " ";
    }
    *error = where(u.index, "locations") + what.str() + u.reason;
    return false;
  }
  if (!report.waypoints.empty()) {
    const trials::UnreachablePoint& u = report.waypoints.front();
    const Eigen::Vector3d& p = s.waypoints[u.index];
    what << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m ";
    *error = where(u.index, "waypoints") + what.str() + u.reason;
    return false;
  }
  return !service || CheckServiceLayout(s, error);
}

const std::array<PlannerSetting, 6>& PlannerSettings() {
  static const std::array<PlannerSetting, 6> kSettings = {{
      {kFlipMaxHeightM.name, &PlannerSpec::flip_max_height_m, &planner::PlannerOptions::flip_max_height_m,
       &kFlipMaxHeightM},
      {kFlipContactFraction.name, &PlannerSpec::flip_contact_fraction,
       &planner::PlannerOptions::flip_contact_fraction, &kFlipContactFraction},
      {kScoopPressM.name, &PlannerSpec::scoop_press_m, &planner::PlannerOptions::scoop_press_m, &kScoopPressM},
      {kScoopMaxDurationS.name, &PlannerSpec::scoop_max_duration_s, &planner::PlannerOptions::scoop_max_duration_s,
       &kScoopMaxDurationS},
      {kVelocityWeight.name, &PlannerSpec::velocity_weight, &planner::PlannerOptions::velocity_weight,
       &kVelocityWeight},
      {kTimeWeight.name, &PlannerSpec::time_weight, &planner::PlannerOptions::time_weight, &kTimeWeight},
  }};
  return kSettings;
}

planner::PlannerOptions ScenarioPlannerOptions(const PlannerSpec& spec) {
  planner::PlannerOptions options;
  if (spec.cost) options.cost = *spec.cost;
  if (spec.transcription) options.transcription = *spec.transcription;
  if (spec.linear_solver) options.solver.linear_solver = *spec.linear_solver;
  for (const PlannerSetting& k : PlannerSettings()) {
    if (spec.*k.spec) options.*k.options = *(spec.*k.spec);
  }
  return options;
}

nlohmann::json PlannerSpecJson(const PlannerSpec& spec, bool with_unset) {
  nlohmann::json j = nlohmann::json::object();
  if (spec.cost) {
    j["cost"] = planner::CostModelName(*spec.cost);
  } else if (with_unset) {
    j["cost"] = nullptr;
  }
  if (spec.transcription) {
    j["transcription"] = planner::TranscriptionName(*spec.transcription);
  } else if (with_unset) {
    j["transcription"] = nullptr;
  }
  // Added after the others: unset, it stays out even with_unset, so that
  // the fingerprints of scenarios that do not set it did not change.
  if (spec.linear_solver) j["linear_solver"] = planner::LinearSolverName(*spec.linear_solver);
  for (const PlannerSetting& k : PlannerSettings()) {
    const std::optional<double>& v = spec.*k.spec;
    if (v) {
      j[k.key] = *v;
    } else if (with_unset) {
      j[k.key] = nullptr;
    }
  }
  return j;
}

trials::Belief TrialBelief(const Scenario& s, int location_index) {
  trials::Belief b = s.belief;
  if (std::isnan(b.blade_friction) && s.perturb.blade_friction) b.blade_friction = s.perturb.blade_friction->lo;
  if (std::isnan(b.grill_height_m) && s.behavior == Behavior::kFlip && location_index >= 0 &&
      location_index < static_cast<int>(s.locations.size())) {
    b.grill_height_m = s.locations[location_index].z();
  }
  // One grill for the shift: every patty's z is the same (the parser checks).
  if (std::isnan(b.grill_height_m) && s.behavior == Behavior::kService && !s.burgers.empty()) {
    b.grill_height_m = s.burgers.front().location_W.z();
  }
  return b;
}

nlohmann::json RealismProfileJson(const trials::RealismProfile& p) {
  nlohmann::json j = {{"profile", p.name}};
  for (const trials::RealismSetting& k : trials::RealismSettings()) {
    j[k.key] = k.hi == nullptr ? nlohmann::json(p.*k.lo) : nlohmann::json{p.*k.lo, p.*k.hi};
  }
  j["control_delay_steps"] = {p.control_delay_min_steps, p.control_delay_max_steps};
  j["velocity_from_encoder"] = p.velocity_from_encoder;
  nlohmann::json viscous = nlohmann::json::array(), coulomb = nlohmann::json::array();
  for (int i = 0; i < kNumJoints; ++i) {
    viscous.push_back(p.joint_viscous_nm_s_per_rad[i]);
    coulomb.push_back(p.joint_coulomb_nm[i]);
  }
  j["joint_viscous_nm_s_per_rad"] = viscous;
  j["joint_coulomb_nm"] = coulomb;
  return j;
}

nlohmann::json ServiceSpecJson(const Scenario& s) {
  if (s.behavior != Behavior::kService) return nlohmann::json::object();
  nlohmann::json burgers = nlohmann::json::array();
  for (const ServiceBurgerSpec& b : s.burgers) {
    burgers.push_back({{"at_s", b.at_s}, {"location", {b.location_W.x(), b.location_W.y(), b.location_W.z()}}});
  }
  return {{"shifts", s.shifts},
          {"cook_s", {s.cook_side1_s, s.cook_side2_s}},
          {"burgers", burgers},
          {"tray", {s.tray_W.x(), s.tray_W.y(), s.tray_W.z()}},
          {"shift_timeout_s", s.shift_timeout_s}};
}

std::string ScenarioFingerprint(const Scenario& s) {
  nlohmann::json j;
  j["name"] = s.name;
  j["behavior"] = BehaviorName(s.behavior);
  j["trials"] = s.trials;
  j["seed"] = s.seed;
  auto pts = [](const std::vector<Eigen::Vector3d>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& p : v) a.push_back({p.x(), p.y(), p.z()});
    return a;
  };
  j["locations"] = pts(s.locations);
  j["waypoints"] = pts(s.waypoints);
  auto range = [](const std::optional<Range>& r) { return r ? nlohmann::json{r->lo, r->hi} : nlohmann::json(); };
  j["perturb"] = {{"position_m", s.perturb.position_m},
                  {"grill_height_m", s.perturb.grill_height_m},
                  {"blade_friction", range(s.perturb.blade_friction)},
                  {"grill_friction", range(s.perturb.grill_friction)},
                  {"burger_mass_kg", range(s.perturb.burger_mass_kg)},
                  {"burger_diameter_m", range(s.perturb.burger_diameter_m)}};
  j["belief"] = trials::BeliefToJson(s.belief);
  j["realism"] = RealismProfileJson(s.realism);
  j["planner"] = PlannerSpecJson(s.planner, /*with_unset=*/true);
  j["vision"] = s.vision;
  j["model"] = std::filesystem::path(s.model).filename().string();
  j["landing_margin_m"] = s.landing_margin_m;
  if (s.behavior == Behavior::kService) j["service"] = ServiceSpecJson(s);
  // Replace, not throw: the parser admits only UTF-8, but a Scenario may be
  // built by other code.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace spatula::scenarios
