// The table of every scenario field: its key, kind, quantity, where it
// lives in Scenario, which behaviours take it, and its documentation line.
#include "scenarios/scenario_schema.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <tuple>
#include <utility>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "planner/ipopt_solver.h"
#include "planner/world.h"
#include "scenarios/location_forms.h"
#include "scenarios/scenario_values.h"
#include "sim/model_loader.h"  // kDefaultModelPath
#include "trials/planner_factory.h"

namespace spatula::scenarios {
namespace {

using Json = nlohmann::json;
using Value = std::optional<nlohmann::json>;

constexpr int kFlip = static_cast<int>(Behavior::kFlip);
constexpr int kTranslate = static_cast<int>(Behavior::kTranslate);
constexpr int kService = static_cast<int>(Behavior::kService);

// "a, b or c": the names a choice allows, as its message says them.
std::string OneOf(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
}

ScenarioField Make(std::string path, FieldKind kind, const Quantity* quantity, std::string doc) {
  ScenarioField f;
  f.path = std::move(path);
  f.kind = kind;
  f.quantity = quantity;
  f.doc = std::move(doc);
  return f;
}

// A mapping: its fields follow it in the table.
ScenarioField Mapping(std::string path, std::string doc) {
  ScenarioField f = Make(std::move(path), FieldKind::kMapping, nullptr, std::move(doc));
  f.in_json = InJson::kNever;  // its fields are in the JSON, each at its path
  return f;
}

// The factories below take `slot`, a generic lambda from a Scenario (const
// or not) to the member the field lives in.

template <typename Slot>
ScenarioField NumberField(std::string path, const Quantity& q, Slot slot, std::string doc) {
  ScenarioField f = Make(std::move(path), FieldKind::kNumber, &q, std::move(doc));
  f.read = [&q, slot](const YAML::Node& n, const std::string& field, Scenario* s) { slot(*s) = Number(n, field, q); };
  f.json = [slot](const Scenario& s) -> Value { return Json(slot(s)); };
  return f;
}

template <typename Slot>
ScenarioField IntegerField(std::string path, const Quantity& q, Slot slot, std::string doc) {
  ScenarioField f = Make(std::move(path), FieldKind::kInteger, &q, std::move(doc));
  f.read = [&q, slot](const YAML::Node& n, const std::string& field, Scenario* s) {
    auto& member = slot(*s);
    member = static_cast<std::remove_reference_t<decltype(member)>>(Integer(n, field, q));
  };
  f.json = [slot](const Scenario& s) -> Value { return Json(slot(s)); };
  return f;
}

template <typename Slot>
ScenarioField BoolField(std::string path, Slot slot, std::string doc) {
  ScenarioField f = Make(std::move(path), FieldKind::kBool, nullptr, std::move(doc));
  f.read = [slot](const YAML::Node& n, const std::string& field, Scenario* s) { slot(*s) = Bool(n, field); };
  f.json = [slot](const Scenario& s) -> Value { return Json(slot(s)); };
  return f;
}

// An [x, y, z] the scenario always has, m, world.
template <typename Slot>
ScenarioField PointField(std::string path, Slot slot, std::string doc) {
  ScenarioField f = Make(std::move(path), FieldKind::kPoint, &kPointCoordinateM, std::move(doc));
  f.read = [slot](const YAML::Node& n, const std::string& field, Scenario* s) { slot(*s) = Point(n, field); };
  f.json = [slot](const Scenario& s) -> Value {
    const Eigen::Vector3d& p = slot(s);
    return Json{p.x(), p.y(), p.z()};
  };
  return f;
}

// A planner choice read by `parse` (false: not one of `choices`), written by `name`.
template <typename T>
ScenarioField PlannerChoiceField(std::string path, std::optional<T> PlannerSpec::*member,
                                 std::vector<std::string> choices, bool (*parse)(const std::string&, T*),
                                 const char* (*name)(T), std::string doc) {
  ScenarioField f = Make(std::move(path), FieldKind::kChoice, nullptr, std::move(doc));
  f.choices = choices;
  f.read = [member, choices, parse](const YAML::Node& n, const std::string& field, Scenario* s) {
    T value;
    if (!parse(Text(n, field), &value)) Throw(n, field, "expected " + OneOf(choices) + ", got " + Show(n));
    s->planner.*member = value;
  };
  f.json = [member, name](const Scenario& s) -> Value {
    const std::optional<T>& v = s.planner.*member;
    return v ? Value(Json(name(*v))) : std::nullopt;
  };
  return f;
}

Json PointsJson(const std::vector<Eigen::Vector3d>& points) {
  Json a = Json::array();
  for (const Eigen::Vector3d& p : points) a.push_back({p.x(), p.y(), p.z()});
  return a;
}

// What a flip, a translate or a service scenario says of a key it does not take.
constexpr const char* kListsBurgers = "a service scenario lists burgers: [{at_s: s, location: [x, y, z]}, ...]";
std::array<std::string, 3> ServiceOnly() {
  std::array<std::string, 3> refusal;
  for (const int b : {kFlip, kTranslate}) {
    refusal[b] = std::string("is for behavior service; a ") + BehaviorName(static_cast<Behavior>(b)) +
                 " scenario does not take it";
  }
  return refusal;
}

// name, description, behavior: what the scenario is.
void AddIdentity(std::vector<ScenarioField>* t) {
  ScenarioField name = Make("name", FieldKind::kText, nullptr, "the scenario's name, in its reports");
  name.required = "is required (text)";
  name.read = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    s->name = Text(n, field);
    if (s->name.empty()) Throw(n, field, "must not be empty");
  };
  name.json = [](const Scenario& s) -> Value { return Json(s.name); };
  t->push_back(name);

