// The reports of a run: report.json, report.csv, report.md (Table I layout).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include <fmt/printf.h>

#include "common/csv.h"
#include "common/markdown_table.h"
#include "common/proportion.h"
#include "common/stats.h"
#include "scenarios/expectations.h"
#include "scenarios/interval_json.h"
#include "scenarios/kitchen_map.h"
#include "scenarios/runner.h"
#include "sim/judges.h"

namespace spatula::scenarios {
namespace {

nlohmann::json ToJson(const Summary& s) {
  return {{"median", s.median}, {"p95", s.p95}, {"max", s.max}, {"count", s.count}};
}

const char* const kStages[] = {"scoop", "pickup", "flip", "flip_paper"};

bool Passed(const nlohmann::json& rec, const char* judge) {
  return rec.contains(judge) && rec[judge].is_object() && rec[judge].value("success", false);
}

}  // namespace

std::map<std::string, bool> FlipChain(const nlohmann::json& rec) {
  // Computed from each judge's own verdict, so that any record counts the
  // same way.
  std::map<std::string, bool> c;
  c["scoop"] = Passed(rec, "scoop");
  c["pickup"] = c["scoop"] && Passed(rec, "pickup");
  c["flip"] = c["pickup"] && Passed(rec, "flip");
  c["flip_paper"] = c["pickup"] && Passed(rec, "flip_paper");
  return c;
}

namespace {

// "4/5 (37.6-96.4 %)": the count with its 95 % Wilson score interval.
std::string Ratio(const nlohmann::json& j, const char* key, const char* of = "trials") {
  return RateWithInterval(j.value(key, 0), j.value(of, 0));
}

// Each stage's chained count of `row`'s trials as IntervalJson.
nlohmann::json StageIntervals(const nlohmann::json& row) {
  nlohmann::json out;
  for (const char* stage : kStages) out[stage] = IntervalJson(row[stage].get<int>(), row["trials"].get<int>());
  return out;
}

// The interval of `stage` in `row` as two CSV cells, lo then hi.
std::vector<std::string> CsvInterval(const nlohmann::json& row, const char* stage) {
  if (!row.contains("intervals") || !row["intervals"].contains(stage)) return {"", ""};
  const nlohmann::json& i = row["intervals"][stage];
  return {i["lo"].dump(), i["hi"].dump()};
}

// `v` in the printf-style format `f`, by fmt.
std::string Num(double v, const char* f = "%+.2f") { return fmt::sprintf(f, v); }

void Increment(nlohmann::json* counts, const char* key) { (*counts)[key] = (*counts)[key].get<int>() + 1; }

// What the run was and how its trials were judged.
nlohmann::json ReportHeader(const Scenario& s, size_t finished) {
  nlohmann::json report;
  report["scenario"] = s.name;
  report["file"] = s.file;
  report["description"] = s.description;
  report["behavior"] = BehaviorName(s.behavior);
  report["seed"] = s.seed;
  report["trials_per_location"] = s.trials;
  report["vision"] = s.vision;
  report["planner"] = PlannerSpecJson(s.planner, /*with_unset=*/false);
  // The planner by name (planner.kind, else the default), always.
  report["planner_kind"] = ScenarioPlannerKind(s.planner);
  report["realism"] = RealismProfileJson(s.realism);
  // What the robot is told: the scenario's belief with its defaults named.
  {
    const trials::Belief b = TrialBelief(s, 0);
    // The file's value, else the default TrialBelief filled in (grill height:
    // per location), else the model's.
    auto told = [](double set, double by_default, const char* source) -> nlohmann::json {
      if (!std::isnan(set)) return {{"value", set}, {"source", "belief"}};
      return {{"value", std::isnan(by_default) ? nlohmann::json() : nlohmann::json(by_default)}, {"source", source}};
    };
    const trials::Belief& f = s.belief;
    report["belief"] = {
        {"blade_friction", told(f.blade_friction, b.blade_friction,
                                s.perturb.blade_friction ? "the low end of perturb.blade_friction" : "the model's")},
        {"grill_friction", told(f.grill_friction, NAN, "the model's")},
        {"burger_mass_kg", told(f.burger_mass_kg, NAN, "the model's")},
        {"burger_diameter_m", told(f.burger_diameter_m, NAN, "the model's")},
        {"burger_thickness_m", told(f.burger_thickness_m, NAN, "the model's")},
        {"grill_height_m", told(f.grill_height_m, NAN, "each location's z")},
        {"control_delay_steps",
         told(f.control_delay_steps < 0 ? NAN : f.control_delay_steps, b.control_delay_steps,
              "the middle of realism.control_delay_steps, rounded down")}};
  }
  report["trials_expected"] = DrawTrials(s).size();
  report["trials_finished"] = finished;
  if (s.behavior == Behavior::kFlip) {
    const sim::ScoopCriteria scoop;
    const sim::PickupCriteria pickup;
    sim::FlipCriteria flip;
    flip.landing_margin_m = s.landing_margin_m;
    report["criteria"] = {
        {"scoop", {{"min_overlap_fraction", scoop.min_overlap_fraction},
                   {"max_gap_above_blade_m", scoop.max_gap_above_blade_m}}},
        {"pickup", {{"max_tilt_deg", pickup.max_tilt_deg}}},
        {"flip", {{"max_top_face_z", flip.max_top_face_z}, {"landing_margin_m", flip.landing_margin_m},
                  {"max_height_above_rest_m", flip.max_height_above_rest_m}, {"max_speed_m_s", flip.max_speed_m_s},
                  {"still_there_after_s", flip.still_there_after_s}, {"max_drift_m", flip.max_drift_m},
                  {"min_contact_fraction", flip.min_contact_fraction}}}};
  } else if (s.behavior == Behavior::kTranslate) {
    const sim::TranslateVerdict leg;  // its thresholds are the judge's
    report["criteria"] = {
        {"translate", {{"max_slip_m", leg.max_slip_m}, {"max_target_error_m", leg.max_target_error_m}}}};
  }
  return report;
}

// Planning times per segment and per trial, and the trials' wall times.
void AddTimes(const std::vector<nlohmann::json>& trials, nlohmann::json* report) {
  std::map<std::string, std::vector<double>> per_segment;
  std::vector<std::string> segment_order;  // as the behaviour runs them
  std::vector<double> per_trial, wall, cpu;
  for (const nlohmann::json& t : trials) {
    if (t.contains("planning")) {
      double sum = 0;
      for (const nlohmann::json& p : t["planning"]) {
        const std::string name = p.value("name", "?");
        if (!per_segment.count(name)) segment_order.push_back(name);
        per_segment[name].push_back(p.value("solve_time_s", 0.0));
        sum += p.value("solve_time_s", 0.0);
      }
      per_trial.push_back(sum);
    }
    if (t.contains("wall_time_s")) wall.push_back(t["wall_time_s"].get<double>());
    if (t.contains("cpu_time_s")) cpu.push_back(t["cpu_time_s"].get<double>());
  }
  nlohmann::json planning;
  for (const auto& [name, v] : per_segment) planning["segments"][name] = ToJson(Summarise(v));
  planning["per_trial"] = ToJson(Summarise(per_trial));
  planning["segment_order"] = segment_order;
  (*report)["planning_time_s"] = planning;
  (*report)["trial_wall_time_s"] = ToJson(Summarise(wall));
  if (!cpu.empty()) (*report)["trial_cpu_time_s"] = ToJson(Summarise(cpu));
}

std::map<std::string, int> FailuresByStage(const std::vector<nlohmann::json>& trials, int location = -1) {
  std::map<std::string, int> out;
  for (const nlohmann::json& t : trials) {
    if (location >= 0 && t.value("location_index", -1) != location) continue;
    if (t.contains("failed_stage") && !t["failed_stage"].is_null()) ++out[t["failed_stage"].get<std::string>()];
  }
  return out;
}

// One Table I row: the location's trials counted as a chain, each judge's
// own count beside (`alone`), the failed stages and the landing offsets.
nlohmann::json FlipRow(const Eigen::Vector3d& p, int location, const std::vector<nlohmann::json>& trials) {
  nlohmann::json row = {{"location", {p.x(), p.y(), p.z()}}, {"trials", 0}, {"scoop", 0}, {"pickup", 0},
                        {"flip", 0}, {"flip_paper", 0}, {"plan_failed", 0}};
  nlohmann::json alone = {{"scoop", 0}, {"pickup", 0}, {"flip", 0}, {"flip_paper", 0}};
  std::vector<double> dx, dy;
  for (const nlohmann::json& t : trials) {
    if (t.value("location_index", -1) != location) continue;
    Increment(&row, "trials");
    const std::map<std::string, bool> chain = FlipChain(t);
    for (const char* stage : kStages) {
      if (chain.at(stage)) Increment(&row, stage);
      if (Passed(t, stage)) Increment(&alone, stage);
    }
    if (t.value("status", "") != "ok") Increment(&row, "plan_failed");
    if (t.contains("flip")) {
      dx.push_back(t["flip"].value("offset_x_m", 0.0));
      dy.push_back(t["flip"].value("offset_y_m", 0.0));
    }
  }
  row["alone"] = alone;
  row["intervals"] = StageIntervals(row);
  row["failures"] = FailuresByStage(trials, location);
  if (!dx.empty()) row["landing_offset_median_m"] = {Summarise(dx).median, Summarise(dy).median};
  return row;
}

void AddFlipTable(const Scenario& s, const std::vector<nlohmann::json>& trials, nlohmann::json* report) {
  nlohmann::json totals = {{"trials", 0}, {"scoop", 0}, {"pickup", 0}, {"flip", 0}, {"flip_paper", 0},
                           {"plan_failed", 0}};
  nlohmann::json alone = {{"scoop", 0}, {"pickup", 0}, {"flip", 0}, {"flip_paper", 0}};
  (*report)["locations"] = nlohmann::json::array();
  for (size_t l = 0; l < s.locations.size(); ++l) {
    const nlohmann::json row = FlipRow(s.locations[l], static_cast<int>(l), trials);
    for (const char* k : {"trials", "scoop", "pickup", "flip", "flip_paper", "plan_failed"}) {
      totals[k] = totals[k].get<int>() + row[k].get<int>();
    }
    for (const char* k : kStages) alone[k] = alone[k].get<int>() + row["alone"][k].get<int>();
    (*report)["locations"].push_back(row);
  }
  totals["alone"] = alone;
  totals["intervals"] = StageIntervals(totals);
  (*report)["totals"] = totals;
}

void AddTranslateTable(const Scenario& s, const std::vector<nlohmann::json>& trials, nlohmann::json* report) {
  const size_t legs = s.waypoints.size() - 1;
  nlohmann::json totals = {{"trials", trials.size()}, {"legs", 0}, {"legs_passed", 0}, {"runs_passed", 0},
                           {"plan_failed", 0}};
  (*report)["legs"] = nlohmann::json::array();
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
    (*report)["legs"].push_back({{"leg", k + 1},
                                 {"from", {a.x(), a.y(), a.z()}},
                                 {"to", {b.x(), b.y(), b.z()}},
                                 {"trials", trials.size()},
                                 {"judged", judged},
                                 {"success", passed},
                                 {"interval", IntervalJson(passed, static_cast<int>(trials.size()))},
                                 {"slip_m", ToJson(Summarise(slip))},
                                 {"target_error_m", ToJson(Summarise(target))},
                                 {"tracking_error_m", ToJson(Summarise(blade))}});
    totals["legs"] = totals["legs"].get<int>() + static_cast<int>(trials.size());
    totals["legs_passed"] = totals["legs_passed"].get<int>() + passed;
  }
  for (const nlohmann::json& t : trials) {
    if (t.value("status", "") != "ok") Increment(&totals, "plan_failed");
    if (t.value("status", "") == "ok" && t["failed_stage"].is_null()) Increment(&totals, "runs_passed");
  }
  totals["intervals"] = {{"legs_passed", IntervalJson(totals["legs_passed"].get<int>(), totals["legs"].get<int>())},
                         {"runs_passed", IntervalJson(totals["runs_passed"].get<int>(), totals["trials"].get<int>())}};
  (*report)["totals"] = totals;
}

// A judge's threshold as the report records it (the run's), else the judge's own.
double Criterion(const nlohmann::json& r, const char* judge, const char* key, double judge_default) {
  if (!r.contains("criteria") || !r["criteria"].contains(judge)) return judge_default;
  return r["criteria"][judge].value(key, judge_default);
}

// The judges' rules, with the thresholds the run was judged by.
std::string SuccessRules(const nlohmann::json& r) {
  if (!r.contains("criteria")) return "Success as in Section V.";
  const nlohmann::json& c = r["criteria"];
  auto num = [](const nlohmann::json& j, const char* key, double scale, const char* f) {
    return Num(scale * j.value(key, 0.0), f);
  };
  const nlohmann::json &scoop = c["scoop"], &pickup = c["pickup"], &flip = c["flip"];
  return "Success as in Section V, judged as a person watching would: scoop, at least " +
         num(scoop, "min_overlap_fraction", 100, "%.0f") +
         " % of the burger over the blade and resting on it (touching it, its bottom within " +
         num(scoop, "max_gap_above_blade_m", 1e3, "%.0f") + " mm of the blade's top face); pickup, the burger on "
         "the blade, off the grill and seated (tilted less than " + num(pickup, "max_tilt_deg", 1, "%.0f") +
         " degrees from the blade normal); flip, upside down (top face z below " +
         num(flip, "max_top_face_z", 1, "%.1f") + ") and at rest on the grill (touching it, centre within " +
         num(flip, "max_height_above_rest_m", 1e3, "%.0f") + " mm of its resting height, slower than " +
         num(flip, "max_speed_m_s", 1e2, "%.0f") + " cm/s) within " + num(flip, "landing_margin_m", 1e3, "%.0f") +
         " mm of the target in x and y, and still there " + num(flip, "still_there_after_s", 1, "%.0f") +
         " s later (moved at most " + num(flip, "max_drift_m", 1e3, "%.0f") +
         " mm). The paper's flip also needs blade contact for at least " +
         num(flip, "min_contact_fraction", 100, "%.0f") +
         " % of the flip. A contact of an arm link or the spatula's handle with the grill, a wall, the tray, the "
         "counter or the burger fails the stage it happens in (the flip's lasts to the end of the run) and the "
         "trial (failed stage `collision`).";
}

}  // namespace

