// The reports of a service run: service.json (BuildServiceReport), service.md
// and service.csv, from the shifts' records.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <fmt/printf.h>

#include "common/csv.h"
#include "common/markdown_table.h"
#include "common/proportion.h"
#include "common/stats.h"
#include "scenarios/expectations.h"
#include "scenarios/interval_json.h"
#include "scenarios/record_json.h"
#include "scenarios/service_runner.h"

namespace spatula::scenarios {
namespace {

// A number of a record; NaN when null or absent (a side never reached).
double Get(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : std::nan("");
}

bool OnTime(double error_s) { return std::isfinite(error_s) && std::abs(error_s) <= kCookToleranceS; }

double Percent(int n, int of) { return of > 0 ? 100.0 * n / of : 0.0; }

// A side's errors over the run: the median, the largest magnitude and how
// many are within kCookToleranceS of `of` patties (a side never reached is
// not on time).
nlohmann::json ErrorStats(const std::vector<double>& errors_s, int of) {
  std::vector<double> abs_s;
  int on_time = 0;
  for (const double e : errors_s) {
    abs_s.push_back(std::abs(e));
    on_time += OnTime(e) ? 1 : 0;
  }
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  return {{"median_s", num(Quantile(errors_s, 0.5))},
          {"max_abs_s", num(Quantile(abs_s, 1.0))},
          {"within_tolerance", on_time},
          {"measured", errors_s.size()},
          {"of", of},
          {"tolerance_s", kCookToleranceS}};
}

nlohmann::json MedianMax(const std::vector<double>& v) {
  if (v.empty()) return {{"median", nullptr}, {"max", nullptr}, {"count", 0}};
  const Summary s = Summarise(v);
  return {{"median", s.median}, {"max", s.max}, {"count", s.count}};
}

// "1.23" or "-" for a value never measured.
std::string Fixed(double v, const char* f = "{:.1f}") { return std::isfinite(v) ? fmt::format(f, v) : "-"; }
std::string Signed(double v) { return Fixed(v, "{:+.1f}"); }

// A verdict cell: "yes", or "no (why)".
std::string Verdict(bool ok, const std::string& why) {
  if (ok) return "yes";
  return why.empty() ? "no" : "no (" + why + ")";
}

// service.md's totals: a row per figure.
std::string TotalsTable(const nlohmann::json& t, double cook1_s, double cook2_s) {
  const int of = t["burgers"].get<int>();
  auto ratio = [&](const char* key) { return RateWithInterval(t[key].get<int>(), of); };
  auto side = [&](const char* key, double cook_s) {
    const nlohmann::json& e = t[key];
    return fmt::format("{}/{} on time; error median {} s, largest {} s (target {:g} s)", e["within_tolerance"].get<int>(),
                       of, Signed(Get(e, "median_s")), Fixed(Get(e, "max_abs_s")), cook_s);
  };
  auto median_max = [](const nlohmann::json& m) {
    return fmt::format("median {} s, max {} s", Fixed(Get(m, "median"), "{:.2f}"), Fixed(Get(m, "max"), "{:.2f}"));
  };
  MarkdownTable table({"", ""});
  table.Row({"shifts that ran", fmt::format("{}/{}", t["shifts_ok"].get<int>(), t["shifts_expected"].get<int>())});
  table.Row({"patties flipped", ratio("flipped")});
  table.Row({"patties on the tray", ratio("transferred")});
  table.Row({"side 1", side("side1_error_s", cook1_s)});
  table.Row({"side 2", side("side2_error_s", cook2_s)});
  table.Row({"collisions", std::to_string(t["collisions"].get<int>())});
  const nlohmann::json& sch = t["schedule"];
  table.Row({"schedule against the rush",
             fmt::format("largest planned error {} s, lower bound {} s, largest side error {} s (worst shift of each; "
                         "{} of {} shifts' bounds within {:g} s)",
                         Fixed(Get(sch, "schedule_error_s"), "{:.2f}"), Fixed(Get(sch, "rush_bound_s"), "{:.2f}"),
                         Fixed(Get(sch, "largest_side_error_s"), "{:.2f}"), sch.value("bound_within_tolerance", 0),
                         sch.value("shifts", 0), kCookToleranceS)});
  table.Row({"planning per shift", median_max(t["planning_s_per_shift"])});
  table.Row({"arm busy per shift", median_max(t["busy_s_per_shift"])});
  table.Row({"longest wait for a plan", Fixed(Get(t, "longest_plan_wait_s"), "{:.2f}") + " s"});
  table.Row({"wall time per shift", median_max(t["wall_s_per_shift"])});
  return table.text();
}

// service.md's shifts: a row per shift, whether it ran and its figures.
std::string ShiftsTable(const nlohmann::json& r) {
  const size_t patties = r["scenario"]["service"]["burgers"].size();
  MarkdownTable table({"shift", "ran", "length (s)", "busy (s)", "idle (s)", "planning (s)", "longest plan wait (s)",
                       "wall (s)", "flipped", "on tray", "collisions", "largest side error (s)",
                       "schedule error (s)", "lower bound (s)", "message"});
  for (const nlohmann::json& sh : r["shifts"]) {
    table.Row({std::to_string(sh["shift"].get<int>()), sh.value("ok", false) ? "yes" : "**no**",
               Fixed(Get(sh, "shift_s")), Fixed(Get(sh, "busy_s")), Fixed(Get(sh, "idle_s")),
               Fixed(Get(sh, "planning_s"), "{:.2f}"), Fixed(Get(sh, "longest_plan_wait_s"), "{:.2f}"),
               Fixed(Get(sh, "wall_s")), RateWithInterval(sh.value("flipped", 0), static_cast<int>(patties)),
               RateWithInterval(sh.value("transferred", 0), static_cast<int>(patties)), std::to_string(sh.value("collisions", 0)),
               Fixed(Get(sh, "largest_side_error_s"), "{:.2f}"), Fixed(Get(sh, "schedule_error_s"), "{:.2f}"),
               Fixed(Get(sh, "rush_bound_s"), "{:.2f}"), sh.value("message", "")});
  }
  return table.text();
}

// service.md's patties: a row per patty per shift (one saying so for a shift
// that did not run), its side times against the cook times.
std::string PattiesTable(const nlohmann::json& r, double cook1_s, double cook2_s) {
  MarkdownTable table({"shift", "patty", "down at (s)", fmt::format("side 1 (s) vs {:g}", cook1_s), "error (s)",
                       fmt::format("side 2 (s) vs {:g}", cook2_s), "error (s)", "flipped", "on tray", "collisions"});
  auto mark = [](bool on_time) { return on_time ? "" : " **!**"; };
  for (const nlohmann::json& sh : r["shifts"]) {
    const std::string shift = std::to_string(sh["shift"].get<int>());
    if (sh["burgers"].empty()) {
      table.Row({shift, "-", "did not run: " + sh.value("message", ""), "", "", "", "", "", "", ""});
    }
    for (const nlohmann::json& b : sh["burgers"]) {
      table.Row({shift, std::to_string(b.value("burger", 0)), Fixed(Get(b, "at_s")), Fixed(Get(b, "side1_s")),
                 Signed(Get(b, "side1_error_s")) + mark(b.value("side1_on_time", false)), Fixed(Get(b, "side2_s")),
                 Signed(Get(b, "side2_error_s")) + mark(b.value("side2_on_time", false)),
                 Verdict(b.value("flipped", false), b.value("flip_message", "")),
                 Verdict(b.value("transferred", false), b.value("transfer_message", "")),
                 std::to_string(b.value("collisions", 0))});
    }
  }
  return table.text();
}

}  // namespace

nlohmann::json BuildServiceReport(const Scenario& s, const std::vector<nlohmann::json>& records) {
  nlohmann::json report;
  report["scenario"] = {{"name", s.name},
                        {"file", s.file},
                        {"description", s.description},
                        {"behavior", BehaviorName(s.behavior)},
                        {"seed", s.seed},
                        {"service", ServiceSpecJson(s)},
                        {"planner", PlannerSpecJson(s.planner, /*with_unset=*/false)},
                        {"planner_kind", ScenarioPlannerKind(s.planner)},
                        {"realism", RealismProfileJson(s.realism)},
                        {"belief", trials::BeliefToJson(TrialBelief(s, 0))},
                        {"landing_margin_m", s.landing_margin_m},
                        {"fingerprint", ScenarioFingerprint(s)}};
  std::vector<nlohmann::json> shifts = records;
  std::sort(shifts.begin(), shifts.end(),
            [](const nlohmann::json& a, const nlohmann::json& b) { return a.value("shift", 0) < b.value("shift", 0); });
  // Every patty a shift should have served counts, whether its shift ran or not.
  const int per_shift = static_cast<int>(s.burgers.size());
  const int expected = per_shift * static_cast<int>(shifts.size());
  int shifts_ok = 0, flipped = 0, transferred = 0, collisions = 0;
  std::vector<double> side1_errors_s, side2_errors_s, planning_s, wall_s, busy_s;
  double longest_wait_s = 0;
  // The schedule against the rush: the worst shift's figures.
  double worst_schedule_s = std::nan(""), worst_bound_s = std::nan(""), worst_side_s = std::nan("");
  int bounded_shifts = 0, bound_within = 0;
  auto worst = [](double* w, double v) {
    if (std::isfinite(v)) *w = std::isfinite(*w) ? std::max(*w, v) : v;
  };
  for (nlohmann::json& shift : shifts) {
    int shift_flipped = 0, shift_transferred = 0;
    double largest_side_s = std::nan("");
    for (nlohmann::json& b : shift["burgers"]) {
      shift_flipped += b.value("flipped", false) ? 1 : 0;
      shift_transferred += b.value("transferred", false) ? 1 : 0;
      const double e1 = Get(b, "side1_error_s"), e2 = Get(b, "side2_error_s");
      if (std::isfinite(e1)) side1_errors_s.push_back(e1);
      if (std::isfinite(e2)) side2_errors_s.push_back(e2);
      worst(&largest_side_s, std::abs(e1));
      worst(&largest_side_s, std::abs(e2));
      b["side1_on_time"] = OnTime(e1);
      b["side2_on_time"] = OnTime(e2);
    }
    shift["flipped"] = shift_flipped;
    shift["transferred"] = shift_transferred;
    shift["largest_side_error_s"] = std::isfinite(largest_side_s) ? nlohmann::json(largest_side_s) : nlohmann::json();
    worst(&worst_side_s, largest_side_s);
    worst(&worst_schedule_s, Get(shift, "schedule_error_s"));
    worst(&worst_bound_s, Get(shift, "rush_bound_s"));
    if (std::isfinite(Get(shift, "rush_bound_s"))) {
      ++bounded_shifts;
      bound_within += Get(shift, "rush_bound_s") <= kCookToleranceS ? 1 : 0;
    }
    shift["intervals"] = {{"flipped", IntervalJson(shift_flipped, per_shift)},
                          {"transferred", IntervalJson(shift_transferred, per_shift)}};
    flipped += shift_flipped;
    transferred += shift_transferred;
    collisions += shift.value("collisions", 0);
    if (shift.value("ok", false)) {
      ++shifts_ok;
      planning_s.push_back(Get(shift, "planning_s"));
      busy_s.push_back(Get(shift, "busy_s"));
      longest_wait_s = std::max(longest_wait_s, Get(shift, "longest_plan_wait_s"));
    }
    if (std::isfinite(Get(shift, "wall_s"))) wall_s.push_back(Get(shift, "wall_s"));
  }
  report["shifts"] = shifts;
  report["totals"] = {{"shifts", shifts.size()},
                      {"shifts_expected", s.shifts},
                      {"shifts_ok", shifts_ok},
                      {"burgers", expected},
                      {"flipped", flipped},
                      {"flipped_pct", Percent(flipped, expected)},
                      {"transferred", transferred},
                      {"transferred_pct", Percent(transferred, expected)},
                      {"intervals",
                       {{"flipped", IntervalJson(flipped, expected)},
                        {"transferred", IntervalJson(transferred, expected)}}},
                      {"side1_error_s", ErrorStats(side1_errors_s, expected)},
                      {"side2_error_s", ErrorStats(side2_errors_s, expected)},
                      {"collisions", collisions},
                      {"planning_s_per_shift", MedianMax(planning_s)},
                      {"busy_s_per_shift", MedianMax(busy_s)},
                      {"longest_plan_wait_s", longest_wait_s},
                      {"schedule",
                       {{"schedule_error_s", NumberOrNull(worst_schedule_s)},
                        {"rush_bound_s", NumberOrNull(worst_bound_s)},
                        {"largest_side_error_s", NumberOrNull(worst_side_s)},
                        {"shifts", bounded_shifts},
                        {"bound_within_tolerance", bound_within}}},
                      {"wall_s_per_shift", MedianMax(wall_s)}};
  report["expectations"] = ExpectationsJson(JudgeExpectations(s, report));
  return report;
}

std::string ServiceMarkdown(const nlohmann::json& r) {
  const nlohmann::json& sc = r["scenario"];
  const nlohmann::json& t = r["totals"];
  const nlohmann::json& service = sc["service"];
  const double cook1_s = service["cook_s"][0].get<double>(), cook2_s = service["cook_s"][1].get<double>();
  std::ostringstream md;
  md << "# Grill service: " << MarkdownCell(sc.value("name", "")) << "\n\n";
  if (!sc.value("description", "").empty()) md << MarkdownCell(sc["description"].get<std::string>()) << "\n\n";
  md << fmt::format("{} shift{} of {} patties, {:g} s on the first side and {:g} s on the second (on time: within "
                    "+-{:g} s); seed {}, realism {}.\n\n",
                    t["shifts"].get<int>(), t["shifts"].get<int>() == 1 ? "" : "s", service["burgers"].size(),
                    cook1_s, cook2_s, kCookToleranceS,
                    sc["seed"].get<uint64_t>(), sc["realism"].value("profile", "?"));
  md << "## Totals\n\n" << TotalsTable(t, cook1_s, cook2_s) << "\n";
  md << "Each rate is a count of patties with its 95 % Wilson score interval in brackets (`intervals` in "
        "`service.json`).\n\n";
  if (const std::string e = ExpectationsMarkdown(r); !e.empty()) md << e << "\n";
  md << "## Shifts\n\n" << ShiftsTable(r);
  md << "\n## Patties\n\nSide times are on the grill, from the first touch down to the lift that ends the side; "
        "the error is the time minus the cook time.\n\n";
  md << PattiesTable(r, cook1_s, cook2_s);
  md << "\n**!**: more than " << kCookToleranceS << " s off the cook time, or never reached.\n\n";
  md << "The schedule error is the largest gap, over a shift's tasks, between when the schedule started a task's "
        "lift and its due time; the lower bound is the least largest first-side error any one-arm schedule of the "
        "shift's flips could reach (the best schedule over every order, with the flips' planned durations): what "
        "lies above it is the robot's, what lies below it the rush's.\n\n## Conflicts\n\n";
  bool any = false;
  for (const nlohmann::json& sh : r["shifts"]) {
    for (const nlohmann::json& c : sh["conflicts"]) {
      md << "- shift " << sh["shift"].get<int>() << ": " << MarkdownCell(c.get<std::string>()) << "\n";
      any = true;
    }
  }
  if (!any) md << "None: no two patties were due at once.\n";
  return md.str();
}

std::string ServiceCsv(const nlohmann::json& r) {
  CsvWriter csv({"shift", "burger", "at_s", "true_x_m", "true_y_m", "true_z_m", "side1_s", "side1_error_s",
                 "side1_on_time", "side2_s", "side2_error_s", "side2_on_time", "flipped", "transferred", "collisions",
                 "flip_message", "transfer_message"});
  // The true location in printf's %g, as it always was; the times the shortest text that reads back.
  auto g = [](const nlohmann::json& v) { return fmt::sprintf("%g", v.get<double>()); };
  auto flag = [](bool b) { return std::string(b ? "1" : "0"); };
  for (const nlohmann::json& sh : r["shifts"]) {
    for (const nlohmann::json& b : sh["burgers"]) {
      const nlohmann::json& p = b["true_location"];
      csv.Row({std::to_string(sh["shift"].get<int>()), std::to_string(b.value("burger", 0)), CsvNumber(Get(b, "at_s")),
               g(p[0]), g(p[1]), g(p[2]), CsvNumber(Get(b, "side1_s")), CsvNumber(Get(b, "side1_error_s")),
               flag(b.value("side1_on_time", false)), CsvNumber(Get(b, "side2_s")),
               CsvNumber(Get(b, "side2_error_s")), flag(b.value("side2_on_time", false)),
               flag(b.value("flipped", false)), flag(b.value("transferred", false)),
               std::to_string(b.value("collisions", 0)), b.value("flip_message", ""),
               b.value("transfer_message", "")});
    }
  }
  return csv.text();
}

}  // namespace spatula::scenarios