  ScenarioField description = Make("description", FieldKind::kLongText, nullptr, "what it is for, in its reports");
  description.in_json = InJson::kNever;
  description.read = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    s->description = Text(n, field, /*multiline=*/true);
  };
  description.json = [](const Scenario& s) -> Value { return Json(s.description); };
  t->push_back(description);

  ScenarioField behavior = Make("behavior", FieldKind::kChoice, nullptr,
                                "pickup-and-flip trials, translate legs, or whole service shifts");
  behavior.choices = {"flip", "translate", "service"};
  behavior.required = "is required: " + OneOf(behavior.choices);
  behavior.read = [choices = behavior.choices](const YAML::Node& n, const std::string& field, Scenario* s) {
    const std::string text = Text(n, field);
    for (size_t i = 0; i < choices.size(); ++i) {
      if (text == choices[i]) {
        s->behavior = static_cast<Behavior>(i);
        return;
      }
    }
    Throw(n, field, Show(n) + " is not a behaviour; allowed: flip, translate, service");
  };
  behavior.json = [](const Scenario& s) -> Value { return Json(BehaviorName(s.behavior)); };
  t->push_back(behavior);
}

// trials, seed, locations, waypoints: what a flip or translate run draws and where.
void AddTrials(std::vector<ScenarioField>* t) {
  ScenarioField trials = IntegerField(
      "trials", kTrialsPerLocation, [](auto& s) -> auto& { return s.trials; },
      "trials per location (flip) or per run of the waypoints (translate)");
  trials.refusal[kService] = "is for flip and translate; a service scenario repeats whole shifts: use shifts";
  t->push_back(trials);
  t->push_back(IntegerField("seed", kSeed, [](auto& s) -> auto& { return s.seed; },
                            "seeds every draw: the same file and seed give the same trials"));

  ScenarioField locations = Make("locations", FieldKind::kPoints, &kPointCoordinateM,
                                 "burger locations p_b (bottom centre), world; z is the grill height the planner is "
                                 "told; a list of [x, y, z], or {grid: {x: [X0, X1, NX], y: [Y0, Y1, NY], z: Z}} (NX, NY in " +
                                     RangeText(kGridPointsPerAxis) + "), or {random: {count: N, seed: S, z: Z}} "
                                     "over the reachable grill (z optional: the model's grill height); at most " +
                                     std::to_string(kMaxScenarioPoints) + " points");
  locations.required = "is required for behavior flip: a list of [x, y, z], m, a grid or random points";
  locations.refusal[kTranslate] = "is for flip; a translate scenario lists waypoints";
  locations.refusal[kService] = std::string("is for flip; ") + kListsBurgers;
  locations.read = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    ReadLocations(n, field, s);
  };
  locations.json = [](const Scenario& s) -> Value { return PointsJson(s.locations); };
  t->push_back(locations);

  ScenarioField waypoints = Make("waypoints", FieldKind::kPoints, &kPointCoordinateM,
                                 "blade-centre key points visited in order, world; the burger starts on the blade at "
                                 "the first; 2 to " + std::to_string(kMaxScenarioPoints));
  waypoints.required = "is required for behavior translate: a list of [x, y, z], m";
  waypoints.refusal[kFlip] = "is for translate; a flip scenario lists locations";
  waypoints.refusal[kService] = std::string("is for translate; ") + kListsBurgers;
  waypoints.read = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    s->waypoints = Points(n, field, &s->point_lines);
    if (s->waypoints.size() < 2) Throw(n, field, "needs at least 2 points (a start and a goal)");
  };
  waypoints.json = [](const Scenario& s) -> Value { return PointsJson(s.waypoints); };
  t->push_back(waypoints);
}