nlohmann::json BuildReport(const Scenario& s, const std::vector<nlohmann::json>& trials_in) {
  std::vector<nlohmann::json> trials = trials_in;
  std::sort(trials.begin(), trials.end(),
            [](const nlohmann::json& a, const nlohmann::json& b) { return a["trial"].get<int>() < b["trial"].get<int>(); });
  nlohmann::json report = ReportHeader(s, trials.size());
  AddTimes(trials, &report);
  report["failures_by_stage"] = FailuresByStage(trials);
  if (s.behavior == Behavior::kFlip) {
    AddFlipTable(s, trials, &report);
  } else {
    AddTranslateTable(s, trials, &report);
  }
  // `grill` (the grill's top face) is kept beside `kitchen` for the readers
  // of earlier reports; both come from the one kitchen layout.
  const nlohmann::json kitchen = KitchenMapJson(s.model);
  if (!kitchen.is_null()) {
    report["grill"] = kitchen["grill"];
    report["kitchen"] = kitchen;
  }
  report["expectations"] = ExpectationsJson(JudgeExpectations(s, report));
  return report;
}

namespace {

// Table I: a row per location, stages counted as a chain, and the totals.
ReportTable FlipTable(const nlohmann::json& r) {
  const double min_contact = Criterion(r, "flip", "min_contact_fraction", sim::FlipCriteria{}.min_contact_fraction);
  ReportTable table;
  table.header = {"Location p_b = (x, y, z) (m)", "scoop", "pickup", "flip",
                  "flip, paper (>= " + Num(100 * min_contact, "%.0f") + " % contact)", "failed stage"};
  for (const nlohmann::json& row : r["locations"]) {
    const auto& p = row["location"];
    std::string failed;
    for (const auto& [stage, n] : row["failures"].items()) {
      failed += (failed.empty() ? "" : ", ") + stage + " " + std::to_string(n.get<int>());
    }
    table.rows.push_back({"(" + Num(p[0]) + ", " + Num(p[1]) + ", " + Num(p[2], "%.3f") + ")", Ratio(row, "scoop"),
                          Ratio(row, "pickup"), Ratio(row, "flip"), Ratio(row, "flip_paper"),
                          failed.empty() ? "-" : failed});
  }
  const nlohmann::json& t = r["totals"];
  table.rows.push_back({"total", Ratio(t, "scoop"), Ratio(t, "pickup"), Ratio(t, "flip"), Ratio(t, "flip_paper"), ""});
  return table;
}

// A translate run's legs: success, slip, target and tracking errors, and the totals.
ReportTable LegsTable(const nlohmann::json& r) {
  ReportTable table;
  table.header = {"leg", "from (m)", "to (m)", "success", "slip median / max (mm)",
                  "target error median / max (mm)", "tracking error max (mm)"};
  auto pt = [](const nlohmann::json& p) { return "(" + Num(p[0]) + ", " + Num(p[1]) + ", " + Num(p[2]) + ")"; };
  auto mm = [](const nlohmann::json& v, const char* f) { return Num(1e3 * v.get<double>(), f); };
  for (const nlohmann::json& leg : r["legs"]) {
    table.rows.push_back({std::to_string(leg["leg"].get<int>()), pt(leg["from"]), pt(leg["to"]),
                          Ratio(leg, "success"),
                          mm(leg["slip_m"]["median"], "%.1f") + " / " + mm(leg["slip_m"]["max"], "%.1f"),
                          mm(leg["target_error_m"]["median"], "%.1f") + " / " + mm(leg["target_error_m"]["max"], "%.1f"),
                          mm(leg["tracking_error_m"]["max"], "%.2f")});
  }
  table.rows.push_back({"total", "", "", Ratio(r["totals"], "legs_passed", "legs"), "", "", ""});
  return table;
}

// A ReportTable in Markdown, its totals row in bold.
std::string MarkdownOf(const ReportTable& t) {
  MarkdownTable table(t.header);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    std::vector<std::string> cells = t.rows[i];
    if (i + 1 == t.rows.size()) {
      for (std::string& c : cells) c = c.empty() ? c : "**" + c + "**";
    }
    table.Row(cells);
  }
  return table.text();
}

