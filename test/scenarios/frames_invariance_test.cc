// Saving frames never changes a trial: the same trial of a scenario, run
// with and without a frames folder, gives the same record bit for bit,
// wall-clock fields and the frames' own entries aside.
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "scenarios/runner.h"
#include "scenarios/scenario.h"

namespace spatula::scenarios {
namespace {

namespace fs = std::filesystem;

// Table I's location 5 in the paper cell, planned from the camera: the
// frames folder gets the camera frame, the detection and a frame of two
// cameras after every sub-behaviour.
const char* kOneTrial = R"(name: frames
behavior: flip
trials: 1
seed: 7
locations:
  - [0.70, -0.20, 0.072]
perturb:
  position_m: 0.005
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
vision: true
)";

// Fields a clock measures, and what only a run with frames writes.
const std::set<std::string> kNotCompared = {"solve_time_s", "wall_time_s", "forward_model_s", "planning_time_s",
                                            "plan_s", "landing_aim_replans_s", "total_s", "frames_error",
                                            "plots", "fig7", "records_csv"};

nlohmann::json Comparable(const nlohmann::json& j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : j.items()) {
      if (!kNotCompared.count(key)) out[key] = Comparable(value);
    }
    return out;
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const nlohmann::json& v : j) out.push_back(Comparable(v));
    return out;
  }
  return j;
}

TEST(FramesInvarianceTest, SavingFramesLeavesTheTrialBitIdentical) {
  std::string error;
  const std::optional<Scenario> s = ParseScenario(kOneTrial, "frames.yaml", &error);
  ASSERT_TRUE(s) << error;
  const std::vector<TrialSpec> trials = DrawTrials(*s);
  ASSERT_EQ(trials.size(), 1u);
  const fs::path frames = fs::temp_directory_path() / ("spatula_frames_test_" + std::to_string(::getpid()));
  fs::remove_all(frames);
  fs::create_directories(frames);
  const nlohmann::json without = RunOneTrial(*s, trials[0], "");
  const nlohmann::json with = RunOneTrial(*s, trials[0], frames.string());
  ASSERT_EQ(without.value("status", ""), "ok") << without.dump();
  // The frames were written (so the saving path really ran).
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(frames)) pngs += e.path().extension() == ".png" ? 1 : 0;
  EXPECT_GE(pngs, 10) << "frames in " << frames;
  EXPECT_EQ(Comparable(without).dump(1), Comparable(with).dump(1));
  fs::remove_all(frames);
}

}  // namespace
}  // namespace spatula::scenarios