// A perturbation drawn in [lo, hi] (unset: the model's value).
ScenarioField PerturbRange(const Quantity& q, std::optional<Range> PerturbSpec::*member, std::string doc) {
  ScenarioField f = Make(std::string("perturb.") + q.name, FieldKind::kRange, &q, std::move(doc));
  f.default_text = "the model's";
  f.read = [&q, member](const YAML::Node& n, const std::string& field, Scenario* s) {
    s->perturb.*member = RangeOf(n, field, q);
  };
  f.json = [member](const Scenario& s) -> Value {
    const std::optional<Range>& r = s.perturb.*member;
    return r ? Value(Json{r->lo, r->hi}) : std::nullopt;
  };
  return f;
}

// perturb: what each trial draws.
void AddPerturb(std::vector<ScenarioField>* t) {
  t->push_back(Mapping("perturb", "what each trial (or shift) draws; absent: the model's values"));
  t->push_back(NumberField("perturb.position_m", kPlacementRadiusM,
                           [](auto& s) -> auto& { return s.perturb.position_m; },
                           "the burger lies uniformly in the disc of this radius around its location"));
  t->push_back(NumberField("perturb.grill_height_m", kGrillHeightSpreadM,
                           [](auto& s) -> auto& { return s.perturb.grill_height_m; },
                           "the true grill top moves uniformly in [-this, +this]"));
  using P = PerturbSpec;
  t->push_back(PerturbRange(kBladeFriction, &P::blade_friction,
                            "patty on blade (grease); the planner's cone uses the low end unless belief says"));
  t->push_back(PerturbRange(kGrillFriction, &P::grill_friction, "patty on grill (stickiness)"));
  t->push_back(PerturbRange(kBurgerMassKg, &P::burger_mass_kg, "the patty's mass"));
  t->push_back(PerturbRange(kBurgerDiameterM, &P::burger_diameter_m, "the patty's diameter"));
}

// belief: what the robot is told (NaN: unset).
void AddBelief(std::vector<ScenarioField>* t) {
  t->push_back(Mapping("belief", "what the robot is told, when it is not the default"));
  struct Told {
    const Quantity* quantity;
    double trials::Belief::*member;
    const char* by_default;
  };
  using B = trials::Belief;
  const Told told[] = {{&kBladeFriction, &B::blade_friction, "the low end of perturb.blade_friction, else the model's"},
                       {&kGrillFriction, &B::grill_friction, "the model's"},
                       {&kBurgerMassKg, &B::burger_mass_kg, "the model's"},
                       {&kBurgerDiameterM, &B::burger_diameter_m, "the model's"},
                       {&kBurgerThicknessM, &B::burger_thickness_m, "the model's"},
                       {&kBeliefGrillHeightM, &B::grill_height_m, "each location's z (service: the burgers' z)"}};
  for (const Told& k : told) {
    const Quantity& q = *k.quantity;
    ScenarioField f = Make(std::string("belief.") + q.name, FieldKind::kNumber, &q,
                           "the value the planner, the landing aim and the controller are told");
    f.default_text = k.by_default;
    f.read = [&q, m = k.member](const YAML::Node& n, const std::string& field, Scenario* s) {
      s->belief.*m = Number(n, field, q);
    };
    f.json = [m = k.member](const Scenario& s) -> Value {
      return std::isnan(s.belief.*m) ? std::nullopt : Value(Json(s.belief.*m));
    };
    t->push_back(f);
  }
  // The servo latency the controller compensates: the cell's nominal.
  ScenarioField latency = IntegerField("belief.control_delay_steps", kControlDelaySteps,
                                       [](auto& s) -> auto& { return s.belief.control_delay_steps; },
                                       "the servo latency the controller is told and compensates, 1 ms steps (the "
                                       "landing aim's forward model runs behind it too)");
  latency.default_text = "the middle of realism.control_delay_steps, rounded down";
  latency.json = [](const Scenario& s) -> Value {
    return s.belief.control_delay_steps < 0 ? std::nullopt : Value(Json(s.belief.control_delay_steps));
  };
  t->push_back(latency);
}

