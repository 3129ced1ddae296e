// Saving frames or a video never changes a trial: the same trial of a
// scenario, run with and without them, gives the same record bit for bit,
// the fields scenarios/record_compare.h leaves out (clocks, the artifacts'
// own entries) aside.
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include "scenarios/record_compare.h"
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
  const std::string video = (frames / "video" / "trial").string();
  const nlohmann::json with = RunOneTrial(*s, trials[0], frames.string(), nullptr, video);
  ASSERT_EQ(without.value("status", ""), "ok") << without.dump();
  // The frames were written (so the saving path really ran).
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(frames)) pngs += e.path().extension() == ".png" ? 1 : 0;
  EXPECT_GE(pngs, 10) << "frames in " << frames;
  EXPECT_EQ(ComparableRecord(without).dump(1), ComparableRecord(with).dump(1));
  EXPECT_TRUE(CompareRecords(without, with).empty());
  // The video was written, and holds the frames its record counts: the
  // whole trial at 25 frames a second at least (it lasts several seconds).
  ASSERT_TRUE(with.contains("video")) << with.value("video_error", "");
  const int frames_counted = with["video"]["frames"].get<int>();
  EXPECT_GE(frames_counted, 100);
  cv::VideoCapture capture(video + ".mp4");
  ASSERT_TRUE(capture.isOpened()) << video << ".mp4";
  int frames_read = 0;
  for (cv::Mat m; capture.read(m);) {
    ++frames_read;
    EXPECT_EQ(m.cols, 640);
    EXPECT_EQ(m.rows, 240);
  }
  EXPECT_EQ(frames_read, frames_counted);
  EXPECT_TRUE(fs::is_regular_file(video + "_flip.png"));
  fs::remove_all(frames);
}

}  // namespace
}  // namespace spatula::scenarios
