#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/planning_bench.h"
#include "common/atomic_file.h"
#include "common/demand.h"
#include "common/random.h"
#include "common/stats.h"
#include "common/stopwatch.h"
#include "planner/blas_threads.h"
#include "planner/motion_metrics.h"
#include "planner/plan_library.h"
#include "planner/sequence_planner.h"

namespace spatula::bench {
namespace {

struct Samples {
  std::vector<double> time_s;
  std::vector<double> iterations;
  int runs = 0, converged = 0;
  void Add(bool ok, double t, int iters) {
    ++runs;
    converged += ok ? 1 : 0;
    time_s.push_back(t);
    iterations.push_back(iters);
  }
};

nlohmann::json ToJson(const Summary& s) { return {{"median", s.median}, {"p95", s.p95}, {"max", s.max}}; }

nlohmann::json SummaryJson(const Samples& s) {
  return {{"runs", s.runs},
          {"converged", s.converged},
          {"convergence_rate", s.runs ? static_cast<double>(s.converged) / s.runs : 0.0},
          {"solve_time_s", ToJson(Summarise(s.time_s))},
          {"iterations", ToJson(Summarise(s.iterations))}};
}

void PrintRow(const std::string& name, const Samples& s) {
  const Summary t = Summarise(s.time_s), it = Summarise(s.iterations);
  std::printf("  %-22s %5d/%-5d %9.3f %9.3f %9.3f %8.0f %8.0f %8.0f\n", name.c_str(), s.converged, s.runs, t.median,
              t.p95, t.max, it.median, it.p95, it.max);
}

// The paper's Table I, then (unless quick) a 4 x 5 grid over the grill
// region at height `h`, m.
std::vector<std::pair<std::string, Eigen::Vector3d>> FlipLocations(bool quick, double h) {
  std::vector<std::pair<std::string, Eigen::Vector3d>> locations = {
      {"table1", {0.64, -0.33, 0.073}}, {"table1", {0.75, 0.00, 0.073}}, {"table1", {0.76, 0.09, 0.072}},
      {"table1", {0.64, -0.33, 0.072}}, {"table1", {0.68, -0.31, 0.072}}, {"table1", {0.69, -0.16, 0.072}},
      {"table1", {0.73, -0.13, 0.072}}, {"table1", {0.73, -0.18, 0.072}}, {"table1", {0.75, -0.45, 0.072}},
      {"table1", {0.84, 0.12, 0.072}}};
  if (quick) {
    locations.resize(2);
    return locations;
  }
  for (double x : {0.60, 0.70, 0.80, 0.90}) {
    for (double y : {-0.50, -0.30, -0.10, 0.10, 0.20}) locations.push_back({"grid", {x, y, h}});
  }
  return locations;
}

// `count` locations drawn uniformly over the grill region the planner
// accepts (PlannerWorld::grill_x_range_m, grill_y_range_m) at height `h`.
std::vector<std::pair<std::string, Eigen::Vector3d>> RandomLocations(const planner::PlannerWorld& world, int count,
                                                                    uint64_t seed, double h) {
  RandomStream random(MixSeed(seed));
  std::vector<std::pair<std::string, Eigen::Vector3d>> out;
  for (int k = 0; k < count; ++k) {
    const double x = random.Uniform(world.grill_x_range_m[0], world.grill_x_range_m[1]);
    const double y = random.Uniform(world.grill_y_range_m[0], world.grill_y_range_m[1]);
    out.push_back({"random", {x, y, h}});
  }
  return out;
}

// What the pickup-and-flip plans took, per segment and whole.
// One segment's motion as planned, and the grill height it is measured from.
struct MeasuredMotion {
  planner::SegmentMotion m;
  double grill_height_m = 0;
};

// The motion figures bench.json reports, per segment run and summarised
// over the locations: one list, so that the two agree.
struct MotionFigure {
  const char* key;
  double (*value)(const MeasuredMotion&);
};
const std::array<MotionFigure, 11>& MotionFigures() {
  static const std::array<MotionFigure, 11> kFigures = {{
      {"duration_s", [](const MeasuredMotion& x) { return x.m.duration_s; }},
      {"wrist_path_rad", [](const MeasuredMotion& x) { return x.m.wrist_path_rad; }},
      {"wrist_net_rad", [](const MeasuredMotion& x) { return x.m.wrist_net_rad; }},
      {"wrist_excess_rad", [](const MeasuredMotion& x) { return x.m.WristExcessRad(); }},
      {"arm_path_rad", [](const MeasuredMotion& x) { return x.m.arm_path_rad; }},
      {"arm_net_rad", [](const MeasuredMotion& x) { return x.m.arm_net_rad; }},
      {"blade_path_m", [](const MeasuredMotion& x) { return x.m.blade_path_m; }},
      {"blade_straight_m", [](const MeasuredMotion& x) { return x.m.blade_straight_m; }},
      {"blade_excess_m", [](const MeasuredMotion& x) { return x.m.BladeExcessM(); }},
      {"blade_min_x_m", [](const MeasuredMotion& x) { return x.m.blade_min_x_m; }},
      {"max_height_above_grill_m", [](const MeasuredMotion& x) { return x.m.blade_max_z_m - x.grill_height_m; }},
  }};
  return kFigures;
}

// One figure over every run of a segment.
std::vector<double> Column(const std::vector<MeasuredMotion>& runs, const char* key) {
  const auto& figures = MotionFigures();
  const auto it = std::find_if(figures.begin(), figures.end(),
                               [key](const MotionFigure& f) { return std::string(f.key) == key; });
  SPATULA_DEMAND(it != figures.end());
  std::vector<double> out;
  for (const MeasuredMotion& r : runs) out.push_back(it->value(r));
  return out;
}

nlohmann::json MotionJson(const MeasuredMotion& x) {
  nlohmann::json path = nlohmann::json::array(), net = nlohmann::json::array();
  for (int j = 0; j < kNumJoints; ++j) {
    path.push_back(x.m.joint_path_rad[j]);
    net.push_back(x.m.joint_net_rad[j]);
  }
  nlohmann::json out = {{"joint_path_rad", path}, {"joint_net_rad", net}};
  for (const MotionFigure& f : MotionFigures()) out[f.key] = f.value(x);
  return out;
}

struct FlipFigures {
  std::map<std::string, Samples> per_segment;
  std::map<std::string, std::vector<MeasuredMotion>> motion;
  std::vector<double> motion_time_s;  ///< total motion of each full plan
  std::map<std::string, Samples> per_set;  ///< table1, grid, random
  Samples full;
  /// Wall time of each whole PlanPickupAndFlip call, s, cold and warm:
  /// building the problems (the IK guesses), row screening and its re-check,
  /// Ipopt's set-up, and the solves (which are all `full` counts).
  std::vector<double> wall_s, warm_wall_s;
  /// With a library: the same plans warm from its nearest plan, each right
  /// after its cold one; full, per segment and per set, and how far the
  /// nearest library plan was.
  Samples warm_full;
  std::map<std::string, Samples> warm_per_segment, warm_per_set;
  std::vector<double> warm_distance_m;
  int warm_same_cost = 0;  ///< warm plans whose total cost is the cold one's within 0.5 %
  int warm_blended = 0;    ///< warm plans seeded by a blend of four library plans
  /// With a baseline transcription: the same plans cold in it.
  Samples baseline_full;
  std::map<std::string, Samples> baseline_per_segment;
  std::string baseline_name;           ///< --baseline: a transcription, or mumps
  std::string baseline_transcription;  ///< the baseline plans' transcription
  std::string baseline_linear_solver;  ///< and linear solver
  int baseline_same_cost = 0;  ///< baseline plans whose total cost is the default one's within 0.5 %
  nlohmann::json runs = nlohmann::json::array();
};

double TotalCost(const planner::Plan& plan) {
  double c = 0;
  for (const planner::PlannedSegment& s : plan.segments) c += s.result.cost;
  return c;
}

FlipFigures BenchFlips(const PlannerKitchen& w, const planner::PlannerOptions& options,
                       const std::vector<std::pair<std::string, Eigen::Vector3d>>& locations,
                       const planner::PlanLibrary* library, const planner::PlannerOptions* baseline,
                       const std::string& baseline_name) {
  FlipFigures out;
  if (baseline != nullptr) {
    out.baseline_name = baseline_name;
    out.baseline_transcription = planner::TranscriptionName(baseline->transcription);
    out.baseline_linear_solver = planner::LinearSolverName(baseline->solver.linear_solver);
  }
  const planner::SegmentStart home{w.world.q_home, planner::JointVec<double>::Zero()};
  std::printf("pickup and flip at %zu locations:\n", locations.size());
  for (const auto& [set, p_b] : locations) {
    const Stopwatch cold;
    const planner::Plan plan = planner::PlanPickupAndFlip(w.world, options, w.burger, p_b, home);
    const double wall_s = cold.ElapsedS();
    if (plan.success) out.wall_s.push_back(wall_s);
    nlohmann::json warm_json;
    if (library != nullptr) {
      const planner::LibraryPlan* near = library->Nearest(p_b, planner::kDefaultLibraryReachM);
      int corners = 0;
      const Stopwatch warm_watch;
      const planner::Plan warm = planner::PlanPickupAndFlipFromLibrary(
          w.world, options, w.burger, p_b, home, library, planner::kDefaultLibraryReachM, &corners);
      const double warm_wall_s = warm_watch.ElapsedS();
      if (warm.success) out.warm_wall_s.push_back(warm_wall_s);
      out.warm_blended += corners == 4 ? 1 : 0;
      int warm_iterations = 0;
      for (const planner::PlannedSegment& s : warm.segments) {
        out.warm_per_segment[s.name].Add(s.result.success, s.result.solve_time_s, s.result.iterations);
        warm_iterations += s.result.iterations;
      }
      out.warm_full.Add(warm.success, warm.total_solve_time_s, warm_iterations);
      out.warm_per_set[set].Add(warm.success, warm.total_solve_time_s, warm_iterations);
      const double d = near != nullptr ? (near->p_b_W - p_b).head<2>().norm() : -1;
      if (near != nullptr) out.warm_distance_m.push_back(d);
      const bool same = warm.success && plan.success &&
                        std::abs(TotalCost(warm) - TotalCost(plan)) <= 5e-3 * std::abs(TotalCost(plan));
      out.warm_same_cost += same ? 1 : 0;
      warm_json = {{"success", warm.success}, {"total_solve_time_s", warm.total_solve_time_s},
                   {"wall_time_s", warm_wall_s},
                   {"iterations", warm_iterations}, {"nearest_library_plan_m", d}, {"seed_library_plans", corners},
                   {"same_cost", same},
                   {"cost", TotalCost(warm)}};
    }
    nlohmann::json baseline_json;
    if (baseline != nullptr) {
      const planner::Plan base = planner::PlanPickupAndFlip(w.world, *baseline, w.burger, p_b, home);
      int base_iterations = 0;
      for (const planner::PlannedSegment& s : base.segments) {
        out.baseline_per_segment[s.name].Add(s.result.success, s.result.solve_time_s, s.result.iterations);
        base_iterations += s.result.iterations;
      }
      out.baseline_full.Add(base.success, base.total_solve_time_s, base_iterations);
      const bool same = base.success && plan.success &&
                        std::abs(TotalCost(base) - TotalCost(plan)) <= 5e-3 * std::abs(TotalCost(plan));
      out.baseline_same_cost += same ? 1 : 0;
      baseline_json = {{"transcription", planner::TranscriptionName(baseline->transcription)},
                       {"linear_solver", planner::LinearSolverName(baseline->solver.linear_solver)},
                       {"baseline", out.baseline_name}, {"success", base.success},
                       {"total_solve_time_s", base.total_solve_time_s}, {"iterations", base_iterations},
                       {"same_cost", same}, {"cost", TotalCost(base)}};
    }
    int iterations = 0;
    double motion_s = 0;
    nlohmann::json segs = nlohmann::json::array();
    for (const planner::PlannedSegment& s : plan.segments) {
      out.per_segment[s.name].Add(s.result.success, s.result.solve_time_s, s.result.iterations);
      iterations += s.result.iterations;
      nlohmann::json seg = {{"name", s.name}, {"status", s.result.status_name}, {"solve_time_s", s.result.solve_time_s},
                            {"iterations", s.result.iterations}, {"attempts", s.attempts}};
      if (s.result.success) {
        const MeasuredMotion m{planner::MeasureSegmentMotion(w.world.robot, s.result.trajectory), p_b.z()};
        out.motion[s.name].push_back(m);
        seg["motion"] = MotionJson(m);
        motion_s += m.m.duration_s;
      }
      segs.push_back(seg);
    }
    out.full.Add(plan.success, plan.total_solve_time_s, iterations);
    out.per_set[set].Add(plan.success, plan.total_solve_time_s, iterations);
    if (plan.success) out.motion_time_s.push_back(motion_s);
    std::printf("  %-6s (%.2f, %+.2f, %.3f)  %-8s %6.3f s  %4.2f s of motion  %s\n", set.c_str(), p_b.x(), p_b.y(),
                p_b.z(), plan.success ? "ok" : "FAILED", plan.total_solve_time_s, motion_s,
                plan.success ? "" : plan.message.c_str());
    out.runs.push_back({{"set", set}, {"burger", {p_b.x(), p_b.y(), p_b.z()}}, {"success", plan.success},
                        {"total_solve_time_s", plan.total_solve_time_s}, {"wall_time_s", wall_s},
                        {"motion_time_s", motion_s},
                        {"cost", TotalCost(plan)}, {"segments", segs}});
    if (library != nullptr) out.runs.back()["warm"] = warm_json;
    if (baseline != nullptr) out.runs.back()["baseline"] = baseline_json;
  }
  return out;
}

// Fig. 6: three key points over the grill (height `h`, m), three over the
// tray; translate from each to the next with the burger on the flat blade.
Samples BenchTranslates(const PlannerKitchen& w, const planner::PlannerOptions& options, bool quick, double h) {
  const std::vector<Eigen::Vector3d> key_points = {
      {0.65, -0.30, h + 0.05}, {0.80, -0.10, h + 0.05}, {0.70, 0.10, h + 0.05},
      {0.45, 0.50, 0.11},      {0.55, 0.62, 0.11},      {0.60, 0.48, 0.11}};
  Samples translate;
  std::printf("translate between the %zu key points of Fig. 6:\n", key_points.size());
  planner::SitePoseTarget first;
  first.p_WS = key_points[0];
  const planner::IkResult ik0 = planner::SolveInverseKinematics(w.world.robot, first, w.world.q_home);
  planner::SegmentStart at{ik0.q, planner::JointVec<double>::Zero()};
  const int legs = quick ? 1 : static_cast<int>(key_points.size());
  for (int k = 0; k < legs; ++k) {
    planner::SitePoseTarget goal;
    goal.p_WS = key_points[(k + 1) % key_points.size()];
    const planner::Plan plan = planner::PlanTranslate(w.world, options, at, goal);
    const planner::PlannedSegment& s = plan.segments.front();
    translate.Add(plan.success, s.result.solve_time_s, s.result.iterations);
    std::printf("  leg %d -> %d  %-8s %6.3f s  %4d iterations\n", k, (k + 1) % 6, plan.success ? "ok" : "FAILED",
                s.result.solve_time_s, s.result.iterations);
    if (plan.success) {
      const planner::NodeTrajectory& tr = s.result.trajectory;
      at.q = tr.q.row(tr.num_nodes() - 1).transpose();
    }
  }
  return translate;
}

// The table of medians, p95 and maxima; returns the per-segment JSON.
nlohmann::json PrintTable(const FlipFigures& flips, const Samples& translate) {
  std::printf("\n  %-22s %11s %9s %9s %9s %8s %8s %8s\n", "segment", "converged", "median s", "p95 s", "max s",
              "it med", "it p95", "it max");
  nlohmann::json segments_json;
  for (const char* name : {planner::kGoTo, planner::kScoop, planner::kPickup, planner::kFlip, planner::kTurnBack}) {
    const auto it = flips.per_segment.find(name);
    const Samples none;
    const Samples& s = it == flips.per_segment.end() ? none : it->second;
    PrintRow(name, s);
    segments_json[name] = SummaryJson(s);
  }
  PrintRow("translate", translate);
  PrintRow("pickup-and-flip (5)", flips.full);
  for (const auto& [set, samples] : flips.per_set) PrintRow("  at " + set, samples);
  return segments_json;
}

// The default transcription against the baseline one, cold, the same
// locations in the same run.
nlohmann::json PrintBaselineTable(const FlipFigures& flips) {
  if (flips.baseline_full.runs == 0) return nlohmann::json::object();
  const std::string what = flips.baseline_name == "mumps" ? "MUMPS for every KKT system"
                                                          : "the " + flips.baseline_name + " transcription";
  std::printf("\n  baseline: %s, cold (each right after the default plan):\n", what.c_str());
  nlohmann::json j;
  j["baseline"] = flips.baseline_name;
  j["transcription"] = flips.baseline_transcription;
  j["linear_solver"] = flips.baseline_linear_solver;
  for (const char* name : {planner::kGoTo, planner::kScoop, planner::kPickup, planner::kFlip, planner::kTurnBack}) {
    const auto it = flips.baseline_per_segment.find(name);
    if (it == flips.baseline_per_segment.end()) continue;
    PrintRow(std::string(flips.baseline_name) + " " + name, it->second);
    j["segments"][name] = SummaryJson(it->second);
    const auto own = flips.per_segment.find(name);
    if (own != flips.per_segment.end()) {
      const double base = Summarise(it->second.time_s).median, ours = Summarise(own->second.time_s).median;
      j["segments"][name]["default_over_baseline_median"] = base > 0 ? ours / base : 0.0;
    }
  }
  PrintRow(flips.baseline_name + " pickup-and-flip", flips.baseline_full);
  const double base = Summarise(flips.baseline_full.time_s).median, ours = Summarise(flips.full.time_s).median;
  std::printf("  median default %.3f s, %s %.3f s: the default takes %.2fx the baseline's time; %d of %d baseline "
              "plans at the default plan's cost (0.5 %%)\n",
              ours, flips.baseline_name.c_str(), base, base > 0 ? ours / base : 0.0, flips.baseline_same_cost,
              flips.baseline_full.runs);
  j["pickup_and_flip"] = SummaryJson(flips.baseline_full);
  j["default_over_baseline_median"] = base > 0 ? ours / base : 0.0;
  j["same_cost_as_default"] = flips.baseline_same_cost;
  return j;
}

// Warm from the library against cold, the same locations in the same run.
nlohmann::json PrintWarmTable(const FlipFigures& flips) {
  if (flips.warm_full.runs == 0) return nlohmann::json::object();
  std::printf("\n  warm from the plan library (each right after its cold plan):\n");
  nlohmann::json j;
  for (const char* name : {planner::kGoTo, planner::kScoop, planner::kPickup, planner::kFlip, planner::kTurnBack}) {
    const auto it = flips.warm_per_segment.find(name);
    if (it == flips.warm_per_segment.end()) continue;
    PrintRow(std::string("warm ") + name, it->second);
    j["segments"][name] = SummaryJson(it->second);
  }
  PrintRow("warm pickup-and-flip", flips.warm_full);
  for (const auto& [set, samples] : flips.warm_per_set) {
    PrintRow("  warm at " + set, samples);
    j["per_set"][set] = SummaryJson(samples);
  }
  const double cold = Summarise(flips.full.time_s).median, warm = Summarise(flips.warm_full.time_s).median;
  const Summary d = Summarise(flips.warm_distance_m);
  std::printf("  median cold %.3f s, warm %.3f s: warm takes %.2fx the cold time; nearest library plan median %.3f m "
              "(max %.3f m); %d of %d warm plans at the cold plan's cost (0.5 %%); %d seeded by a blend of four "
              "library plans, the others by the nearest\n",
              cold, warm, cold > 0 ? warm / cold : 0.0, d.median, d.max, flips.warm_same_cost, flips.warm_full.runs,
              flips.warm_blended);
  j["pickup_and_flip"] = SummaryJson(flips.warm_full);
  j["warm_over_cold_median"] = cold > 0 ? warm / cold : 0.0;
  j["nearest_library_plan_m"] = ToJson(d);
  j["same_cost_as_cold"] = flips.warm_same_cost;
  j["blended"] = flips.warm_blended;
  return j;
}

// How direct the motions are, per segment over the locations: medians, and
// the worst margin against issue 12's review limits (<= 0 meets them: wrist
// joints 4-6 travel at most 1.5x their net change + 0.5 rad, the blade's path
// at most 1.5x its straight line + 0.1 m).
nlohmann::json PrintMotionTable(const FlipFigures& flips) {
  std::printf("\n  %-10s %7s %17s %11s %17s %11s %8s %9s\n", "motion", "T med s", "wrist path/net", "wrist exc",
              "blade path/line", "blade exc", "min x m", "max h m");
  std::printf("  %-10s %7s %17s %11s %17s %11s %8s %9s\n", "", "", "med rad", "max rad", "med m", "max m", "min",
              "max");
  nlohmann::json j;
  for (const char* name : {planner::kGoTo, planner::kScoop, planner::kPickup, planner::kFlip, planner::kTurnBack}) {
    const auto it = flips.motion.find(name);
    if (it == flips.motion.end()) continue;
    const std::vector<MeasuredMotion>& runs = it->second;
    auto median = [&](const char* key) { return Summarise(Column(runs, key)).median; };
    auto max = [&](const char* key) { return Summarise(Column(runs, key)).max; };
    const std::vector<double> min_x_m = Column(runs, "blade_min_x_m");
    const double min_x = *std::min_element(min_x_m.begin(), min_x_m.end());
    std::printf("  %-10s %7.2f %8.2f / %6.2f %11.2f %8.3f / %6.3f %11.3f %8.3f %9.3f\n", name, median("duration_s"),
                median("wrist_path_rad"), median("wrist_net_rad"), max("wrist_excess_rad"), median("blade_path_m"),
                median("blade_straight_m"), max("blade_excess_m"), min_x, max("max_height_above_grill_m"));
    nlohmann::json& seg = j[name];
    for (const MotionFigure& f : MotionFigures()) seg[f.key] = ToJson(Summarise(Column(runs, f.key)));
    seg["blade_min_x_m"] = min_x;
  }
  const auto flip = flips.motion.find(planner::kFlip);
  if (flip != flips.motion.end()) {
    const Summary h = Summarise(Column(flip->second, "max_height_above_grill_m"));
    std::printf("  flip: the blade rises at most %.3f m above the grill (median of the plans' maxima %.3f m)\n", h.max,
                h.median);
  }
  if (!flips.motion_time_s.empty()) {
    const Summary t = Summarise(flips.motion_time_s);
    std::printf("  motion per pickup-and-flip: median %.2f s, max %.2f s\n", t.median, t.max);
    j["pickup_and_flip_motion_s"] = ToJson(t);
  }
  return j;
}

// The paper's budget: trajectories for 5 burgers on the grill in 90 s. The
// first five Table I locations were planned back to back; the five slowest
// plans of the whole run bound any five.
nlohmann::json FiveBurgers(const Samples& full) {
  if (full.time_s.size() < 5) return nlohmann::json::object();
  std::vector<double> slowest = full.time_s;
  std::sort(slowest.rbegin(), slowest.rend());
  double first = 0, worst = 0;
  for (int k = 0; k < 5; ++k) {
    first += full.time_s[k];
    worst += slowest[k];
  }
  std::printf("\n  five burgers (the paper: 90 s): %.2f s for the first five Table I locations, %.2f s for the "
              "five slowest plans\n",
              first, worst);
  return {{"first_five_s", first}, {"five_slowest_s", worst}, {"paper_budget_s", 90.0}};
}

// Ipopt's solve times against the wall time of whole plans (successful
// ones), cold and warm.
nlohmann::json PrintWallTimes(const FlipFigures& flips) {
  if (flips.wall_s.empty()) return nlohmann::json::object();
  const Summary cold = Summarise(flips.wall_s);
  std::printf("\n  wall time of a whole pickup-and-flip plan (the problems and their IK guesses, row screening, "
              "Ipopt's set-up and the solves):\n    cold median %.3f s (p95 %.3f, max %.3f), Ipopt's solves %.3f s",
              cold.median, cold.p95, cold.max, Summarise(flips.full.time_s).median);
  nlohmann::json j = {{"cold", ToJson(cold)}};
  if (!flips.warm_wall_s.empty()) {
    const Summary warm = Summarise(flips.warm_wall_s);
    std::printf("; warm median %.3f s (p95 %.3f, max %.3f), Ipopt's solves %.3f s", warm.median, warm.p95, warm.max,
                Summarise(flips.warm_full.time_s).median);
    j["warm"] = ToJson(warm);
  }
  std::printf("\n");
  return j;
}

}  // namespace

std::vector<std::pair<std::string, Eigen::Vector3d>> BenchFlipLocations(const planner::PlannerWorld& world, bool quick,
                                                                        int random, uint64_t seed) {
  const double h = world.grill_height_m;
  std::vector<std::pair<std::string, Eigen::Vector3d>> locations = FlipLocations(quick, h);
  for (auto& l : RandomLocations(world, random, seed, h)) locations.push_back(l);
  return locations;
}

int RunPlanningBench(const PlannerKitchen& w, const PlanningBenchOptions& args) {
  std::string error;
  const planner::PlannerOptions& options = args.planner;
  if (!options.IsValid(&error)) {
    std::fprintf(stderr, "spatula bench: %s\n", error.c_str());
    return 2;
  }
  const double h = w.world.grill_height_m;
  const std::vector<std::pair<std::string, Eigen::Vector3d>> locations =
      BenchFlipLocations(w.world, args.quick, args.random, args.seed);
  planner::PlanLibrary library;
  bool have_library = false;
  if (!args.no_library && std::filesystem::exists(args.library)) {
    // As plan, trial and run: a library that cannot be read is not used.
    if (!planner::ReadPlanLibrary(args.library, &library, &error)) {
      std::printf("plan library: not used, %s; cold plans only\n", error.c_str());
    } else {
      std::string why;
      have_library = planner::PlanLibraryIsCurrent(library, w.world, options, w.burger, &why);
      std::printf("plan library %s (%zu plans): %s%s\n", args.library.c_str(), library.plans.size(), why.c_str(),
                  have_library ? "; warm plans too" : "; cold plans only");
    }
  }
  // The baseline: the same plans cold in another transcription, or with
  // MUMPS for every KKT system ("mumps").
  planner::PlannerOptions baseline = options;
  const bool with_baseline = args.baseline != "none";
  bool run_baseline = false;
  if (args.baseline == "mumps") {
    baseline.solver.linear_solver = planner::LinearSolver::kMumps;
    run_baseline = options.solver.linear_solver != planner::LinearSolver::kMumps;
  } else if (with_baseline) {
    if (!planner::ParseTranscription(args.baseline, &baseline.transcription)) {
      std::fprintf(stderr, "spatula bench: --baseline %s: expected paper, condensed, auto, mumps or none\n",
                   args.baseline.c_str());
      return 2;
    }
    run_baseline = baseline.transcription != options.transcription;
  }
  const int blas_threads = planner::BlasThreads();
  if (blas_threads > 0) {
    std::printf("OpenBLAS threads: %d (OPENBLAS_NUM_THREADS to change)\n", blas_threads);
  } else {
    std::printf("BLAS: not OpenBLAS; its threads are its own\n");
  }
  const FlipFigures flips =
      BenchFlips(w, options, locations, have_library ? &library : nullptr, run_baseline ? &baseline : nullptr,
                 args.baseline);
  const Samples translate = BenchTranslates(w, options, args.quick, h);
  const nlohmann::json segments_json = PrintTable(flips, translate);
  const nlohmann::json motion_json = PrintMotionTable(flips);
  const nlohmann::json five = FiveBurgers(flips.full);
  const nlohmann::json baseline_json = PrintBaselineTable(flips);
  const nlohmann::json warm_json = PrintWarmTable(flips);
  const nlohmann::json wall_json = PrintWallTimes(flips);

  nlohmann::json ipopt_json = nlohmann::json::object();
  for (const auto& [name, value] : options.solver.ipopt) ipopt_json[name] = value;
  const nlohmann::json doc = {
      {"planner", "collocation"},
      {"model", args.model},
      {"blas_threads", blas_threads},
      {"options",
       {{"num_nodes", options.num_nodes},
        {"mu", options.mu},
        {"cost", planner::CostModelName(options.cost)},
        {"transcription", planner::TranscriptionName(options.transcription)},
        {"screen_rows", options.screen_rows},
        {"linear_solver", planner::LinearSolverName(options.solver.linear_solver)},
        {"velocity_weight", options.velocity_weight},
        {"time_weight", options.time_weight},
        {"flip_max_height_m", options.flip_max_height_m},
        {"ipopt", ipopt_json}}},
      {"segments", segments_json},
      {"motion", motion_json},
      {"translate", SummaryJson(translate)},
      {"pickup_and_flip", SummaryJson(flips.full)},
      {"pickup_and_flip_wall_time_s", wall_json},
      {"five_burgers", five},
      {"warm_from_library", warm_json},
      {"baseline", baseline_json},
      {"runs", flips.runs}};
  if (!WriteFileAtomically(args.out, doc.dump(1) + "\n", &error)) {
    std::fprintf(stderr, "spatula bench: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s\n", args.out.c_str());
  return 0;
}


}  // namespace spatula::bench