// Planning time per segment, in the order the behaviour runs them.
std::string SegmentTimesTable(const nlohmann::json& r) {
  MarkdownTable table({"segment", "median (s)", "p95 (s)", "max (s)"});
  for (const auto& name_json : r["planning_time_s"]["segment_order"]) {
    const std::string name = name_json.get<std::string>();
    const nlohmann::json& st = r["planning_time_s"]["segments"][name];
    table.Row({name, Num(st["median"].get<double>(), "%.3f"), Num(st["p95"].get<double>(), "%.3f"),
               Num(st["max"].get<double>(), "%.3f")});
  }
  return table.text();
}

}  // namespace

// The realism profile and the belief, as stated under the table.
static std::string WorldAndBelief(const nlohmann::json& r) {
  std::ostringstream md;
  if (r.contains("realism")) {
    const nlohmann::json& p = r["realism"];
    md << "Realism profile `" << p.value("profile", "?") << "`";
    if (p.value("profile", "") != "ideal") {
      md << " (per trial: camera calibration off by " << 1e3 * p.value("camera_position_sigma_m", 0.0) << " mm and "
         << p.value("camera_rotation_sigma_rad", 0.0) * 180 / M_PI << " deg one sigma, pixel noise "
         << p.value("pixel_noise_grey", 0.0) << " grey levels, exposure +-" << 100 * p.value("exposure_variation", 0.0)
         << " %; encoder noise " << p.value("encoder_noise_rad", 0.0) << " rad, servo delay "
         << p["control_delay_steps"][0].dump() << "-" << p["control_delay_steps"][1].dump()
         << " ms; link masses +-" << 100 * p.value("link_mass_variation", 0.0) << " %, centres of mass +-"
         << 1e3 * p.value("link_com_offset_m", 0.0) << " mm, joint friction; patty thickness "
         << 1e3 * p["burger_thickness_m"][0].get<double>() << "-" << 1e3 * p["burger_thickness_m"][1].get<double>()
         << " mm; each trial's draw is under `realism` in `trials.jsonl`)";
    } else {
      md << " (exact sensing without delay, the arm, camera and patty as the MJCF draws them)";
    }
    md << ". ";
  }
  if (r.contains("belief")) {
    md << "The robot is told:";
    const char* sep = " ";
    for (const auto& [key, v] : r["belief"].items()) {
      md << sep << key << " " << (v["value"].is_null() ? std::string() : v["value"].dump() + " ")
         << "(" << v.value("source", "") << ")";
      sep = "; ";
    }
    md << "; the simulated world is each trial's draw, which the planner, the landing aim, the controller and the "
          "detector never see.";
  }
  return md.str();
}

