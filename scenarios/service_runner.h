#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/run_pipeline.h"
#include "scenarios/scenario.h"
#include "trials/realism.h"
#include "trials/service.h"

namespace spatula::scenarios {

/// The seed of shift `shift` (0-based) of `scenario`: its own stream, apart
/// from any flip trial's.
uint64_t ShiftSeed(const Scenario& scenario, int shift);

/// One ServiceOptions per shift of a service scenario (none for another
/// behaviour), in shift order: a pure function of the scenario and its seed.
/// Per patty (a stream of its own, so that adding a patty leaves the others'
/// draws): the placement offset uniform in the disc of perturb.position_m,
/// the mass and the diameter. Per shift: the grill height offset within
/// +-perturb.grill_height_m, the blade and grill friction, and the realism
/// profile's draw (trials/realism.h: the arm as built, the camera's pose
/// into the truth; the joint sensing into the tracker; the camera's sensor
/// noise). The robot's belief, planner and judge options are the scenario's.
/// world.grill_height_offset_m is the drawn offset about the told grill
/// height (the patties' z); RunOneShift adds the told height's offset from
/// the model's grill, as PlaceBurgerAtLocation does for a flip trial.
std::vector<trials::ServiceOptions> DrawShifts(const Scenario& scenario);
/// Shift `shift` of DrawShifts, 0 <= shift < scenario.shifts, drawn alone: a
/// function of the scenario and the index (scenarios/draws.h).
trials::ServiceOptions DrawShift(const Scenario& scenario, int shift);

/// Runs shift `shift` of `options` (DrawShifts' entry) in this process and
/// returns its shifts.jsonl record (ShiftRecord). With `frames_dir` not
/// empty, a frame of both cameras at the end of each task is written there.
nlohmann::json RunOneShift(const Scenario& scenario, int shift, const trials::ServiceOptions& options,
                           const std::string& frames_dir);

/// A shift's record: its index, seed, the draws (per patty, the shift's
/// world and realism draw) and every field of `result` (NaN as null).
nlohmann::json ShiftRecord(const Scenario& scenario, int shift, const trials::ServiceOptions& options,
                           const trials::ServiceShiftResult& result);

/// A shift whose process ended without a record (crash, timeout): ok false
/// and `why` as its message, no burgers.
nlohmann::json FailedShiftRecord(int shift, uint64_t seed, const std::string& why);

/// `spatula service`'s options: the run folder's and processes' (out_dir,
/// jobs, resume, progress: run_pipeline.h), and the shifts'.
struct ServiceRunOptions : RunPipelineOptions {
  bool save_frames = false;  ///< DIR/frames/shift_NN/ at the end of each task
  /// Every shift's pickup-and-flips from home warm-start from it; none: cold.
  std::shared_ptr<const planner::PlanLibrary> plan_library;
};

/// `spatula service`: the scenario's shifts as the units of a run
/// (run_pipeline.h RunPipeline): every shift in its own process, `jobs` at a
/// time, each record appended to DIR/shifts.jsonl as it finishes (a shift
/// that crashes or fails is recorded with its reason and the run goes on;
/// with `resume`, only the shifts it lacks); then DIR/service.json,
/// service.md, service.csv and timeline.png. DIR must not hold a service run
/// already unless resumed (nothing is written then). Returns the exit
/// status (0 done, 1 could not write, 2 bad use of DIR) and sets `*error`
/// when not 0.
int RunService(const Scenario& scenario, const std::string& scenario_text, const ServiceRunOptions& options,
               std::string* error);

/// Writes service.json, service.csv, service.md, timeline.png and
/// report.html into run folder `dir` from `outcome` (every shift record):
/// what RunService writes after its shifts, and `spatula merge` after
/// merging shards. A `note` not empty is service.json's "note" and the
/// first paragraph of service.md. Returns the exit status (0 written, 1 not).
int WriteServiceReports(const Scenario& scenario, const std::string& dir, const RunOutcome& outcome,
                        const std::string& note, std::string* error);

/// service.json's content from the shift records (any order): the scenario,
/// each shift in index order, and the totals.
nlohmann::json BuildServiceReport(const Scenario& scenario, const std::vector<nlohmann::json>& shifts);
/// service.md: totals, shifts, burgers and conflicts, from BuildServiceReport's result.
std::string ServiceMarkdown(const nlohmann::json& report);
/// service.csv: one row per patty per shift.
std::string ServiceCsv(const nlohmann::json& report);

/// A patty's side time counts as on time within this of its cook time, s.
inline constexpr double kCookToleranceS = 3.0;

/// The timeline's geometry, px.
struct TimelineLayout {
  int width_px = 1600;
  int margin_left_px = 110, margin_right_px = 30;
  int title_px = 60;          ///< the figure's title and legend
  int panel_head_px = 28;     ///< each shift's heading
  int row_px = 22;            ///< one patty's row
  int robot_row_px = 34;      ///< the robot's row
  int axis_px = 34;           ///< the time axis under each panel
  int panel_gap_px = 16;
  /// Shifts drawn (the first ones); the rest are only in the reports.
  int max_panels = 10;
};
/// The height of the timeline of `report` with `layout`, px.
int TimelineHeightPx(const nlohmann::json& report, const TimelineLayout& layout = {});
/// Draws timeline.png of `report` (BuildServiceReport's) to `path` with
/// OpenCV: one panel per shift, a row per patty with side 1 and side 2 as
/// bars (a side never ended drawn hatched to the shift's end) and the cook
/// target marked, under them the robot's tasks (flip and transfer colours,
/// their planned segments, the planning before each), a time axis in s, a
/// legend. False with a message naming the path.
bool WriteTimeline(const nlohmann::json& report, const std::string& path, std::string* error,
                   const TimelineLayout& layout = {});

}  // namespace spatula::scenarios
