#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "common/quantities.h"
#include "planner/world.h"
#include "trials/belief.h"
#include "trials/realism.h"

namespace spatula::scenarios {

/// A closed interval [lo, hi] a perturbation is drawn from, uniformly.
struct Range {
  double lo = 0, hi = 0;
};

/// What each trial draws (all optional; absent = the model's value).
struct PerturbSpec {
  double position_m = 0;      ///< uniform in the disc of this radius around the location, m
  double grill_height_m = 0;  ///< uniform in [-this, +this], m
  std::optional<Range> blade_friction;  ///< patty on blade (grease); the planner's cone uses it
  std::optional<Range> grill_friction;  ///< patty on grill (stickiness)
  std::optional<Range> burger_mass_kg;
  std::optional<Range> burger_diameter_m;
};

/// Planner settings a flip scenario may change (absent = the planner's
/// defaults, planner/world.h).
struct PlannerSpec {
  /// `kind: collocation` (the default, the paper's planner) or `kind:
  /// task_space` (the task-space baseline), or any kind a program
  /// registered (trials::RegisterTrialPlanner). In the scenario's JSON (and
  /// so its fingerprint) only when set.
  std::optional<std::string> kind;
  std::optional<double> flip_max_height_m;      ///< cap on the blade's height above the grill in the flip, m
  std::optional<double> flip_contact_fraction;  ///< fraction of the flip's nodes that keep the cone
  std::optional<double> scoop_press_m;          ///< blade planned this far below the told grill, m
  std::optional<double> scoop_max_duration_s;   ///< upper bound on the scoop's duration, s
  std::optional<double> velocity_weight;        ///< the natural cost's joint-speed term
  std::optional<double> time_weight;            ///< the natural cost's weight on T
  std::optional<planner::CostModel> cost;       ///< `cost: natural` or `cost: paper` (eq. 6)
  /// `transcription: paper`, `condensed` or `auto` (planner::Transcription).
  std::optional<planner::Transcription> transcription;
  /// `linear_solver: mumps`, `dense` or `auto` (planner::LinearSolver). In
  /// the scenario's JSON (and so its fingerprint) only when set.
  std::optional<planner::LinearSolver> linear_solver;
};

/// One `planner:` key of a scenario file: the PlannerSpec field it fills, the
/// PlannerOptions field it sets, and its allowed range (the quantity that
/// PlannerOptions::IsValid checks it against too).
struct PlannerSetting {
  const char* key;
  std::optional<double> PlannerSpec::*spec;
  double planner::PlannerOptions::*options;
  const Quantity* quantity;
  const char* doc;  ///< one line, for the scenario reference
};
/// Every `planner:` key; parsing, the fingerprint, the reports and the runner
/// all go through this list.
const std::array<PlannerSetting, 6>& PlannerSettings();
/// The planner kind a scenario's trials run with: its `kind`, else "collocation".
std::string ScenarioPlannerKind(const PlannerSpec& spec);
/// The scenario's planner options: the library's defaults, then its cost
/// model, then every numeric key it sets.
planner::PlannerOptions ScenarioPlannerOptions(const PlannerSpec& spec);
/// The `planner:` keys a scenario set, as JSON (the report's and the
/// fingerprint's), `cost` among them.
nlohmann::json PlannerSpecJson(const PlannerSpec& spec, bool with_unset);

enum class Behavior { kFlip, kTranslate, kService };
const char* BehaviorName(Behavior b);  ///< "flip", "translate", "service"

/// The most patties a service shift puts down (the grill holds about a dozen).
inline constexpr int kMaxServiceBurgers = 12;
/// A service's tray point may lie this far above or below the tray's top face, m.
inline constexpr double kTrayHeightToleranceM = 0.005;
/// Two patties of a service lie at least their diameter and this much apart
/// (centre to centre, grown by the placement radius), m: a gap the blade's
/// edge can enter between them.
inline constexpr double kServiceBurgerGapM = 0.01;

/// Flip: `locations: {random: {count: N, seed: S, z: Z}}`, points drawn
/// uniformly over where the planner can plan for a burger in the model's
/// world (trials::FindBurgerRegion), shrunk by perturb.position_m. Resolved
/// into Scenario::locations when the file is parsed.
struct RandomLocationsSpec {
  int count = 0;
  uint64_t seed = 0;
  double z_m = NAN;  ///< the grill height told; NaN: the model's
  int line = 0;      ///< 1-based line of the `locations:` entry
  int column = 0;
};

/// Service: one patty of the `burgers:` list.
struct ServiceBurgerSpec {
  double at_s = 0;  ///< shift time it is put down, s
  /// Where it is put down, bottom centre, m, world; z is the grill height
  /// the robot is told (one grill: every patty's z is the same).
  Eigen::Vector3d location_W = Eigen::Vector3d::Zero();
  int line = 0;  ///< 1-based line of the entry in the file
};

/// A scenario file (scenarios/*.yaml), validated.
/// One field a sweep varies (`sweep: {vary: {PATH: [LEVEL, ...]}}`, or
/// `spatula sweep --vary PATH=LEVEL,...`): its path and its levels.
struct SweepAxis {
  std::string path;  ///< one of SweepableFieldPaths (scenario_schema.h)
  /// Each level as YAML text, a value of the field ("2", "[0.3, 0.5]", "ideal").
  std::vector<std::string> levels;
};

/// One `expect:` entry: what a run of the scenario is expected to achieve
/// (scenarios/expectations.h evaluates it). Not in the fingerprint: it
/// decides the exit status, not what runs.
struct StageExpectation {
  /// Each location of a flip run (its Table I row), else the run's total.
  bool per_location = false;
  /// A stage as the report names it (ExpectationStages: scoop, pickup, flip,
  /// flip_paper; legs_passed, runs_passed; flipped, transferred).
  std::string stage;
  double min_rate = 0;    ///< the least success rate allowed, in [0, 1]
  bool on_lower = false;  ///< on the lower end of the 95 % Wilson interval, not on k/n
  int line = 0;           ///< 1-based line of the entry in the file
};

struct Scenario {
  std::string file;  ///< as given
  std::string name;
  std::string description;
  Behavior behavior = Behavior::kFlip;
  int trials = 1;         ///< per location (flip) or per run of the waypoints (translate)
  uint64_t seed = 1;
  /// Flip: burger locations p_b (bottom centre), m, world; z is the grill
  /// height the planner is told.
  std::vector<Eigen::Vector3d> locations;
  /// Set when `locations` was the random form (its points are in `locations`).
  std::optional<RandomLocationsSpec> random_locations;
  /// Translate: blade-centre key points visited in order, m, world; the
  /// burger starts on the blade at the first.
  std::vector<Eigen::Vector3d> waypoints;
  std::vector<int> point_lines;  ///< 1-based line of each location or waypoint in the file
  PerturbSpec perturb;
  /// What the robot is told, as the file's `belief:` section sets it (NaN:
  /// absent). TrialBelief fills the defaults: the low end of
  /// perturb.blade_friction (the greasiest blade the scenario draws) for the
  /// blade friction, each location's z for the grill height, the model's for
  /// the rest.
  trials::Belief belief;
  /// How far the cell is from the ideal world: `realism: paper` (the
  /// default), `ideal`, or a mapping {profile: NAME, FIELD: value, ...}.
  trials::RealismProfile realism = trials::PaperProfile();
  PlannerSpec planner;
  bool vision = true;  ///< plan from the detected pose (flip), not the true one
  /// The overhead camera re-solves its pose from the kitchen's markers at
  /// every look (trials/camera_locator.h); false: the installed calibration.
  bool camera_markers = true;
  std::string model;   ///< MJCF world, resolved path (default: the kitchen)
  /// Flip judge: landing margin in x and y, m (paper: 5 cm).
  double landing_margin_m = 0.05;
  /// Wall-time limit of one trial's process, s; it is recorded as failed.
  double trial_timeout_s = 300;

