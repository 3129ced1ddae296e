// A service scenario's shifts: the draws (seeded, per shift and per patty),
// the reports from hand-built shift results, the timeline's picture, and
// the refusals of a bad DIR.
#include "scenarios/service_runner.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "common/demand.h"
#include "scenarios/scenario.h"

namespace spatula::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* kService = R"(name: rush
behavior: service
shifts: 3
seed: 3
cook_s: [90, 60]
burgers:
  - {at_s: 0, location: [0.64, -0.33, 0.072]}
  - {at_s: 8, location: [0.75, 0.00, 0.072]}
tray: [0.50, 0.57, 0.06]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: [0.7, 0.9]
  burger_mass_kg: [0.09, 0.13]
  burger_diameter_m: [0.095, 0.105]
realism: paper
)";

Scenario Parse(const std::string& text) {
  std::string error;
  const std::optional<Scenario> s = ParseScenario(text, "rush.yaml", &error);
  SPATULA_DEMAND(s.has_value());
  return *s;
}

TEST(DrawShiftsTest, DrawsAreDeterministicDifferentAcrossShiftsAndWithinTheirRanges) {
  const Scenario s = Parse(kService);
  const std::vector<trials::ServiceOptions> a = DrawShifts(s), b = DrawShifts(s);
  ASSERT_EQ(a.size(), 3u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].world.blade_friction, b[i].world.blade_friction);
    EXPECT_EQ(a[i].world.camera_offset_m, b[i].world.camera_offset_m);
    ASSERT_EQ(a[i].burgers.size(), 2u);
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(a[i].burgers[k].placement_offset_W, b[i].burgers[k].placement_offset_W);
      EXPECT_EQ(a[i].burgers[k].mass_kg, b[i].burgers[k].mass_kg);
      // Within the scenario's ranges.
      EXPECT_LE(a[i].burgers[k].placement_offset_W.norm(), 0.005);
      EXPECT_GE(a[i].burgers[k].mass_kg, 0.09);
      EXPECT_LE(a[i].burgers[k].mass_kg, 0.13);
      EXPECT_GE(a[i].burgers[k].diameter_m, 0.095);
      EXPECT_LE(a[i].burgers[k].diameter_m, 0.105);
      EXPECT_EQ(a[i].burgers[k].location_W, s.burgers[k].location_W);
      EXPECT_EQ(a[i].burgers[k].at_s, s.burgers[k].at_s);
    }
    EXPECT_LE(std::abs(a[i].world.grill_height_offset_m), 0.001);
    EXPECT_GE(a[i].world.blade_friction, 0.35);
    EXPECT_LE(a[i].world.blade_friction, 0.5);
    // What the robot is told, and the cell's realism in the tracker and camera.
    EXPECT_DOUBLE_EQ(a[i].belief.grill_height_m, 0.072);
    EXPECT_DOUBLE_EQ(a[i].belief.blade_friction, 0.35);
    EXPECT_DOUBLE_EQ(a[i].cook_side1_s, 90);
    EXPECT_DOUBLE_EQ(a[i].cook_side2_s, 60);
    EXPECT_GE(a[i].tracker.sensing.control_delay_steps, 1);  // paper: 1 or 2 ms
    EXPECT_GT(a[i].camera_noise.noise_grey, 0);
  }
  // Each shift draws its own world and patties; the patties of one shift differ.
  EXPECT_NE(a[0].seed, a[1].seed);
  EXPECT_NE(a[0].world.blade_friction, a[1].world.blade_friction);
  EXPECT_NE(a[0].world.camera_offset_m, a[1].world.camera_offset_m);
  EXPECT_NE(a[0].burgers[0].placement_offset_W, a[1].burgers[0].placement_offset_W);
  EXPECT_NE(a[0].burgers[0].mass_kg, a[0].burgers[1].mass_kg);
  // Another seed, other draws.
  const Scenario other = Parse(std::string(kService).replace(std::string(kService).find("seed: 3"), 7, "seed: 4"));
  EXPECT_NE(DrawShifts(other)[0].world.blade_friction, a[0].world.blade_friction);
  // A patty added leaves the others' draws as they were.
  const Scenario more = Parse(std::string(kService).replace(
      std::string(kService).find("tray:"), 0, "  - {at_s: 20, location: [0.82, -0.15, 0.072]}\n"));
  const std::vector<trials::ServiceOptions> c = DrawShifts(more);
  ASSERT_EQ(c[0].burgers.size(), 3u);
  EXPECT_EQ(c[0].burgers[1].placement_offset_W, a[0].burgers[1].placement_offset_W);
  EXPECT_EQ(c[0].world.blade_friction, a[0].world.blade_friction);
  // Not a service: no shifts.
  EXPECT_TRUE(DrawShifts(Parse("name: f\nbehavior: flip\nlocations: [[0.75, 0, 0.072]]\n")).empty());
}