// A realism field other than `profile` overrides the profile's value.
void MarkOverridden(trials::RealismProfile* p) {
  const std::string suffix = "+overrides";
  if (p->name.size() < suffix.size() || p->name.compare(p->name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    p->name += suffix;
  }
}

trials::RealismProfile ProfileNamed(const YAML::Node& n, const std::string& field) {
  const std::string name = Text(n, field);
  trials::RealismProfile profile;
  if (!trials::ProfileByName(name, &profile)) {
    Throw(n, field, Show(n) + " is not a realism profile; allowed: " + trials::RealismProfileNameList());
  }
  return profile;
}

// One number (or [lo, hi]) of trials::RealismSettings.
ScenarioField RealismSettingField(const trials::RealismSetting& k) {
  const Quantity& q = *k.quantity;
  ScenarioField f = Make(std::string("realism.") + k.key, k.hi ? FieldKind::kRange : FieldKind::kNumber, &q, k.doc);
  f.read = [&q, lo = k.lo, hi = k.hi](const YAML::Node& n, const std::string& field, Scenario* s) {
    if (hi == nullptr) {
      s->realism.*lo = Number(n, field, q);
    } else {
      const Range r = RangeOf(n, field, q);
      s->realism.*lo = r.lo;
      s->realism.*hi = r.hi;
    }
    MarkOverridden(&s->realism);
  };
  f.json = [lo = k.lo, hi = k.hi](const Scenario& s) -> Value {
    return hi == nullptr ? Json(s.realism.*lo) : Json{s.realism.*lo, s.realism.*hi};
  };
  return f;
}

// realism: a profile's name, or {profile: NAME, FIELD: value, ...}.
void AddRealism(std::vector<ScenarioField>* t) {
  ScenarioField realism = Mapping("realism", "how far the cell is from the ideal world: a profile's name, or a "
                                             "mapping of a profile and the values that override it");
  realism.default_text = "paper";
  realism.read = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    if (!n.IsScalar()) {
      Throw(n, field, "expected a profile name (" + trials::RealismProfileNameList() +
                          ") or a mapping {profile: paper, ...}, got " + Show(n));
    }
    s->realism = ProfileNamed(n, field);
  };
  realism.finish = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    std::string why;
    if (!s->realism.IsValid(&why)) Throw(n, field, why);
  };
  t->push_back(realism);

  ScenarioField profile = Make("realism.profile", FieldKind::kChoice, nullptr,
                               "the profile the other values override (set alone, it replaces the whole profile)");
  profile.choices = trials::RealismProfileNames();
  profile.read = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    s->realism = ProfileNamed(n, field);
  };
  profile.json = [](const Scenario& s) -> Value { return Json(s.realism.name); };
  t->push_back(profile);

  ScenarioField delay = Make("realism.control_delay_steps", FieldKind::kIntegerRange, &kControlDelaySteps,
                             "the servo's delay, 1 ms steps, uniform integer");
  delay.read = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    std::tie(s->realism.control_delay_min_steps, s->realism.control_delay_max_steps) =
        IntegerRangeOf(n, field, kControlDelaySteps);
    MarkOverridden(&s->realism);
  };
  delay.json = [](const Scenario& s) -> Value {
    return Json{s.realism.control_delay_min_steps, s.realism.control_delay_max_steps};
  };
  t->push_back(delay);

  ScenarioField encoder = BoolField("realism.velocity_from_encoder", [](auto& s) -> auto& {
    return s.realism.velocity_from_encoder;
  }, "joint speed estimated from encoder differences (else measured exactly)");
  encoder.read = [read = encoder.read](const YAML::Node& n, const std::string& field, Scenario* s) {
    read(n, field, s);
    MarkOverridden(&s->realism);
  };
  t->push_back(encoder);
  for (const trials::RealismSetting& k : trials::RealismSettings()) t->push_back(RealismSettingField(k));
}

