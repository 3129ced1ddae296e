// The planning benchmark behind `spatula bench`: planning time and
// convergence of pickup-and-flip over the Table I locations, a grid over the
// reachable grill and random locations, and translate between the six key
// points of Fig. 6, cold, warm from a plan library and against a baseline
// transcription in the same run. Prints tables and writes JSON; figures only,
// never pass/fail.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "planner/plan_library.h"
#include "planner/world.h"

namespace spatula::bench {

/// The kitchen as the planner sees it: its world and the nominal patty.
struct PlannerKitchen {
  planner::PlannerWorld world;
  planner::BurgerParams burger;
};

/// What `spatula bench` runs.
struct PlanningBenchOptions {
  std::string model;                ///< the MJCF world's path, as recorded in the JSON
  std::string out = "bench.json";   ///< the JSON summary written
  bool quick = false;               ///< two locations and one translate leg (a smoke run)
  int random = 0;                   ///< pickup-and-flip at this many random grill locations too
  uint64_t seed = 1;                ///< their draw
  planner::PlannerOptions planner;  ///< the options every plan is made with (Ipopt's included)
  /// Warm plans from this plan library too, when it is there and current.
  std::string library = planner::kDefaultPlanLibraryPath;
  bool no_library = false;          ///< cold plans only
  /// Each location planned cold with this transcription too ("paper",
  /// "condensed", "auto"), or with MUMPS for every KKT system ("mumps"),
  /// right after the default plan: the baseline of the same run ("none": skip).
  std::string baseline = "paper";
};

/// The pickup-and-flip locations the benchmark plans (m, world; bottom
/// centre), each labelled: the paper's Table I, then (unless `quick`: only
/// its first two) a 4 x 5 grid over the grill at its height, then `random`
/// locations drawn uniformly over the grill region with `seed`.
std::vector<std::pair<std::string, Eigen::Vector3d>> BenchFlipLocations(const planner::PlannerWorld& world, bool quick,
                                                                        int random, uint64_t seed);

/// Runs the benchmark, prints its tables on stdout and writes `options.out`.
/// Returns 0, 1 when the JSON could not be written, 2 on bad options.
int RunPlanningBench(const PlannerKitchen& kitchen, const PlanningBenchOptions& options);

}  // namespace spatula::bench
