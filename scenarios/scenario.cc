#include "scenarios/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "common/demand.h"
#include "common/quantities.h"
#include "common/utf8.h"
#include "scenarios/location_forms.h"
#include "scenarios/scenario_schema.h"
#include "scenarios/scenario_values.h"
#include "scenarios/service_approach_check.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"  // kDefaultModelPath
#include "trials/reachability.h"

namespace spatula::scenarios {
namespace {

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

// The file's top-level mapping, field by field as the schema table says
// (scenarios/scenario_schema.cc).
Scenario Parse(const YAML::Node& root, const std::string& file) {
  Scenario s;
  s.file = file;
  s.model = sim::kDefaultModelPath;  // unless the file names one
  if (!root.IsMap()) {
    Throw(root, "(file)",
          std::string(root.IsNull() ? "holds no scenario (it is empty, all comments or null); " : "") +
              "a scenario is a mapping of keys (name, behavior, trials, ...)");
  }
  ReadScenarioFields(root, &s);
  ResolveRandomLocations(&s);  // needs the model and perturb.position_m, read by now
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
  // Every patty has a way in for the blade among the others.
  if (!CheckServiceApproaches(s, error)) return false;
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
  using S = PlannerSpec;
  using O = planner::PlannerOptions;
  static const std::array<PlannerSetting, 6> kSettings = {{
      {kFlipMaxHeightM.name, &S::flip_max_height_m, &O::flip_max_height_m, &kFlipMaxHeightM,
       "cap on the blade's height above the grill in the flip"},
      {kFlipContactFraction.name, &S::flip_contact_fraction, &O::flip_contact_fraction, &kFlipContactFraction,
       "share of the flip's nodes that keep the friction cone (Constraint 14)"},
      {kScoopPressM.name, &S::scoop_press_m, &O::scoop_press_m, &kScoopPressM,
       "the blade is planned this far below the told grill in the scoop"},
      {kScoopMaxDurationS.name, &S::scoop_max_duration_s, &O::scoop_max_duration_s, &kScoopMaxDurationS,
       "upper bound on the scoop's duration"},
      {kVelocityWeight.name, &S::velocity_weight, &O::velocity_weight, &kVelocityWeight,
       "the natural cost's weight on joint speed squared"},
      {kTimeWeight.name, &S::time_weight, &O::time_weight, &kTimeWeight, "the natural cost's weight on the duration T"},
  }};
  return kSettings;
}

std::string ScenarioPlannerKind(const PlannerSpec& spec) { return spec.kind.value_or("collocation"); }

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

trials::Belief TrialBelief(const Scenario& s, int location_index) {
  trials::Belief b = s.belief;
  if (std::isnan(b.blade_friction) && s.perturb.blade_friction) b.blade_friction = s.perturb.blade_friction->lo;
  if (std::isnan(b.grill_height_m) && s.behavior == Behavior::kFlip && location_index >= 0 &&
      location_index < static_cast<int>(s.locations.size())) {
    b.grill_height_m = s.locations[location_index].z();
  }
  // The cell's nominal servo latency, unless the file tells another.
  if (b.control_delay_steps < 0) b.control_delay_steps = trials::NominalControlDelaySteps(s.realism);
  // One grill for the shift: every patty's z is the same (the parser checks).
  if (std::isnan(b.grill_height_m) && s.behavior == Behavior::kService && !s.burgers.empty()) {
    b.grill_height_m = s.burgers.front().location_W.z();
  }
  return b;
}

}  // namespace spatula::scenarios