// planner: the flip options a scenario may change (unset: the planner's).
void AddPlanner(std::vector<ScenarioField>* t) {
  ScenarioField planner = Mapping("planner", "planner settings (unset: the planner's defaults, planner/world.h)");
  planner.refusal[kTranslate] = "is for flip and service scenarios (it sets flip options)";
  t->push_back(planner);
  const planner::PlannerOptions defaults;
  for (const PlannerSetting& k : PlannerSettings()) {
    ScenarioField f = Make(std::string("planner.") + k.key, FieldKind::kNumber, k.quantity, k.doc);
    f.default_text = fmt::format("the planner's, {:g}", defaults.*k.options);
    f.read = [&k](const YAML::Node& n, const std::string& field, Scenario* s) {
      s->planner.*k.spec = Number(n, field, *k.quantity);
    };
    f.json = [&k](const Scenario& s) -> Value {
      const std::optional<double>& v = s.planner.*k.spec;
      return v ? Value(Json(*v)) : std::nullopt;
    };
    t->push_back(f);
  }
  // The planner by name: any registered kind (trials/planner_factory.h).
  ScenarioField kind = Make("planner.kind", FieldKind::kChoice, nullptr,
                            "the planner: collocation (the paper's) or task_space (blade curves in SE(3), then IK)");
  kind.choices = trials::RegisteredTrialPlanners();
  kind.default_text = "collocation";
  kind.read = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    const std::vector<std::string> kinds = trials::RegisteredTrialPlanners();
    const std::string value = Text(n, field);
    if (std::find(kinds.begin(), kinds.end(), value) == kinds.end()) {
      Throw(n, field, "expected " + OneOf(kinds) + ", got " + Show(n));
    }
    s->planner.kind = value;
  };
  kind.json = [](const Scenario& s) -> Value { return s.planner.kind ? Value(Json(*s.planner.kind)) : std::nullopt; };
  kind.in_json = InJson::kWhenSet;
  t->push_back(kind);
  using planner::CostModel, planner::Transcription, planner::LinearSolver;
  using planner::CostModelName, planner::TranscriptionName, planner::LinearSolverName;
  ScenarioField cost = PlannerChoiceField<CostModel>(
      "planner.cost", &PlannerSpec::cost, {CostModelName(CostModel::kNatural), CostModelName(CostModel::kPaper)},
      planner::ParseCostModel, CostModelName, "the cost: natural, or the paper's eq. (6) alone");
  cost.default_text = std::string("the planner's, ") + CostModelName(defaults.cost);
  t->push_back(cost);
  ScenarioField transcription = PlannerChoiceField<Transcription>(
      "planner.transcription", &PlannerSpec::transcription,
      {TranscriptionName(Transcription::kPaper), TranscriptionName(Transcription::kCondensed),
       TranscriptionName(Transcription::kAuto)},
      planner::ParseTranscription, TranscriptionName, "the NLP's transcription (planner::Transcription)");
  transcription.default_text = std::string("the planner's, ") + TranscriptionName(defaults.transcription);
  t->push_back(transcription);
  ScenarioField solver = PlannerChoiceField<LinearSolver>(
      "planner.linear_solver", &PlannerSpec::linear_solver,
      {LinearSolverName(LinearSolver::kMumps), LinearSolverName(LinearSolver::kDense),
       LinearSolverName(LinearSolver::kAuto)},
      planner::ParseLinearSolver, LinearSolverName, "Ipopt's linear solver (planner::LinearSolver)");
  solver.default_text = std::string("the planner's, ") + LinearSolverName(defaults.solver.linear_solver);
  solver.in_json = InJson::kWhenSet;
  t->push_back(solver);
}

