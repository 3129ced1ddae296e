// Mutants of the shipped scenario files through everything that runs before
// a trial starts: any text either parses (and then fingerprints, draws its
// trials or shifts and serialises into scenario.json) or is refused with a message
// that names the file and a line; nothing throws, crashes or hangs.
//
// A longer campaign: SPATULA_FUZZ_MUTANTS=200000 SPATULA_FUZZ_SEED=7
// scenarios_scenario_fuzz_test (the seed and the count are in every failure).
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/resources.h"
#include "common/utf8.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "scenarios/service_runner.h"
#include "test/scenarios/scenario_mutator.h"

namespace spatula::scenarios {
namespace {

// 2000 mutants take about a second: enough for every mutation kind to come up
// about a hundred times.
constexpr int kMutants = 2000;
constexpr uint64_t kSeed = 20240611;
// Small enough to keep the test quick; the limits past these (file size,
// nesting) have tests of their own.
constexpr fuzzing::MutatorLimits kLimits{/*max_string_bytes=*/20000, /*max_depth=*/600};
// CheckReachable loads the world each time; the first parsed mutants of each
// file go through it.
constexpr int kReachChecksPerFile = 4;

const std::vector<std::string>& ShippedScenarios() {
  static const std::vector<std::string> kNames = {"table1.yaml", "table1_low_flip.yaml", "stress.yaml",
                                                  "translate.yaml", "smoke.yaml", "service.yaml",
                                                  "service_small.yaml"};
  return kNames;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

long EnvOr(const char* name, long fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::strtol(v, nullptr, 10) : fallback;
}

TEST(ScenarioFuzzTest, EveryMutantParsesOrIsRefusedWithItsFileAndLine) {
  const int mutants = static_cast<int>(EnvOr("SPATULA_FUZZ_MUTANTS", kMutants));
  const uint64_t seed = static_cast<uint64_t>(EnvOr("SPATULA_FUZZ_SEED", static_cast<long>(kSeed)));
  std::vector<std::string> texts;
  for (const std::string& name : ShippedScenarios()) {
    texts.push_back(ReadFile(FindResource("scenarios/" + name)));
    ASSERT_FALSE(texts.back().empty()) << name;
  }
  fuzzing::ScenarioMutator mutator(seed, kLimits);
  const std::regex file_and_line("^mutant\\.yaml:[0-9]+(:[0-9]+)?: ");
  int parsed = 0, refused = 0, refused_as_not_utf8 = 0, parsed_services = 0;
  std::vector<int> reach_checks(texts.size(), 0);
  for (int i = 0; i < mutants; ++i) {
    const size_t f = static_cast<size_t>(i) % texts.size();
    const std::string mutant = mutator.Mutate(texts[f], texts[(f + 1) % texts.size()]);
    const std::string where = "mutant " + std::to_string(i) + " (seed " + std::to_string(seed) + ") of " +
                              ShippedScenarios()[f] + ", " + mutator.kinds();
    std::string error;
    std::optional<Scenario> s;
    try {
      s = ParseScenario(mutant, "mutant.yaml", &error);
    } catch (const std::exception& e) {
      ADD_FAILURE() << where << ": ParseScenario threw: " << e.what();
      continue;
    }
    if (!s) {
      ++refused;
      if (error.find("not valid UTF-8") != std::string::npos) ++refused_as_not_utf8;
      EXPECT_TRUE(std::regex_search(error, file_and_line)) << where << ": " << error.substr(0, 300);
      // A message may be printed or written into JSON as it is.
      EXPECT_EQ(FindInvalidUtf8(error), std::string::npos) << where << ": " << error.substr(0, 300);
      continue;
    }
    ++parsed;
    // What `spatula run` does with an accepted file before its first trial:
    // the fingerprint, the draws, DIR/scenario.json with the file's text.
    // nlohmann's strict dump throws on any byte that is not UTF-8.
    try {
      const std::string fingerprint = ScenarioFingerprint(*s);
      const nlohmann::json meta = {{"scenario", s->name}, {"description", s->description}, {"file", s->file},
                                   {"fingerprint", fingerprint}, {"text", mutant}, {"model", s->model}};
      EXPECT_FALSE(meta.dump(2).empty());
      if (s->behavior == Behavior::kService) {
        ++parsed_services;
        EXPECT_TRUE(DrawTrials(*s).empty()) << where;
        const std::vector<trials::ServiceOptions> shifts = DrawShifts(*s);
        ASSERT_EQ(shifts.size(), static_cast<size_t>(s->shifts)) << where;
        EXPECT_EQ(shifts.front().burgers.size(), s->burgers.size()) << where;
        EXPECT_FALSE(ServiceSpecJson(*s).dump(2).empty());
      } else {
        const size_t places = s->behavior == Behavior::kFlip ? s->locations.size() : 1;
        EXPECT_EQ(DrawTrials(*s).size(), places * static_cast<size_t>(s->trials)) << where;
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << where << ": an accepted scenario threw: " << e.what();
    }
    if (reach_checks[f] < kReachChecksPerFile) {
      ++reach_checks[f];
      std::string reach_error;
      if (!CheckReachable(*s, &reach_error)) {
        EXPECT_TRUE(std::regex_search(reach_error, file_and_line)) << where << ": " << reach_error;
      }
    }
  }
  // Both outcomes come up often, so neither half of the test is vacuous.
  EXPECT_GT(parsed, mutants / 20);
  EXPECT_GT(refused, mutants / 2);
  EXPECT_GT(refused_as_not_utf8, mutants / 50);
  EXPECT_GT(parsed_services, mutants / 100);
}

}  // namespace
}  // namespace spatula::scenarios