// A shift with two patties: patty 0 left 5 s too long on side 1 and
// finished; patty 1 on time on side 1, flipped, then dropped off the tray
// and never finished its second side.
trials::ServiceShiftResult HandBuiltShift() {
  trials::ServiceShiftResult r;
  r.ok = true;
  r.message = "2 patties";
  r.shift_s = 200;
  r.busy_s = 40;
  r.idle_s = 160;
  r.planning_s = 6.5;
  r.longest_plan_wait_s = 1.25;
  r.wall_s = 300;
  r.collisions = 1;
  r.conflicts = {"t=98 s: patties 0 and 1 due at once; flipped 1 first"};
  trials::ServiceBurgerResult b0;
  b0.at_s = 0;
  b0.true_location_W = Eigen::Vector3d(0.641, -0.33, 0.072);
  b0.side1_start_s = 0.2, b0.side1_end_s = 95.2, b0.side1_s = 95, b0.side1_error_s = 5;
  b0.side2_start_s = 97, b0.side2_end_s = 157, b0.side2_s = 60, b0.side2_error_s = 0;
  b0.flipped = b0.transferred = true;
  trials::ServiceBurgerResult b1;
  b1.at_s = 8;
  b1.true_location_W = Eigen::Vector3d(0.75, 0.002, 0.072);
  b1.side1_start_s = 8.1, b1.side1_end_s = 99.1, b1.side1_s = 91, b1.side1_error_s = 1;
  b1.side2_start_s = 101;  // never lifted: the side never ended
  b1.flipped = true;
  b1.transferred = false;
  b1.transfer_message = "fell off the blade";
  b1.collisions = 1;
  r.burgers = {b0, b1};
  trials::ServiceTask flip;
  flip.kind = trials::ServiceTaskKind::kFlip;
  flip.burger = 0;
  flip.decided_s = 88, flip.planning_s = 2, flip.plan_ready_s = 90, flip.start_s = 90, flip.lift_s = 95.2,
  flip.end_s = 100;
  flip.planned = flip.success = true;
  flip.segments = {{"go_to", 3}, {"scoop", 1}, {"pickup", 1.5}, {"flip", 1}, {"turn_back", 3.5}};
  trials::ServiceTask transfer = flip;
  transfer.kind = trials::ServiceTaskKind::kTransfer;
  transfer.burger = 1;
  transfer.decided_s = 150, transfer.plan_ready_s = 152, transfer.start_s = 160, transfer.end_s = 175;
  transfer.success = false;
  transfer.message = "fell off the blade";
  r.tasks = {flip, transfer};
  return r;
}

nlohmann::json HandBuiltReport(const Scenario& s) {
  const std::vector<trials::ServiceOptions> shifts = DrawShifts(s);
  return BuildServiceReport(s, {FailedShiftRecord(2, shifts[2].seed, "shift process died: Segmentation fault"),
                                ShiftRecord(s, 0, shifts[0], HandBuiltShift())});
}