// vision, model, landing_margin_m, trial_timeout_s: how trials run and are judged.
void AddTrialSettings(std::vector<ScenarioField>* t) {
  ScenarioField vision = BoolField("vision", [](auto& s) -> auto& { return s.vision; },
                                   "plan from the overhead camera's detection (flip), not the true pose");
  vision.refusal[kService] = "is for flip; a service robot always locates its patties through the overhead camera";
  t->push_back(vision);

  ScenarioField markers = BoolField("camera_markers", [](auto& s) -> auto& { return s.camera_markers; },
                                    "the overhead camera re-solves its pose from the kitchen's calibration markers "
                                    "at every look (false: it keeps its installed calibration)");
  markers.refusal[kService] = "is for flip and translate; a service robot always self-calibrates its camera";
  // In the JSON (and the fingerprint) only when false: older run folders of
  // the default resume.
  markers.json = [](const Scenario& s) -> Value { return s.camera_markers ? Value() : Value(Json(false)); };
  markers.in_json = InJson::kWhenSet;
  markers.default_text = "true";
  t->push_back(markers);

  ScenarioField model = Make("model", FieldKind::kPath, nullptr, "the MJCF world");
  model.default_text = sim::kDefaultModelPath;
  model.read = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    // Relative to the scenario file's folder.
    std::filesystem::path m(Text(n, field));
    if (m.is_relative()) m = std::filesystem::path(s->file).parent_path() / m;
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(m, ec);
    if (!std::filesystem::exists(st)) {
      Throw(n, field, "no such file: " + m.string() + (ec ? " (" + ec.message() + ")" : ""));
    }
    if (!std::filesystem::is_regular_file(st)) Throw(n, field, m.string() + " is not a regular file");
    s->model = m.string();
  };
  model.json = [](const Scenario& s) -> Value { return Json(std::filesystem::path(s.model).filename().string()); };
  t->push_back(model);

  t->push_back(NumberField("landing_margin_m", kLandingMarginM, [](auto& s) -> auto& { return s.landing_margin_m; },
                           "flip judge: landing margin in x and y"));
  ScenarioField timeout = NumberField("trial_timeout_s", kTrialTimeoutS,
                                      [](auto& s) -> auto& { return s.trial_timeout_s; },
                                      "wall-time limit of one trial's process; past it the trial is recorded failed");
  timeout.in_json = InJson::kNever;
  timeout.refusal[kService] = "is for flip and translate; a service scenario's limit is shift_timeout_s";
  t->push_back(timeout);
}

// burgers: the patties of a service shift, in the order the file lists them.
void ReadBurgers(const YAML::Node& list, const std::string& field, Scenario* s) {
  if (!list.IsSequence() || list.size() == 0) {
    Throw(list, field, "expected a non-empty list of {at_s: s, location: [x, y, z]}, got " + Show(list));
  }
  if (list.size() > static_cast<size_t>(kMaxServiceBurgers)) {
    Throw(list, field, "lists " + std::to_string(list.size()) + " patties; allowed: 1 to " +
                           std::to_string(kMaxServiceBurgers) + " (what one grill holds)");
  }
  s->burgers.clear();
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node b = list[i];
    const std::string f = field + "[" + std::to_string(i) + "]";
    if (!b.IsMap()) Throw(b, f, "expected a mapping {at_s: s, location: [x, y, z]}, got " + Show(b));
    s->burgers.emplace_back();
    s->burgers.back().line = b.Mark().line + 1;
    ReadScenarioMapping(b, "burgers[]", f + ".", s);
    // One grill: the height the robot is told is one number.
    const double z_m = s->burgers.back().location_W.z(), first_z_m = s->burgers.front().location_W.z();
    if (z_m != first_z_m) {
      std::ostringstream why;
      why << z_m << " m differs from burgers[0]'s " << first_z_m
          << " m; allowed: the same z for every patty (the one grill's height)";
      Throw(b["location"][2], f + ".location.z", why.str());
    }
  }
}

