#pragma once

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include "planner/plan_library.h"
#include "planner/world.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "vision/sensor_noise.h"

namespace spatula::cli {

/// Each subcommand registers its options on `app` and sets its callback. The
/// callback's exit code goes to `*exit_code` (0 ok, 1 failure, 2 bad input,
/// 3 an expectation failed or a significant regression).
void AddModelCommand(CLI::App* app, int* exit_code);
/// `spatula render`: the world, rendered off-screen, to a PNG (cli/render_command.cc).
void AddRenderCommand(CLI::App* app, int* exit_code);
/// `spatula detect`: render the overhead camera, detect burgers, compare with
/// the truth (cli/detect_command.cc).
void AddDetectCommand(CLI::App* app, int* exit_code);
/// `spatula bench-vision`: the detector on rendered images across the
/// envelope (cli/bench_vision_command.cc).
void AddBenchVisionCommand(CLI::App* app, int* exit_code);
/// `spatula plan`: translate or pickup-and-flip to plan.json (cli/plan_command.cc).
void AddPlanCommand(CLI::App* app, int* exit_code);
/// `spatula bench`: planning-time figures (cli/bench_command.cc).
void AddBenchCommand(CLI::App* app, int* exit_code);
/// `spatula export-go-to`: one go_to NLP as JSON with spatula's cold solve of
/// it, for a peer solver in bench/ (cli/export_go_to_command.cc).
void AddExportGoToCommand(CLI::App* app, int* exit_code);
/// `spatula library build|check`: the plan library (cli/library_command.cc).
void AddLibraryCommand(CLI::App* app, int* exit_code);
/// `spatula trial`: plan, track in MuJoCo and judge pickup-and-flip (cli/trial_command.cc).
void AddTrialCommand(CLI::App* app, int* exit_code);
/// `spatula run`: a scenario file's trials and reports (cli/run_command.cc).
void AddRunCommand(CLI::App* app, int* exit_code);
/// `spatula replay RUN_DIR --trial N`: one trial of a finished run rerun and
/// checked against its record (cli/replay_command.cc).
void AddReplayCommand(CLI::App* app, int* exit_code);
/// `spatula sweep`: a scenario over the levels of one or two fields (cli/sweep_command.cc).
void AddSweepCommand(CLI::App* app, int* exit_code);
/// `spatula service`: a service scenario's shifts and reports (cli/service_command.cc).
void AddServiceCommand(CLI::App* app, int* exit_code);
/// `spatula merge OUT SHARD_DIR...`: a run's shard folders as one run
/// folder (cli/merge_command.cc).
void AddMergeCommand(CLI::App* app, int* exit_code);
/// `spatula slurm SCENARIO --out DIR --tasks N`: a Slurm job array of the
/// run's shards and the merge after them (cli/slurm_command.cc).
void AddSlurmCommand(CLI::App* app, int* exit_code);
/// `spatula compare`: two runs, stage by stage, with exact tests (cli/compare_command.cc).
void AddCompareCommand(CLI::App* app, int* exit_code);
/// `spatula figures`: the README's current figures from runs (cli/figures_command.cc).
void AddFiguresCommand(CLI::App* app, int* exit_code);
/// `spatula scenario-fields`: the scenario fields' reference (cli/scenario_fields_command.cc).
void AddScenarioFieldsCommand(CLI::App* app, int* exit_code);

/// After a run: prints "spatula COMMAND: expectation failed: ..." to stderr
/// for each failed entry of the report's "expectations" (report.json,
/// service.json at `report_path`); returns 3 when one failed, 0 when none
/// did, 1 when the report cannot be read (cli/run_gates.cc).
int ExpectationsStatus(const std::string& command, const std::string& report_path);
/// --junit FILE checked before a run starts: 2, with a message on stderr,
/// when FILE's folder does not exist or FILE is a folder; 0 otherwise (and
/// for an empty path).
int CheckJunitPath(const std::string& command, const std::string& path);
/// --junit FILE: the finished runs (folder, suite name; an empty name is the
/// scenario's) as one JUnit XML document named `name` at `path`, written
/// atomically (scenarios/junit.h). 0 written; 1, with a message on stderr,
/// when a run cannot be read or the file written.
int WriteJunit(const std::string& command, const std::vector<std::pair<std::string, std::string>>& runs,
               const std::string& name, const std::string& path);

/// The kitchen at `path` as the planner sees it: the model, the planner's
/// world and the patty. False with `*error` on a bad model.
struct PlannerKitchen {
  sim::ModelPtr model;
  planner::PlannerWorld world;
  planner::BurgerParams burger;
};
bool LoadPlannerKitchen(const std::string& path, PlannerKitchen* out, std::string* error);

/// Where a command finds the plan library: --library FILE (default
/// planner::kDefaultPlanLibraryPath) and --no-library.
struct PlanLibraryArgs {
  std::string path = planner::kDefaultPlanLibraryPath;
  bool off = false;
};
void AddPlanLibraryOptions(CLI::App* command, PlanLibraryArgs* args);
/// The library args name, if it is there, readable, and current for the
/// world at `model_path` and `options` (planner::PlanLibraryIsCurrent);
/// otherwise null, and the command plans cold. `*note` says which and why.
std::shared_ptr<const planner::PlanLibrary> LoadPlanLibrary(const PlanLibraryArgs& args, const std::string& model_path,
                                                            const planner::PlannerOptions& options, std::string* note);
/// The same for a command that has the planner's world and patty already.
std::shared_ptr<const planner::PlanLibrary> LoadPlanLibrary(const PlanLibraryArgs& args,
                                                            const planner::PlannerWorld& world,
                                                            const planner::BurgerParams& burger,
                                                            const planner::PlannerOptions& options, std::string* note);

/// Parses repeated "--ipopt NAME=VALUE" texts and checks them against
/// Ipopt's registered options; false, with a message, on the first bad one.
bool ParseIpoptOptions(const std::vector<std::string>& texts,
                       std::vector<std::pair<std::string, std::string>>* options, std::string* error);

/// The kitchen set up for a picture, shared by render and detect.
struct KitchenScene {
  sim::ModelPtr model;
  sim::DataPtr data;
  sim::KitchenLayout layout;
  /// Height of the burger's top face above its body origin, along body z, m
  /// (from the burger's collision geoms).
  double burger_top_offset_m = 0;
  /// Thickness of the burger, m (same source).
  double burger_thickness_m = 0;
  /// The camera's exposure and read noise of a realism draw (none by default).
  vision::SensorNoise noise;
};

/// Loads the world at `model_path`, resets it to the home keyframe, if `park`
/// turns joint1 to the end of its range nearest pi (the arm behind its base,
/// out of the overhead camera's view), and if `burger_xy` is not null (X, Y,
/// m, world) lays the burger flat on the grill there, where it must lie
/// wholly on the grill (sim::BurgerRangeOnGrill); then mj_forward. On bad
/// input prints "spatula <command>: ..." and returns 2; otherwise 0.
int LoadKitchenScene(const std::string& command, const std::string& model_path,
                     const std::array<double, 2>* burger_xy, bool park, KitchenScene* scene);

/// Gives `scene` the look (lights, patty colours) and the camera's exposure
/// and noise of realism profile `profile`'s draw `seed` (trials/realism.h;
/// "ideal": the model's), then mj_forward. The camera's calibration error
/// and the rest of the draw are left out: the picture is the point.
void ApplyRealismLook(const std::string& profile, uint64_t seed, KitchenScene* scene);
/// Adds `--realism PROFILE` and `--seed N` (of ApplyRealismLook) to `cmd`.
void AddRealismLookOptions(CLI::App* cmd, std::string* profile, uint64_t* seed);

/// p_W of the centre of the burger's top face now, m, world.
Eigen::Vector3d BurgerTopCentre(const KitchenScene& scene);

}  // namespace spatula::cli