  // Service (behavior: service): whole shifts, one simulation each.
  int shifts = 1;  ///< independent repeats, each with its own draws
  /// Cooking time of the first and the second side, s.
  double cook_side1_s = 90, cook_side2_s = 60;
  /// The patties in the order the file lists them.
  std::vector<ServiceBurgerSpec> burgers;
  /// Centre of the tray's top face where finished patties go, m, world.
  Eigen::Vector3d tray_W = Eigen::Vector3d(0.50, 0.57, 0.06);
  int tray_line = 0;  ///< 1-based line of `tray:` (0: absent, the default)
  /// Wall-time limit of one shift's process, s; it is recorded as failed.
  double shift_timeout_s = 3600;

  /// The file's `sweep:` section (`spatula sweep`; `spatula run` ignores
  /// it): at most kMaxSweepAxes fields, each level already checked. Not in
  /// the fingerprint: a sweep's cells are the scenario with one level set.
  std::vector<SweepAxis> sweep;

  /// The file's `expect:` entries, in the order it lists them (total ones
  /// first). Not in the fingerprint.
  std::vector<StageExpectation> expect;
};

/// The stages an `expect:` entry of `behavior` may name, as its report
/// counts them: flip scoop, pickup, flip, flip_paper (Table I's chain);
/// translate legs_passed, runs_passed; service flipped, transferred.
std::vector<std::string> ExpectationStages(Behavior behavior);

/// The most fields one sweep varies (a line per level, or a heat map).
constexpr size_t kMaxSweepAxes = 2;

/// The longest scenario file read, bytes; a longer one is refused.
constexpr size_t kMaxScenarioBytes = 256 * 1024;

/// Reads and validates a scenario. On any problem returns nullopt and sets
/// `*error` to one message "FILE:LINE:COL: FIELD: what is wrong; allowed: ..."
/// (a problem with the whole file names its line 1). Checks that the text is
/// at most kMaxScenarioBytes of UTF-8 without control characters, then
/// types, unknown (misspelt) keys, ranges, NaN, inverted ranges and the
/// behaviour name; reachability is checked by CheckReachable. Never throws:
/// any text gives a Scenario or a message.
std::optional<Scenario> LoadScenario(const std::string& path, std::string* error);
/// The same from text (`file` names it in messages). An accepted text, and
/// every text field of the Scenario, is valid UTF-8.
std::optional<Scenario> ParseScenario(const std::string& text, const std::string& file, std::string* error);
/// A scenario file's bytes, at most kMaxScenarioBytes + 1 of them (so that
/// ParseScenario refuses a longer file and a device is not read for ever);
/// nullopt with "PATH: cannot read the scenario file..." in `*error`.
std::optional<std::string> ReadScenarioText(const std::string& path, std::string* error);

/// Every location (grown by the perturbation radius) lies where the planner
/// can reach a burger, and every waypoint is reachable; false with a message
/// naming the file, line, field and the allowed region. Loads the model.
/// A service scenario's burgers are checked the same way, and besides: every
/// two patties at least the largest diameter drawn plus kServiceBurgerGapM
/// apart (grown by the placement radius on both), and the tray point on the
/// model's `tray` geom's top face (the largest patty wholly on it, z within
/// kTrayHeightToleranceM).
bool CheckReachable(const Scenario& scenario, std::string* error);

/// The belief a trial of `scenario` at location `location_index` is given
/// (Scenario::belief with its defaults filled in; the model's values stay NaN).
/// A service shift's: the grill height its burgers' z gives (any index).
trials::Belief TrialBelief(const Scenario& scenario, int location_index);

/// The profile's settings as report.json and the fingerprint name them.
nlohmann::json RealismProfileJson(const trials::RealismProfile& profile);

/// The service fields (shifts, cook_s, burgers, tray) as report JSON and
/// the fingerprint name them; empty for other behaviours.
nlohmann::json ServiceSpecJson(const Scenario& scenario);

/// Stable fingerprint of everything that decides the results (for --resume):
/// the text of ScenarioJson (scenarios/scenario_schema.h).
std::string ScenarioFingerprint(const Scenario& scenario);

}  // namespace spatula::scenarios