Json BurgersJson(const Scenario& s) {
  Json burgers = Json::array();
  for (const ServiceBurgerSpec& b : s.burgers) {
    burgers.push_back({{"at_s", b.at_s}, {"location", {b.location_W.x(), b.location_W.y(), b.location_W.z()}}});
  }
  return burgers;
}

// A service field: in the JSON under "service", for service scenarios only.
ScenarioField Service(ScenarioField f) {
  f.refusal = ServiceOnly();
  f.in_json = InJson::kWhenTaken;
  f.json_pointer = "/service/" + f.path;
  return f;
}

// behavior: service: shifts, cook_s, burgers, tray, shift_timeout_s. Reach,
// spacing and the tray's face are CheckReachable's (they need the model).
void AddService(std::vector<ScenarioField>* t) {
  t->push_back(Service(IntegerField("shifts", kShifts, [](auto& s) -> auto& { return s.shifts; },
                                    "independent shifts, each with its own draws")));
  ScenarioField cook = Make("cook_s", FieldKind::kPair, &kCookTimeS, "cooking time of the first and the second side");
  cook.read = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    std::tie(s->cook_side1_s, s->cook_side2_s) = PairOf(n, field, kCookTimeS, "first side, second side");
  };
  cook.json = [](const Scenario& s) -> Value { return Json{s.cook_side1_s, s.cook_side2_s}; };
  t->push_back(Service(cook));

  ScenarioField burgers = Make("burgers", FieldKind::kList, nullptr,
                               "the patties, each put down at at_s; at most " + std::to_string(kMaxServiceBurgers));
  burgers.required = "is required for behavior service: a list of {at_s: s, location: [x, y, z]}";
  burgers.read = ReadBurgers;
  burgers.json = [](const Scenario& s) -> Value { return BurgersJson(s); };
  t->push_back(Service(burgers));
  ScenarioField at = Make("burgers[].at_s", FieldKind::kNumber, &kPutDownTimeS, "shift time the patty is put down");
  at.required = "is required: when the patty is put down, s in " + RangeText(kPutDownTimeS);
  at.in_json = InJson::kNever;  // in its list's
  at.read = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    s->burgers.back().at_s = Number(n, field, kPutDownTimeS);
  };
  t->push_back(at);
  ScenarioField location = Make("burgers[].location", FieldKind::kPoint, &kPointCoordinateM,
                                "where it is put down, bottom centre, world; z is the grill height the robot is told "
                                "(the same for every patty)");
  location.required = "is required: where the patty is put down, [x, y, z] in m";
  location.in_json = InJson::kNever;
  location.read = [](const YAML::Node& n, const std::string& field, Scenario* s) {
    s->burgers.back().location_W = Point(n, field);
  };
  t->push_back(location);

  ScenarioField tray = PointField("tray", [](auto& s) -> auto& { return s.tray_W; },
                                  "centre of the tray's top face where finished patties go, world");
  tray.read = [read = tray.read](const YAML::Node& n, const std::string& field, Scenario* s) {
    read(n, field, s);
    s->tray_line = n.Mark().line + 1;
  };
  t->push_back(Service(tray));
  t->push_back(Service(NumberField("shift_timeout_s", kShiftTimeoutS,
                                   [](auto& s) -> auto& { return s.shift_timeout_s; },
                                   "wall-time limit of one shift's process; past it the shift is recorded failed")));
}

