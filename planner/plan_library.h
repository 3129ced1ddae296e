#pragma once

// A library of solved pickup-and-flip plans over the grill, each from home,
// kept to warm-start the plan for a patty near them: Ipopt starts from the
// neighbours' solutions, blended, and the nearest one's multipliers
// (PlanLibrary::SeedsFor) instead of an IK guess and mu_init = 0.1.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planner/sequence_planner.h"
#include "planner/world.h"

namespace spatula::planner {

/// Where plan, trial and run look for the library unless told otherwise
/// (relative to the working directory, as the model's path is), and what
/// `spatula library build` writes.
inline constexpr const char* kDefaultPlanLibraryPath = "build/plan_library.cbor";
/// The default grid spacing, m, and its inset from the grill region's edges.
inline constexpr double kDefaultLibraryStepM = 0.05;
inline constexpr double kLibraryInsetM = 0.0;
/// How far from a library plan's patty a warm start is still tried, m.
inline constexpr double kDefaultLibraryReachM = 0.1;

/// One solved plan of the library.
struct LibraryPlan {
  Eigen::Vector3d p_b_W = Eigen::Vector3d::Zero();  ///< the patty's bottom centre it was planned for, m
  PlanSeeds seeds;                                  ///< every segment, in order
  std::vector<double> costs;                        ///< each segment's optimal cost
};

struct PlanLibrary {
  /// Every plan starts here (the world's q_home when built), rad.
  JointVec<double> q_start = JointVec<double>::Zero();
  /// The friction coefficient its cones used. A plan for another (a trial's
  /// believed blade friction) still starts warm from it, as from a plan for
  /// a patty a few centimetres away.
  double mu = 0;
  std::vector<LibraryPlan> plans;
  /// The plan whose p_b is nearest `p_b_W` in x and y, within
  /// `max_distance_m`; nullptr if none is.
  const LibraryPlan* Nearest(const Eigen::Vector3d& p_b_W, double max_distance_m) const;
  /// Warm-start seeds for a patty at `p_b_W`. When the four plans at the
  /// corners of the library's grid cell around it are all there, within
  /// `max_distance_m`, with segments of the same shapes: their trajectories
  /// and durations blended bilinearly in x and y, with the multipliers of the
  /// corner nearest p_b. Otherwise the nearest plan's seeds within
  /// `max_distance_m`; empty if there is none. `corners` (optional) gets how
  /// many plans went into the trajectories: 4, 1 or 0.
  ///
  /// Why a blend: the optimum moves smoothly with the patty, so the blend is
  /// off by second order in the grid step where the nearest plan is off by
  /// first order. Why the nearest corner's multipliers: a blend of them makes
  /// every row active at any corner partly active, and the flip takes
  /// more iterations from it.
  PlanSeeds SeedsFor(const Eigen::Vector3d& p_b_W, double max_distance_m, int* corners = nullptr) const;
};

/// Where a library plans: a grid over the world's grill region, `step_m`
/// apart in x and y, inset by `inset_m` from its edges, at the grill height.
std::vector<Eigen::Vector3d> LibraryGrid(const PlannerWorld& world, double step_m, double inset_m);

/// Plans a pickup-and-flip from home at each of `locations` (cold) and keeps
/// the ones that succeed. `failed` (optional) gets the locations that did not,
/// with the planner's message.
PlanLibrary BuildPlanLibrary(const PlannerWorld& world, const PlannerOptions& options, const BurgerParams& burger,
                             const std::vector<Eigen::Vector3d>& locations,
                             std::vector<std::string>* failed = nullptr);

/// Whether `library` was built for this world, options (but for mu, taken as
/// the library's) and patty: its first plan re-solved warm from its own
/// seeds must converge at once (at most `max_iterations` Ipopt iterations
/// per segment) to the cost it recorded. A library of another cost, other
/// bounds or another model fails here, so that it is never used for
/// problems it was not built for. False with a message saying why.
bool PlanLibraryIsCurrent(const PlanLibrary& library, const PlannerWorld& world, const PlannerOptions& options,
                          const BurgerParams& burger, std::string* message, int max_iterations = 5);

/// Writes `library` as CBOR (nlohmann::json::to_cbor), atomically. False with
/// `*error` naming the path on failure.
bool WritePlanLibrary(const std::string& path, const PlanLibrary& library, std::string* error);
/// Reads a library written by WritePlanLibrary. False with `*error` naming
/// the file and what is wrong (unreadable, not CBOR, a field missing or of
/// the wrong shape); `*library` is then left empty.
bool ReadPlanLibrary(const std::string& path, PlanLibrary* library, std::string* error);

/// Plans a pickup-and-flip at p_b from `start`, warm from the library's
/// seeds for p_b (PlanLibrary::SeedsFor, within `max_distance_m`) when
/// `library` is given and `start` is its start; cold otherwise (and wherever
/// a warm segment fails). `seed_plans` (optional) gets how many library
/// plans went into the seeds (SeedsFor's `corners`; 0 when planned cold).
Plan PlanPickupAndFlipFromLibrary(const PlannerWorld& world, const PlannerOptions& options,
                                  const BurgerParams& burger, const Eigen::Vector3d& p_b, const SegmentStart& start,
                                  const PlanLibrary* library, double max_distance_m = kDefaultLibraryReachM,
                                  int* seed_plans = nullptr);

}  // namespace spatula::planner
