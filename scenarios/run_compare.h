// `spatula compare`: two runs of trials, stage by stage, in total and per
// location, with exact tests: paired (McNemar's) when both runs drew the
// same worlds trial by trial, unpaired (Fisher's) otherwise.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/proportion.h"

namespace spatula::scenarios {

/// How two runs are compared.
struct CompareOptions {
  /// The significance level of the regression gate, in (0, 0.5].
  double alpha = 0.05;
  bool IsValid(std::string* error) const;
};

/// One stage at one scope in both runs.
struct StageComparison {
  std::string scope;        ///< "total", or LocationLabel
  int location_index = -1;  ///< -1 for the total
  std::string stage;        ///< scoop, pickup, flip, flip_paper (flip); runs_passed (translate)
  Proportion a, b;          ///< k of n with the 95 % Wilson interval, run A and run B
  double difference = 0;    ///< b.rate - a.rate; NaN when either run has no trial there
  /// Paired: trials that passed the stage in A only and in B only.
  int only_a = 0, only_b = 0;
  double p = 1;        ///< two-sided exact p-value (McNemarExactP or FisherExactP)
  double p_holm = 1;   ///< a total row: Holm-adjusted over the total rows; else = p
  bool gating = false; ///< a total row: it decides the exit status
  /// "regression" (B significantly worse), "improvement", or "no significant
  /// change"; a gating row is judged on p_holm, another on p.
  std::string verdict;
};

/// A trial whose verdict at some stage differs between the runs (paired
/// runs only).
struct ChangedTrial {
  int trial = 0;
  std::vector<std::string> stages;  ///< the stages whose verdict differs
  std::string location;  ///< LocationLabel, or "" (translate)
  /// The trial's failed stage in each run as its record names it; "" when
  /// it passed every stage.
  std::string a_failed, b_failed;
};

/// What one run folder is, as the comparison names it.
struct ComparedRun {
  std::string dir, scenario, behavior, fingerprint;
  nlohmann::json seed;
  int trials = 0;
};

/// The comparison of run B against run A.
struct RunComparison {
  ComparedRun a, b;
  double alpha = 0.05;
  bool paired = false;
  std::string test;    ///< "McNemar's exact test (paired)" or "Fisher's exact test (unpaired)"
  std::string reason;  ///< why paired or not, in a sentence
  std::vector<StageComparison> totals, locations;
  std::vector<ChangedTrial> changed;
  /// A gating row's verdict is "regression".
  bool regression = false;
};

/// Compares the runs of trials in `dir_a` and `dir_b` (each with
/// report.json and trials.jsonl, as `spatula run` and a sweep's cells leave
/// them). Paired when both have the same seed, the same trial indices and,
/// trial by trial, the same seed, location and draws (perturbation and
/// realism) in their records: then trial i of A and of B met the same world
/// and differ only in what the runs changed (what the robot is told, the
/// planner, the binary), and the exact McNemar test on the discordant pairs
/// is used. Otherwise Fisher's exact test on the two counts. Per location
/// only when both runs have the same locations. The regression gate is each
/// stage's total, Holm-corrected over the stages at options.alpha; per
/// location p-values are shown uncorrected and do not gate. False with
/// `*error` (and exit status 2 for the command) on a missing or unreadable
/// folder, a service run, or runs of different behaviours.
bool CompareRuns(const std::string& dir_a, const std::string& dir_b, const CompareOptions& options,
                 RunComparison* out, std::string* error);

/// The comparison as `--json FILE` writes it.
nlohmann::json ComparisonJson(const RunComparison& comparison);

/// The comparison as Markdown: the runs, the test and why, the totals, per
/// location, the trials that changed verdict and the result.
std::string ComparisonMarkdown(const RunComparison& comparison);

}  // namespace spatula::scenarios