// Says what the brackets after every count are.
constexpr const char* kIntervalSentence =
    "Each rate is a count of trials with its 95 % Wilson score interval in brackets (`intervals` in `report.json`).";

ReportTable ReportTableOf(const nlohmann::json& r) {
  return r.value("behavior", "") == "flip" ? FlipTable(r) : LegsTable(r);
}

std::string ReportMarkdown(const nlohmann::json& r) {
  std::ostringstream md;
  md << "# " << r.value("scenario", "?") << "\n\n";
  if (!r.value("description", std::string()).empty()) md << r["description"].get<std::string>() << "\n\n";
  md << "Scenario `" << r.value("file", "") << "`, seed " << r.value("seed", 0) << ", planner `"
     << r.value("planner_kind", "collocation") << "`, " << r.value("trials_finished", 0) << " of " << r.value("trials_expected", 0) << " trials finished"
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
    md << MarkdownOf(FlipTable(r)) << "\n";
    md << "Stages count as a chain, as in the paper's Table I: a trial's pickup counts only if its scoop "
          "succeeded, its flip (either rule) only if its pickup did. Each trial record in `trials.jsonl` keeps "
          "every judge's own verdict; `report.json` counts those too, under `alone`. " << kIntervalSentence << "\n\n";
    md << SuccessRules(r) << "\n\n";
    md << WorldAndBelief(r) << "\n\n";
  } else {
    md << MarkdownOf(LegsTable(r)) << "\n";
    const nlohmann::json& t = r["totals"];
    const sim::TranslateVerdict judge;
    md << "A leg succeeds when the burger slips at most "
       << Num(1e3 * Criterion(r, "translate", "max_slip_m", judge.max_slip_m), "%.0f")
       << " mm on the blade and arrives within "
       << Num(1e3 * Criterion(r, "translate", "max_target_error_m", judge.max_target_error_m), "%.0f")
       << " mm of the key point. Runs with every leg passed: "
       << Ratio(t, "runs_passed") << ". " << kIntervalSentence << "\n\n";
  }
  if (const std::string e = ExpectationsMarkdown(r); !e.empty()) md << e << "\n";
  md << "Planning time per trial (s): median " << Num(r["planning_time_s"]["per_trial"]["median"].get<double>(), "%.2f")
     << ", p95 " << Num(r["planning_time_s"]["per_trial"]["p95"].get<double>(), "%.2f") << ", max "
     << Num(r["planning_time_s"]["per_trial"]["max"].get<double>(), "%.2f") << ".\n\n";
  if (r["planning_time_s"].contains("segments")) {
    md << SegmentTimesTable(r) << "\n";
  }
  if (r.contains("trial_cpu_time_s")) {
    const nlohmann::json& c = r["trial_cpu_time_s"];
    md << "CPU time per trial (s, one core): median " << Num(c["median"].get<double>(), "%.2f") << ", p95 "
       << Num(c["p95"].get<double>(), "%.2f") << ".\n\n";
  }
  if (r.contains("wall_time_s")) {
    md << "Run wall time " << Num(r["wall_time_s"].get<double>(), "%.1f") << " s with " << r.value("jobs", 1)
       << " jobs.\n";
  }
  return md.str();
}

