// A run comparison as Markdown (stdout of `spatula compare`) and JSON (--json).
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "common/markdown_table.h"
#include "scenarios/run_compare.h"

namespace spatula::scenarios {
namespace {

using Json = nlohmann::json;

Json Number(double v) { return std::isfinite(v) ? Json(v) : Json(); }

Json RateJson(const Proportion& p) {
  return {{"k", p.successes}, {"n", p.trials}, {"rate", p.trials > 0 ? Number(p.rate) : Json()}, {"lo", p.lo},
          {"hi", p.hi}};
}

Json RowJson(const StageComparison& r) {
  return {{"scope", r.scope},
          {"location_index", r.location_index >= 0 ? Json(r.location_index) : Json()},
          {"stage", r.stage},
          {"a", RateJson(r.a)},
          {"b", RateJson(r.b)},
          {"difference", Number(r.difference)},
          {"only_a", r.only_a},
          {"only_b", r.only_b},
          {"p", r.p},
          {"p_holm", r.p_holm},
          {"gating", r.gating},
          {"verdict", r.verdict}};
}

Json RunJson(const ComparedRun& r) {
  return {{"dir", r.dir}, {"scenario", r.scenario}, {"behavior", r.behavior}, {"seed", r.seed},
          {"fingerprint", r.fingerprint}, {"trials", r.trials}};
}

// "99/100 = 99 % [94.6, 99.8]".
std::string Rate(const Proportion& p) {
  if (p.trials <= 0) return "-";
  return fmt::format("{}/{} = {:.0f} % [{:.1f}, {:.1f}]", p.successes, p.trials, 100 * p.rate, 100 * p.lo,
                     100 * p.hi);
}

std::string Points(double difference) {
  return std::isfinite(difference) ? fmt::format("{:+.0f} pts", 100 * difference) : "-";
}

std::string P(double p) { return p < 1e-4 ? fmt::format("{:.1e}", p) : fmt::format("{:.4f}", p); }

std::string Flag(const std::string& verdict) {
  if (verdict == "regression") return "**regression**";
  if (verdict == "improvement") return "**improvement**";
  return verdict;
}

}  // namespace

Json ComparisonJson(const RunComparison& c) {
  Json totals = Json::array(), locations = Json::array(), changed = Json::array();
  for (const StageComparison& r : c.totals) totals.push_back(RowJson(r));
  for (const StageComparison& r : c.locations) locations.push_back(RowJson(r));
  for (const ChangedTrial& t : c.changed) {
    changed.push_back({{"trial", t.trial}, {"location", t.location}, {"stages", t.stages},
                       {"a_failed_stage", t.a_failed.empty() ? Json() : Json(t.a_failed)},
                       {"b_failed_stage", t.b_failed.empty() ? Json() : Json(t.b_failed)}});
  }
  return {{"a", RunJson(c.a)},
          {"b", RunJson(c.b)},
          {"paired", c.paired},
          {"test", c.test},
          {"reason", c.reason},
          {"alpha", c.alpha},
          {"gate", "each stage's total, Holm-corrected over the stages; per-location p-values uncorrected, not gating"},
          {"totals", totals},
          {"locations", locations},
          {"changed_trials", changed},
          {"regression", c.regression}};
}

std::string ComparisonMarkdown(const RunComparison& c) {
  std::ostringstream md;
  md << "# Compare: B against A\n\n"
     << "- A: `" << c.a.dir << "`: scenario " << c.a.scenario << ", seed " << c.a.seed.dump() << ", " << c.a.trials
     << " trials\n"
     << "- B: `" << c.b.dir << "`: scenario " << c.b.scenario << ", seed " << c.b.seed.dump() << ", " << c.b.trials
     << " trials\n\n"
     << "Test: " << c.test << ", two-sided" << (c.paired ? ", on the trials whose verdicts differ" : "")
     << ". " << (c.paired ? "Paired: " : "Not paired: ") << c.reason << ". "
     << fmt::format("The gate: each stage's total at alpha = {:g}, Holm-corrected over the {} stages; per-location "
                    "p-values are uncorrected and do not gate.",
                    c.alpha, c.totals.size())
     << "\n\n## Total\n\n";
  MarkdownTable totals({"stage", "A", "B", "B - A", c.paired ? "A only / B only" : "test", "p", "p (Holm)", "verdict"});
  for (const StageComparison& r : c.totals) {
    totals.Row({r.stage, Rate(r.a), Rate(r.b), Points(r.difference),
                c.paired ? fmt::format("{} / {}", r.only_a, r.only_b) : "Fisher", P(r.p), P(r.p_holm),
                Flag(r.verdict)});
  }
  md << totals.text() << "\n";
  if (!c.locations.empty()) {
    md << "## Per location (not gating)\n\n";
    MarkdownTable rows({"location", "stage", "A", "B", "B - A", "p", "verdict at alpha"});
    for (const StageComparison& r : c.locations) {
      rows.Row({r.scope, r.stage, Rate(r.a), Rate(r.b), Points(r.difference), P(r.p), r.verdict});
    }
    md << rows.text() << "\n";
  }
  if (c.paired) {
    md << "## Trials that changed verdict\n\n";
    if (c.changed.empty()) {
      md << "None: every trial has the same verdict at every stage in both runs.\n\n";
    } else {
      MarkdownTable rows({"trial", "location", "stages changed", "A failed stage", "B failed stage"});
      for (const ChangedTrial& t : c.changed) {
        std::string stages;
        for (const std::string& st : t.stages) stages += (stages.empty() ? "" : ", ") + st;
        rows.Row({std::to_string(t.trial), t.location.empty() ? "-" : t.location, stages.empty() ? "-" : stages,
                  t.a_failed.empty() ? "passed" : t.a_failed, t.b_failed.empty() ? "passed" : t.b_failed});
      }
      md << rows.text() << "\n";
    }
  }
  std::string regressions;
  for (const StageComparison& r : c.totals) {
    if (r.verdict == "regression") regressions += (regressions.empty() ? "" : ", ") + r.stage;
  }
  md << (c.regression ? "Result: **significant regression** in " + regressions + " (exit status 3).\n"
                      : "Result: no significant regression.\n");
  return md.str();
}

}  // namespace spatula::scenarios