TEST(ServiceReportTest, SideErrorsVerdictsAndFailedShiftsAreCounted) {
  const Scenario s = Parse(kService);
  const nlohmann::json r = HandBuiltReport(s);
  // In shift order, the crashed one among them.
  ASSERT_EQ(r["shifts"].size(), 2u);
  EXPECT_EQ(r["shifts"][0]["shift"], 0);
  EXPECT_EQ(r["shifts"][1]["ok"], false);
  const nlohmann::json& b0 = r["shifts"][0]["burgers"][0];
  EXPECT_DOUBLE_EQ(b0["side1_error_s"].get<double>(), 5.0);
  EXPECT_FALSE(b0["side1_on_time"].get<bool>());  // 5 s is past +-3 s
  EXPECT_TRUE(b0["side2_on_time"].get<bool>());
  const nlohmann::json& b1 = r["shifts"][0]["burgers"][1];
  EXPECT_TRUE(b1["side1_on_time"].get<bool>());
  EXPECT_TRUE(b1["side2_s"].is_null());  // never reached: NaN as null
  EXPECT_FALSE(b1["side2_on_time"].get<bool>());
  EXPECT_EQ(b1["transfer_message"], "fell off the blade");
  EXPECT_EQ(r["shifts"][0]["tasks"][1]["kind"], "transfer");
  EXPECT_EQ(r["shifts"][0]["tasks"][0]["segments"].size(), 5u);
  const nlohmann::json& t = r["totals"];
  // Both shifts' patties count: the crashed shift's as neither flipped nor served.
  EXPECT_EQ(t["burgers"], 4);
  EXPECT_EQ(t["shifts_ok"], 1);
  EXPECT_EQ(t["flipped"], 2);
  EXPECT_DOUBLE_EQ(t["flipped_pct"].get<double>(), 50.0);
  EXPECT_EQ(t["transferred"], 1);  // the failed transfer is not one
  EXPECT_DOUBLE_EQ(t["transferred_pct"].get<double>(), 25.0);
  // 2 of 4 and 1 of 4 with their Wilson 95 % intervals.
  EXPECT_DOUBLE_EQ(t["intervals"]["flipped"]["rate"].get<double>(), 0.5);
  EXPECT_NEAR(t["intervals"]["flipped"]["lo"].get<double>(), 0.150039, 1e-6);
  EXPECT_NEAR(t["intervals"]["flipped"]["hi"].get<double>(), 0.849961, 1e-6);
  EXPECT_NEAR(t["intervals"]["transferred"]["lo"].get<double>(), 0.045587, 1e-6);
  EXPECT_NEAR(t["intervals"]["transferred"]["hi"].get<double>(), 0.699358, 1e-6);
  EXPECT_EQ(t["side1_error_s"]["within_tolerance"], 1);
  EXPECT_EQ(t["side1_error_s"]["measured"], 2);
  EXPECT_DOUBLE_EQ(t["side1_error_s"]["median_s"].get<double>(), 3.0);  // of +5 and +1
  EXPECT_DOUBLE_EQ(t["side1_error_s"]["max_abs_s"].get<double>(), 5.0);
  EXPECT_EQ(t["side2_error_s"]["within_tolerance"], 1);
  EXPECT_EQ(t["side2_error_s"]["measured"], 1);
  EXPECT_EQ(t["collisions"], 1);
  EXPECT_DOUBLE_EQ(t["planning_s_per_shift"]["max"].get<double>(), 6.5);
  EXPECT_DOUBLE_EQ(t["longest_plan_wait_s"].get<double>(), 1.25);
  EXPECT_EQ(r["scenario"]["service"]["cook_s"], nlohmann::json({90.0, 60.0}));

  const std::string md = ServiceMarkdown(r);
  EXPECT_THAT(md, HasSubstr("| patties flipped | 2/4 (15.0-85.0 %) |"));
  EXPECT_THAT(md, HasSubstr("| patties on the tray | 1/4 (4.6-69.9 %) |"));
  EXPECT_THAT(md, HasSubstr("with its 95 % Wilson score interval in brackets"));
  EXPECT_THAT(md, HasSubstr("| side 1 | 1/4 on time; error median +3.0 s, largest 5.0 s (target 90 s) |"));
  EXPECT_THAT(md, HasSubstr("| 0 | 1 | 0.0 | 95.0 | +5.0 **!** | 60.0 | +0.0 |"));
  EXPECT_THAT(md, HasSubstr("| - | - **!** | yes | no (fell off the blade) | 1 |"));
  EXPECT_THAT(md, HasSubstr("| 2 | **no** |"));
  EXPECT_THAT(md, HasSubstr("shift process died: Segmentation fault"));
  EXPECT_THAT(md, HasSubstr("- shift 0: t=98 s: patties 0 and 1 due at once"));

  const std::string csv = ServiceCsv(r);
  EXPECT_THAT(csv, HasSubstr("0,1,0,0.641,-0.33,0.072,95,5,0,60,0,1,1,1,0,,\n"));
  EXPECT_THAT(csv, HasSubstr("0,2,8,0.75,0.002,0.072,91,1,1,,,0,1,0,1,,fell off the blade\n"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // the header and one row per patty that ran
}

TEST(ServiceTimelineTest, ThePictureHasItsSizeAndTheBarsWhereTheyBelong) {
  const Scenario s = Parse(kService);
  const nlohmann::json r = HandBuiltReport(s);
  const fs::path dir = fs::path(::testing::TempDir()) / "service_timeline_test";
  fs::create_directories(dir);
  const std::string path = (dir / "timeline.png").string();
  std::string error;
  const TimelineLayout L;
  ASSERT_TRUE(WriteTimeline(r, path, &error)) << error;
  const cv::Mat img = cv::imread(path);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, L.width_px);
  EXPECT_EQ(img.rows, TimelineHeightPx(r));
  EXPECT_EQ(img.rows, L.title_px + 2 * (L.panel_head_px + 2 * L.row_px + L.robot_row_px + L.axis_px + L.panel_gap_px));
  // Shift 0's panel: the time axis spans the 200 s shift.
  const int x0 = L.margin_left_px, x1 = L.width_px - L.margin_right_px;
  auto x_at = [&](double t_s) { return x0 + static_cast<int>(std::lround(t_s / 200.0 * (x1 - x0))); };
  const int rows_top = L.title_px + L.panel_head_px;
  auto pixel = [&](double t_s, int y) { return img.at<cv::Vec3b>(y, x_at(t_s)); };
  const cv::Vec3b white(255, 255, 255);
  const int row0 = rows_top + L.row_px / 2, row1 = rows_top + L.row_px + L.row_px / 2;
  // Patty 0, side 1 (orange: red above blue) at 50 s; side 2 (brown) at 130 s; nothing after it ends at 157 s.
  const cv::Vec3b side1 = pixel(50, row0);
  EXPECT_NE(side1, white);
  EXPECT_GT(side1[2], side1[0]);
  const cv::Vec3b side2 = pixel(130, row0);
  EXPECT_NE(side2, white);
  EXPECT_NE(side2, side1);
  EXPECT_EQ(pixel(185, row0), white);
  // Patty 1's second side never ended: hatched (some red, some white) from 101 s to the shift's end.
  int red = 0, blank = 0;
  for (double t = 110; t < 195; t += 0.5) {
    const cv::Vec3b p = pixel(t, row1);
    red += (p[2] > 150 && p[0] < 120) ? 1 : 0;
    blank += p == white ? 1 : 0;
  }
  EXPECT_GT(red, 10);
  EXPECT_GT(blank, 10);
  // Before patty 1 is put down its row is empty.
  EXPECT_EQ(pixel(4, row1), white);
  // The robot's row: the flip (90-100 s) and the transfer (160-175 s) are drawn, the gap between is not.
  const int robot = rows_top + 2 * L.row_px + L.robot_row_px / 2 + 3;
  EXPECT_NE(pixel(91, robot), white);
  EXPECT_NE(pixel(167, robot), white);
  EXPECT_EQ(pixel(130, robot), white);
  EXPECT_NE(pixel(91, robot), pixel(167, robot));  // flip and transfer colours
}

TEST(ServiceTimelineTest, AtMostTenShiftsAreStackedAndTheTitleSaysSo) {
  std::string text = kService;
  text.replace(text.find("shifts: 3"), 9, "shifts: 12");
  const Scenario s = Parse(text);
  const std::vector<trials::ServiceOptions> shifts = DrawShifts(s);
  std::vector<nlohmann::json> records;
  for (int i = 0; i < 12; ++i) records.push_back(ShiftRecord(s, i, shifts[i], HandBuiltShift()));
  const nlohmann::json r = BuildServiceReport(s, records);
  const TimelineLayout L;
  const int panel_px = L.panel_head_px + 2 * L.row_px + L.robot_row_px + L.axis_px + L.panel_gap_px;
  EXPECT_EQ(TimelineHeightPx(r), L.title_px + 10 * panel_px);
  const fs::path dir = fs::path(::testing::TempDir()) / "service_timeline_test";
  fs::create_directories(dir);
  std::string error;
  ASSERT_TRUE(WriteTimeline(r, (dir / "timeline_12.png").string(), &error)) << error;
  const cv::Mat img = cv::imread((dir / "timeline_12.png").string());
  EXPECT_EQ(img.rows, L.title_px + 10 * panel_px);
  // The last panel is drawn like the first: patty 0's side 1 at 50 s.
  const int x = L.margin_left_px + static_cast<int>(std::lround(50.0 / 200 * (L.width_px - L.margin_right_px - L.margin_left_px)));
  const int y = L.title_px + 9 * panel_px + L.panel_head_px + L.row_px / 2;
  EXPECT_EQ(img.at<cv::Vec3b>(y, x), img.at<cv::Vec3b>(y - 9 * panel_px, x));
  EXPECT_NE(img.at<cv::Vec3b>(y, x), cv::Vec3b(255, 255, 255));
}

TEST(RunServiceTest, ABadOutputFolderIsRefusedAndNothingIsWritten) {
  const Scenario s = Parse(kService);
  const fs::path dir = fs::path(::testing::TempDir()) / "service_bad_dir";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A folder that holds a service run.
  std::ofstream(dir / "shifts.jsonl") << "{}\n";
  ServiceRunOptions options;
  options.out_dir = dir.string();
  options.progress = false;
  std::string error;
  EXPECT_EQ(RunService(s, kService, options, &error), 2);
  EXPECT_THAT(error, HasSubstr("shifts.jsonl exists"));
  EXPECT_FALSE(fs::exists(dir / "scenario.json"));
  // A file where the folder should be.
  options.out_dir = (dir / "shifts.jsonl").string();
  EXPECT_EQ(RunService(s, kService, options, &error), 2);
  EXPECT_THAT(error, HasSubstr("is not a folder"));
  // Not a service scenario.
  const Scenario flip = Parse("name: f\nbehavior: flip\nlocations: [[0.75, 0, 0.072]]\n");
  options.out_dir = (dir / "flip").string();
  EXPECT_EQ(RunService(flip, "", options, &error), 2);
  EXPECT_THAT(error, HasSubstr("is not a service scenario"));
  EXPECT_FALSE(fs::exists(dir / "flip"));
  // A folder holding a trial run (spatula run's).
  const fs::path trials = dir / "trials";
  fs::create_directories(trials);
  std::ofstream(trials / "trials.jsonl") << "{\"trial\": 0}\n";
  options.out_dir = trials.string();
  options.resume = true;
  EXPECT_EQ(RunService(s, kService, options, &error), 2);
  EXPECT_THAT(error, HasSubstr("trials.jsonl exists (another kind of run is there)"));
  EXPECT_FALSE(fs::exists(trials / "scenario.json"));
  EXPECT_FALSE(fs::exists(trials / "shifts.jsonl"));
}

}  // namespace
}  // namespace spatula::scenarios
