#include "planner/plan_io.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace spatula::planner {
namespace {

using ::testing::HasSubstr;

Plan OneSegmentPlan() {
  Plan plan;
  plan.success = true;
  PlannedSegment seg;
  seg.name = "translate";
  seg.result.success = true;
  seg.result.status_name = "Solve_Succeeded";
  seg.result.iterations = 12;
  seg.result.solve_time_s = 0.25;
  seg.transcription = Transcription::kCondensed;
  seg.result.dense_kkt = true;
  NodeTrajectory& tr = seg.result.trajectory;
  tr.q = Eigen::MatrixXd::Random(21, 6);
  tr.qd = Eigen::MatrixXd::Random(21, 6);
  tr.qdd = Eigen::MatrixXd::Random(21, 6);
  tr.u = Eigen::MatrixXd::Random(21, 6);
  tr.alpha.setRandom();
  tr.T = 0.8;
  plan.segments.push_back(seg);
  return plan;
}

TEST(PlanIoTest, WritesTheNamedFieldsAndReadsThemBack) {
  const std::string path = ::testing::TempDir() + "plan_io_test.json";
  PlanFileHeader header;
  header.model = "sim/models/kitchen.xml";
  header.joint_names = {"joint1", "joint2", "joint3", "joint4", "joint5", "joint6"};
  header.site = "spatula_site";
  header.mu = 0.4;
  const Plan plan = OneSegmentPlan();
  std::string error;
  ASSERT_TRUE(WritePlanJson(path, header, plan, &error)) << error;

  nlohmann::json doc;
  std::ifstream(path) >> doc;
  for (const char* key : {"model", "joint_names", "site", "mu", "segments"}) EXPECT_TRUE(doc.contains(key)) << key;
  const nlohmann::json& seg = doc["segments"][0];
  for (const char* key : {"name", "status", "iterations", "solve_time_s", "T", "t", "q", "qd", "qdd", "u", "alpha"}) {
    EXPECT_TRUE(seg.contains(key)) << key;
  }
  EXPECT_EQ(seg["transcription"], "condensed");
  EXPECT_EQ(seg["linear_solver"], "dense");
  EXPECT_EQ(seg["t"].size(), 21u);
  EXPECT_DOUBLE_EQ(seg["t"][20].get<double>(), 0.8);
  EXPECT_EQ(seg["alpha"].size(), 7u);

  PlanFileHeader back;
  std::vector<NodeTrajectory> segments;
  std::vector<std::string> names;
  ASSERT_TRUE(ReadPlanJson(path, &back, &segments, &names, &error)) << error;
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_EQ(names[0], "translate");
  EXPECT_LT((segments[0].q - plan.segments[0].result.trajectory.q).norm(), 1e-12);
  EXPECT_EQ(back.joint_names.size(), 6u);
}

TEST(PlanIoTest, MalformedPlanNamesTheField) {
  const std::string path = ::testing::TempDir() + "plan_io_bad.json";
  std::ofstream(path) << R"({"segments": [{"T": 1.0, "q": [[1, 2, 3]]}]})";
  PlanFileHeader header;
  std::vector<NodeTrajectory> segments;
  std::vector<std::string> names;
  std::string error;
  EXPECT_FALSE(ReadPlanJson(path, &header, &segments, &names, &error));
  EXPECT_THAT(error, HasSubstr("segments[0].q is not an n x 6 array"));
}

}  // namespace
}  // namespace spatula::planner
