// The reports of a run: report.json, report.csv, report.md (Table I layout).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include <fmt/printf.h>

#include "common/stats.h"
#include "scenarios/runner.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"

namespace spatula::scenarios {
namespace {

nlohmann::json ToJson(const Summary& s) {
  return {{"median", s.median}, {"p95", s.p95}, {"max", s.max}, {"count", s.count}};
}

bool Passed(const nlohmann::json& rec, const char* judge) {
  return rec.contains(judge) && rec[judge].is_object() && rec[judge].value("success", false);
}

std::string Ratio(const nlohmann::json& j, const char* key, const char* of = "trials") {
  return std::to_string(j.value(key, 0)) + "/" + std::to_string(j.value(of, 0));
}

// `v` in the printf-style format `f`, by fmt.
std::string Num(double v, const char* f = "%+.2f") { return fmt::sprintf(f, v); }

}  // namespace

nlohmann::json BuildReport(const Scenario& s, const std::vector<nlohmann::json>& trials_in) {
  std::vector<nlohmann::json> trials = trials_in;
  std::sort(trials.begin(), trials.end(),
            [](const nlohmann::json& a, const nlohmann::json& b) { return a["trial"].get<int>() < b["trial"].get<int>(); });
  nlohmann::json report;
  report["scenario"] = s.name;
  report["file"] = s.file;
  report["description"] = s.description;
  report["behavior"] = BehaviorName(s.behavior);
  report["seed"] = s.seed;
  report["trials_per_location"] = s.trials;
  report["vision"] = s.vision;
  nlohmann::json planner = nlohmann::json::object();
  for (const PlannerSetting& k : PlannerSettings()) {
    if (s.planner.*k.spec) planner[k.key] = *(s.planner.*k.spec);
  }
  report["planner"] = planner;
  report["trials_expected"] = DrawTrials(s).size();
  report["trials_finished"] = trials.size();
  // Planning times, per segment and per trial.
  std::map<std::string, std::vector<double>> per_segment;
  std::vector<std::string> segment_order;  // as the behaviour runs them
  std::vector<double> per_trial, wall;
  std::map<std::string, int> failures_by_stage;
  for (const nlohmann::json& t : trials) {
    double sum = 0;
    if (t.contains("planning")) {
      for (const nlohmann::json& p : t["planning"]) {
        const std::string name = p.value("name", "?");
        if (!per_segment.count(name)) segment_order.push_back(name);
        per_segment[name].push_back(p.value("solve_time_s", 0.0));
        sum += p.value("solve_time_s", 0.0);
      }
      per_trial.push_back(sum);
    }
    if (t.contains("wall_time_s")) wall.push_back(t["wall_time_s"].get<double>());
    if (t.contains("failed_stage") && !t["failed_stage"].is_null()) ++failures_by_stage[t["failed_stage"].get<std::string>()];
  }
  nlohmann::json planning;
  for (const auto& [name, v] : per_segment) planning["segments"][name] = ToJson(Summarise(v));
  planning["per_trial"] = ToJson(Summarise(per_trial));
  planning["segment_order"] = segment_order;
  report["planning_time_s"] = planning;
  report["trial_wall_time_s"] = ToJson(Summarise(wall));
  report["failures_by_stage"] = failures_by_stage;

  if (s.behavior == Behavior::kFlip) {
    nlohmann::json totals = {{"trials", 0}, {"scoop", 0}, {"pickup", 0}, {"flip", 0}, {"flip_paper", 0},
                             {"plan_failed", 0}};
    report["locations"] = nlohmann::json::array();
    for (size_t l = 0; l < s.locations.size(); ++l) {
      const Eigen::Vector3d& p = s.locations[l];
      nlohmann::json row = {{"location", {p.x(), p.y(), p.z()}}, {"trials", 0}, {"scoop", 0}, {"pickup", 0},
                            {"flip", 0}, {"flip_paper", 0}, {"plan_failed", 0}};
      std::map<std::string, int> reasons;
      std::vector<double> dx, dy;
      for (const nlohmann::json& t : trials) {
        if (t.value("location_index", -1) != static_cast<int>(l)) continue;
        row["trials"] = row["trials"].get<int>() + 1;
        for (const char* judge : {"scoop", "pickup", "flip"}) {
          if (Passed(t, judge)) row[judge] = row[judge].get<int>() + 1;
        }
        if (Passed(t, "flip_paper")) row["flip_paper"] = row["flip_paper"].get<int>() + 1;
        if (t.value("status", "") != "ok") row["plan_failed"] = row["plan_failed"].get<int>() + 1;
        if (t.contains("failed_stage") && !t["failed_stage"].is_null()) ++reasons[t["failed_stage"].get<std::string>()];
        if (t.contains("flip")) {
          dx.push_back(t["flip"].value("offset_x_m", 0.0));
          dy.push_back(t["flip"].value("offset_y_m", 0.0));
        }
      }
      row["failures"] = reasons;
      if (!dx.empty()) {
        row["landing_offset_median_m"] = {Summarise(dx).median, Summarise(dy).median};
      }
      for (const char* k : {"trials", "scoop", "pickup", "flip", "flip_paper", "plan_failed"}) {
        totals[k] = totals[k].get<int>() + row[k].get<int>();
      }
      report["locations"].push_back(row);
    }
    report["totals"] = totals;
  } else {
    const size_t legs = s.waypoints.size() - 1;
    nlohmann::json totals = {{"trials", trials.size()}, {"legs", 0}, {"legs_passed", 0}, {"runs_passed", 0},
                             {"plan_failed", 0}};
    report["legs"] = nlohmann::json::array();
    for (size_t k = 0; k < legs; ++k) {
      std::vector<double> slip, target, blade;
      int passed = 0, judged = 0;
      for (const nlohmann::json& t : trials) {
        if (!t.contains("legs") || t["legs"].size() <= k) continue;
        const nlohmann::json& leg = t["legs"][k];
        ++judged;
        passed += leg.value("success", false) ? 1 : 0;
        slip.push_back(leg.value("slip_m", 0.0));
        target.push_back(leg.value("target_error_m", 0.0));
        if (leg.contains("max_blade_error_m")) blade.push_back(leg["max_blade_error_m"].get<double>());
      }
      const Eigen::Vector3d& a = s.waypoints[k];
      const Eigen::Vector3d& b = s.waypoints[k + 1];
      report["legs"].push_back({{"leg", k + 1},
                                {"from", {a.x(), a.y(), a.z()}},
                                {"to", {b.x(), b.y(), b.z()}},
                                {"trials", trials.size()},
                                {"judged", judged},
                                {"success", passed},
                                {"slip_m", ToJson(Summarise(slip))},
                                {"target_error_m", ToJson(Summarise(target))},
                                {"tracking_error_m", ToJson(Summarise(blade))}});
      totals["legs"] = totals["legs"].get<int>() + static_cast<int>(trials.size());
      totals["legs_passed"] = totals["legs_passed"].get<int>() + passed;
    }
    for (const nlohmann::json& t : trials) {
      if (t.value("status", "") != "ok") totals["plan_failed"] = totals["plan_failed"].get<int>() + 1;
      if (t.value("status", "") == "ok" && t["failed_stage"].is_null()) {
        totals["runs_passed"] = totals["runs_passed"].get<int>() + 1;
      }
    }
    report["totals"] = totals;
  }
  // The grill's top face, for the map.
  std::string error;
  if (sim::ModelPtr m = sim::LoadModelFromFile(s.model, &error)) {
    const int g = mj_name2id(m.get(), mjOBJ_GEOM, sim::kGrillGeomName);
    if (g >= 0) {
      const mjtNum* pos = m->geom_pos + 3 * g;
      const mjtNum* size = m->geom_size + 3 * g;
      report["grill"] = {{"x_m", {pos[0] - size[0], pos[0] + size[0]}}, {"y_m", {pos[1] - size[1], pos[1] + size[1]}},
                         {"top_z_m", pos[2] + size[2]}};
    }
  }
  return report;
}

std::string ReportMarkdown(const nlohmann::json& r) {
  std::ostringstream md;
  md << "# " << r.value("scenario", "?") << "\n\n";
  if (!r.value("description", std::string()).empty()) md << r["description"].get<std::string>() << "\n\n";
  md << "Scenario `" << r.value("file", "") << "`, seed " << r.value("seed", 0) << ", "
     << r.value("trials_finished", 0) << " of " << r.value("trials_expected", 0) << " trials finished"
     << (r.value("vision", true) ? ", planned from the overhead camera's detection" : ", planned from the true pose")
     << ".\n\n";
  if (r.contains("planner") && !r["planner"].empty()) {
    md << "Planner settings changed from the defaults:";
    const char* sep = " ";
    for (const auto& [key, value] : r["planner"].items()) {
      md << sep << "`" << key << "` = " << value.dump();
      sep = ", ";
    }
    md << ".\n\n";
  }
  if (r.value("behavior", "") == "flip") {
    md << "| Location p_b = (x, y, z) (m) | scoop | pickup | flip | flip, paper (>= 60 % contact) | failed stage |\n"
       << "|---|---|---|---|---|---|\n";
    for (const nlohmann::json& row : r["locations"]) {
      const auto& p = row["location"];
      std::string failed;
      for (const auto& [stage, n] : row["failures"].items()) {
        failed += (failed.empty() ? "" : ", ") + stage + " " + std::to_string(n.get<int>());
      }
      md << "| (" << Num(p[0]) << ", " << Num(p[1]) << ", " << Num(p[2], "%.3f") << ") | " << Ratio(row, "scoop")
         << " | " << Ratio(row, "pickup") << " | " << Ratio(row, "flip") << " | " << Ratio(row, "flip_paper") << " | "
         << (failed.empty() ? "-" : failed) << " |\n";
    }
    const nlohmann::json& t = r["totals"];
    md << "| **total** | **" << Ratio(t, "scoop") << "** | **" << Ratio(t, "pickup") << "** | **" << Ratio(t, "flip")
       << "** | **" << Ratio(t, "flip_paper") << "** | |\n\n";
    md << "Success as in Section V: scoop, at least half of the burger over the blade; pickup, the burger off the "
          "grill and on the blade; flip, upside down within the landing margin in x and y. The paper's flip also "
          "needs blade contact for at least 60 % of the flip.\n\n";
  } else {
    md << "| leg | from (m) | to (m) | success | slip median / max (mm) | target error median / max (mm) | "
          "tracking error max (mm) |\n|---|---|---|---|---|---|---|\n";
    for (const nlohmann::json& leg : r["legs"]) {
      auto pt = [](const nlohmann::json& p) {
        return "(" + Num(p[0]) + ", " + Num(p[1]) + ", " + Num(p[2]) + ")";
      };
      md << "| " << leg["leg"].get<int>() << " | " << pt(leg["from"]) << " | " << pt(leg["to"]) << " | "
         << Ratio(leg, "success") << " | " << Num(1e3 * leg["slip_m"]["median"].get<double>(), "%.1f") << " / "
         << Num(1e3 * leg["slip_m"]["max"].get<double>(), "%.1f") << " | "
         << Num(1e3 * leg["target_error_m"]["median"].get<double>(), "%.1f") << " / "
         << Num(1e3 * leg["target_error_m"]["max"].get<double>(), "%.1f") << " | "
         << Num(1e3 * leg["tracking_error_m"]["max"].get<double>(), "%.2f") << " |\n";
    }
    const nlohmann::json& t = r["totals"];
    md << "| **total** | | | **" << Ratio(t, "legs_passed", "legs") << "** | | | |\n\n";
    md << "A leg succeeds when the burger slips at most 10 mm on the blade and arrives within 20 mm of the key "
          "point. Runs with every leg passed: "
       << Ratio(t, "runs_passed") << ".\n\n";
  }
  md << "Planning time per trial (s): median " << Num(r["planning_time_s"]["per_trial"]["median"].get<double>(), "%.2f")
     << ", p95 " << Num(r["planning_time_s"]["per_trial"]["p95"].get<double>(), "%.2f") << ", max "
     << Num(r["planning_time_s"]["per_trial"]["max"].get<double>(), "%.2f") << ".\n\n";
  if (r["planning_time_s"].contains("segments")) {
    md << "| segment | median (s) | p95 (s) | max (s) |\n|---|---|---|---|\n";
    for (const auto& name_json : r["planning_time_s"]["segment_order"]) {
      const std::string name = name_json.get<std::string>();
      const nlohmann::json& st = r["planning_time_s"]["segments"][name];
      md << "| " << name << " | " << Num(st["median"].get<double>(), "%.3f") << " | "
         << Num(st["p95"].get<double>(), "%.3f") << " | " << Num(st["max"].get<double>(), "%.3f") << " |\n";
    }
    md << "\n";
  }
  if (r.contains("wall_time_s")) {
    md << "Run wall time " << Num(r["wall_time_s"].get<double>(), "%.1f") << " s with " << r.value("jobs", 1)
       << " jobs.\n";
  }
  return md.str();
}

std::string ReportCsv(const nlohmann::json& r) {
  std::ostringstream csv;
  if (r.value("behavior", "") == "flip") {
    csv << "location_index,x_m,y_m,z_m,trials,scoop,pickup,flip,flip_paper,plan_failed\n";
    int i = 0;
    for (const nlohmann::json& row : r["locations"]) {
      const auto& p = row["location"];
      csv << i++ << "," << p[0].get<double>() << "," << p[1].get<double>() << "," << p[2].get<double>() << ","
          << row["trials"] << "," << row["scoop"] << "," << row["pickup"] << "," << row["flip"] << ","
          << row["flip_paper"] << "," << row["plan_failed"] << "\n";
    }
  } else {
    csv << "leg,from_x_m,from_y_m,from_z_m,to_x_m,to_y_m,to_z_m,trials,success,slip_max_m,target_error_max_m,"
           "tracking_error_max_m\n";
    for (const nlohmann::json& leg : r["legs"]) {
      const auto& a = leg["from"];
      const auto& b = leg["to"];
      csv << leg["leg"] << "," << a[0] << "," << a[1] << "," << a[2] << "," << b[0] << "," << b[1] << "," << b[2]
          << "," << leg["trials"] << "," << leg["success"] << "," << leg["slip_m"]["max"] << ","
          << leg["target_error_m"]["max"] << "," << leg["tracking_error_m"]["max"] << "\n";
    }
  }
  return csv.str();
}

}  // namespace spatula::scenarios