std::string ReportCsv(const nlohmann::json& r) {
  // Numbers as they always were: the locations in printf's %g, the rest as JSON writes them.
  auto g = [](const nlohmann::json& v) { return fmt::sprintf("%g", v.get<double>()); };
  if (r.value("behavior", "") == "flip") {
    CsvWriter csv({"location_index", "x_m", "y_m", "z_m", "trials", "scoop", "pickup", "flip", "flip_paper",
                   "plan_failed", "scoop_lo", "scoop_hi", "pickup_lo", "pickup_hi", "flip_lo", "flip_hi",
                   "flip_paper_lo", "flip_paper_hi"});
    int i = 0;
    for (const nlohmann::json& row : r["locations"]) {
      const auto& p = row["location"];
      std::vector<std::string> cells = {std::to_string(i++),   g(p[0]),
                                        g(p[1]),               g(p[2]),
                                        row["trials"].dump(),  row["scoop"].dump(),
                                        row["pickup"].dump(),  row["flip"].dump(),
                                        row["flip_paper"].dump(), row["plan_failed"].dump()};
      for (const char* stage : kStages) {
        for (std::string& c : CsvInterval(row, stage)) cells.push_back(std::move(c));
      }
      csv.Row(cells);
    }
    return csv.text();
  }
  CsvWriter csv({"leg", "from_x_m", "from_y_m", "from_z_m", "to_x_m", "to_y_m", "to_z_m", "trials", "success",
                 "slip_max_m", "target_error_max_m", "tracking_error_max_m", "success_lo", "success_hi"});
  for (const nlohmann::json& leg : r["legs"]) {
    const auto& a = leg["from"];
    const auto& b = leg["to"];
    const bool has = leg.contains("interval");
    csv.Row({leg["leg"].dump(), a[0].dump(), a[1].dump(), a[2].dump(), b[0].dump(), b[1].dump(), b[2].dump(),
             leg["trials"].dump(), leg["success"].dump(), leg["slip_m"]["max"].dump(),
             leg["target_error_m"]["max"].dump(), leg["tracking_error_m"]["max"].dump(),
             has ? leg["interval"]["lo"].dump() : "", has ? leg["interval"]["hi"].dump() : ""});
  }
  return csv.text();
}

}  // namespace spatula::scenarios