// sweep: {vary: {FIELD: [level, ...]}}: each level checked by setting it
// on the scenario read so far (every section the table lists before it), so
// that a bad one is reported where it is written.
void ReadSweepVary(const YAML::Node& n, const std::string& field, Scenario* s) {
  if (!n.IsMap()) Throw(n, field, "expected a mapping {FIELD: [level, ...]}, got " + Show(n));
  if (n.size() == 0 || n.size() > kMaxSweepAxes) {
    Throw(n, field, "a sweep varies 1 or " + std::to_string(kMaxSweepAxes) + " fields, got " +
                        std::to_string(n.size()));
  }
  s->sweep.clear();
  for (const auto& entry : n) {
    SweepAxis axis;
    axis.path = entry.first.as<std::string>();
    const std::string at = field + "." + axis.path;
    const YAML::Node levels = entry.second;
    const std::vector<std::string> paths = SweepableFieldPaths();
    if (std::find(paths.begin(), paths.end(), axis.path) == paths.end()) {
      Scenario probe = *s;
      std::string error;
      SetScenarioField(&probe, axis.path, levels, &error);
      Throw(entry.first, field, error);
    }
    if (!levels.IsSequence() || levels.size() == 0) {
      Throw(levels, at, "expected a list of levels [level, ...], got " + Show(levels));
    }
    for (size_t i = 0; i < levels.size(); ++i) {
      Scenario probe = *s;
      std::string error;
      if (!SetScenarioField(&probe, axis.path, levels[i], &error)) {
        Throw(levels[i], at + "[" + std::to_string(i) + "]", error);
      }
      YAML::Emitter out;
      out << YAML::Flow << levels[i];
      axis.levels.push_back(out.c_str());
    }
    s->sweep.push_back(std::move(axis));
  }
}

void AddSweep(std::vector<ScenarioField>* t) {
  ScenarioField sweep = Mapping("sweep", "what `spatula sweep` varies (`spatula run` ignores it)");
  sweep.refusal[kService] = "is for flip and translate: a sweep runs trials, not shifts";
  t->push_back(sweep);
  ScenarioField vary = Make("sweep.vary", FieldKind::kSweepLevels, nullptr,
                            "1 or 2 fields of perturb, belief, realism or planner by path, each with its levels "
                            "(values of the field; a range field's level is a number or [lo, hi])");
  vary.in_json = InJson::kNever;  // a cell's scenario is the base with its levels set
  vary.read = ReadSweepVary;
  t->push_back(vary);
}

std::vector<ScenarioField> BuildTable() {
  std::vector<ScenarioField> t;
  AddIdentity(&t);
  AddTrials(&t);
  AddPerturb(&t);
  AddBelief(&t);
  AddRealism(&t);
  AddPlanner(&t);
  AddTrialSettings(&t);
  AddService(&t);
  AddSweep(&t);
  AddExpectFields(&t);
  // What a sweep varies: the sections a scenario's runs are compared over.
  for (ScenarioField& f : t) {
    const std::string section = f.parent();
    f.sweepable = f.kind != FieldKind::kMapping &&
                  (section == "perturb" || section == "belief" || section == "realism" || section == "planner");
  }
  return t;
}

}  // namespace

std::string ScenarioField::key() const {
  const size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string ScenarioField::parent() const {
  const size_t dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

const std::vector<ScenarioField>& ScenarioFields() {
  static const std::vector<ScenarioField> kTable = BuildTable();
  return kTable;
}

const ScenarioField* FindScenarioField(const std::string& path) {
  for (const ScenarioField& f : ScenarioFields()) {
    if (f.path == path) return &f;
  }
  return nullptr;
}

const char* FieldKindName(FieldKind kind) {
  switch (kind) {
    case FieldKind::kText: return "text";
    case FieldKind::kLongText: return "text (several lines)";
    case FieldKind::kChoice: return "name";
    case FieldKind::kBool: return "true or false";
    case FieldKind::kInteger: return "integer";
    case FieldKind::kIntegerRange: return "integer or [lo, hi]";
    case FieldKind::kNumber: return "number";
    case FieldKind::kRange: return "number or [lo, hi]";
    case FieldKind::kPair: return "[first, second]";
    case FieldKind::kPoint: return "[x, y, z]";
    case FieldKind::kPoints: return "list of [x, y, z]";
    case FieldKind::kPath: return "file path";
    case FieldKind::kMapping: return "mapping";
    case FieldKind::kList: return "list of mappings";
    case FieldKind::kSweepLevels: return "{FIELD: [level, ...]}";
    case FieldKind::kExpectations: return "{STAGE: {min_rate: R, on: point or lower}}";
  }
  return "?";
}

}  // namespace spatula::scenarios
