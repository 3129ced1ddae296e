// timeline.png: a Gantt chart of each shift, the patties' cook phases above
// the robot's tasks, drawn with OpenCV.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scenarios/service_runner.h"

namespace spatula::scenarios {
namespace {

// Colours, BGR.
const cv::Scalar kBackground(255, 255, 255);
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGridLine(225, 225, 225);
const cv::Scalar kSide1(60, 170, 240);     // raw side: orange
const cv::Scalar kSide2(30, 80, 150);      // browned side: brown
const cv::Scalar kNotReached(40, 40, 220); // a side that never ended: red hatching
const cv::Scalar kTarget(0, 0, 0);
const cv::Scalar kFlip(200, 120, 40);      // blue
const cv::Scalar kTransfer(80, 160, 60);   // green
const cv::Scalar kPlanning(190, 190, 190);
const cv::Scalar kFailed(30, 30, 220);
const int kFont = cv::FONT_HERSHEY_SIMPLEX;

double Get(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : std::nan("");
}

// Hershey fonts draw ASCII only.
std::string Ascii(const std::string& text) {
  std::string out;
  for (const char c : text) out += (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E) ? '?' : c;
  return out;
}

void Text(cv::Mat* img, const std::string& text, cv::Point at, double scale = 0.45, const cv::Scalar& colour = kInk,
          int thickness = 1) {
  cv::putText(*img, Ascii(text), at, kFont, scale, colour, thickness, cv::LINE_AA);
}

// The last moment a shift's panel shows, s: the longest shift, or what its
// records reach, or (nothing ran) the last patty's put-down and cook times.
double TimeSpanS(const nlohmann::json& report, int panels) {
  const nlohmann::json& service = report["scenario"]["service"];
  double span_s = 0;
  for (const nlohmann::json& b : service["burgers"]) span_s = std::max(span_s, b["at_s"].get<double>());
  span_s += service["cook_s"][0].get<double>() + service["cook_s"][1].get<double>();
  for (int i = 0; i < panels; ++i) {
    const nlohmann::json& sh = report["shifts"][i];
    if (std::isfinite(Get(sh, "shift_s"))) span_s = std::max(span_s, Get(sh, "shift_s"));
    for (const nlohmann::json& task : sh["tasks"]) {
      const double end_s = Get(task, "end_s");
      if (std::isfinite(end_s)) span_s = std::max(span_s, end_s);
    }
  }
  return span_s;
}

// A tick step giving at most about 15 ticks, s.
double TickStepS(double span_s) {
  for (const double step : {1.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 60.0, 120.0, 300.0, 600.0, 1800.0}) {
    if (span_s / step <= 15) return step;
  }
  return 3600;
}

// Shift time to a pixel column.
struct TimeAxis {
  int x0_px, x1_px;
  double span_s;
  int X(double t_s) const {
    const double f = std::clamp(t_s / span_s, 0.0, 1.0);
    return x0_px + static_cast<int>(std::lround(f * (x1_px - x0_px)));
  }
};

// A bar from t0 to t1 in rows [y0, y1); hatched when `hatched` (a side that
// never ended).
void Bar(cv::Mat* img, const TimeAxis& ax, double t0_s, double t1_s, int y0, int y1, const cv::Scalar& colour,
         bool hatched = false) {
  const int x0 = ax.X(t0_s), x1 = std::max(ax.X(t1_s), x0 + 1);
  const cv::Rect r(x0, y0, x1 - x0, y1 - y0);
  if (!hatched) {
    cv::rectangle(*img, r, colour, cv::FILLED);
    return;
  }
  cv::Mat roi = (*img)(r);
  for (int d = -r.height; d < r.width; d += 6) {
    cv::line(roi, cv::Point(d, r.height), cv::Point(d + r.height, 0), colour, 2, cv::LINE_AA);
  }
  cv::rectangle(*img, r, colour, 1);
}

void Legend(cv::Mat* img, int y) {
  int x = 20;
  auto swatch = [&](const char* label, const cv::Scalar& colour, bool hatched, bool outline) {
    const cv::Rect r(x, y - 11, 26, 13);
    if (hatched) {
      cv::Mat roi = (*img)(r);
      for (int d = -r.height; d < r.width; d += 6) cv::line(roi, {d, r.height}, {d + r.height, 0}, colour, 2, cv::LINE_AA);
      cv::rectangle(*img, r, colour, 1);
    } else if (outline) {
      cv::rectangle(*img, r, kFlip, cv::FILLED);
      cv::rectangle(*img, r, colour, 2);
    } else {
      cv::rectangle(*img, r, colour, cv::FILLED);
    }
    Text(img, label, {x + 32, y});
    x += 40 + cv::getTextSize(label, kFont, 0.45, 1, nullptr).width + 20;
  };
  swatch("side 1", kSide1, false, false);
  swatch("side 2", kSide2, false, false);
  swatch("side not ended", kNotReached, true, false);
  cv::line(*img, {x + 12, y - 14}, {x + 12, y + 3}, kTarget, 2);
  Text(img, "cook target", {x + 22, y});
  x += 22 + cv::getTextSize("cook target", kFont, 0.45, 1, nullptr).width + 20;
  swatch("flip", kFlip, false, false);
  swatch("transfer", kTransfer, false, false);
  swatch("planning", kPlanning, false, false);
  swatch("failed task", kFailed, false, true);
}

// Patty `i`'s row of a shift's panel from row `rows_top`: its put-down,
// its sides on the grill against their cook targets, and errors past the
// tolerance. `end_s` is where an unended side stops, shift time, s.
void PattyRow(cv::Mat* img, const nlohmann::json& service, const nlohmann::json& sh, size_t i, const TimeAxis& ax,
              const TimelineLayout& L, int rows_top, double end_s) {
  const double cook1_s = service["cook_s"][0].get<double>(), cook2_s = service["cook_s"][1].get<double>();
  const int y0 = rows_top + static_cast<int>(i) * L.row_px + 3, y1 = y0 + L.row_px - 6;
  const double at_s = service["burgers"][i]["at_s"].get<double>();
  Text(img, fmt::format("b{} @{:g}s", i + 1, at_s), {8, y1 - 2}, 0.42);
  // The put-down moment: a small triangle on the row's baseline.
  const std::vector<cv::Point> mark = {{ax.X(at_s) - 4, y1 + 2}, {ax.X(at_s) + 4, y1 + 2}, {ax.X(at_s), y1 - 5}};
  cv::fillConvexPoly(*img, mark, kInk, cv::LINE_AA);
  const nlohmann::json* b = nullptr;
  for (const nlohmann::json& r : sh["burgers"]) {
    if (r.value("burger", -1) == static_cast<int>(i) + 1) b = &r;
  }
  if (b == nullptr) return;
  const double s1 = Get(*b, "side1_start_s"), e1 = Get(*b, "side1_end_s");
  const double s2 = Get(*b, "side2_start_s"), e2 = Get(*b, "side2_end_s");
  // A side that started and never ended runs, hatched, to the shift's end.
  auto side = [&](double start_s, double stop_s, const cv::Scalar& colour) {
    if (!std::isfinite(start_s)) return;
    const bool ended = std::isfinite(stop_s);
    Bar(img, ax, start_s, ended ? stop_s : end_s, y0, y1, ended ? colour : kNotReached, !ended);
  };
  side(s1, e1, kSide1);
  side(s2, e2, kSide2);
  // The cook targets: where each side should have ended.
  for (const auto& [start_s, cook_s] : {std::pair{s1, cook1_s}, std::pair{s2, cook2_s}}) {
    if (!std::isfinite(start_s)) continue;
    const int x = ax.X(start_s + cook_s);
    cv::line(*img, {x, y0 - 3}, {x, y1 + 2}, kTarget, 2);
  }
  // Errors past the tolerance, at the end of the row's last bar.
  std::string off;
  for (const char* key : {"side1_error_s", "side2_error_s"}) {
    const double err = Get(*b, key);
    if (std::isfinite(err) && std::abs(err) > kCookToleranceS) off += fmt::format(" {:+.1f}s", err);
  }
  const double last_s = std::isfinite(e2) ? e2 : std::isfinite(s2) ? end_s : std::isfinite(e1) ? e1 : end_s;
  if (!off.empty()) Text(img, off, {std::min(ax.X(last_s) + 4, ax.x1_px - 70), y1 - 2}, 0.4, kFailed);
}

// The robot's row of a shift's panel from row `robot_top`: planning (a
// thin grey bar above), then the motion, split into its planned segments.
void RobotRow(cv::Mat* img, const nlohmann::json& sh, const TimeAxis& ax, const TimelineLayout& L, int robot_top) {
  Text(img, "robot", {8, robot_top + L.robot_row_px / 2 + 5}, 0.5);
  for (const nlohmann::json& task : sh["tasks"]) {
    const bool flip = task.value("kind", "") == "flip";
    const double decided_s = Get(task, "decided_s"), ready_s = Get(task, "plan_ready_s");
    const double start_s = Get(task, "start_s"), end = Get(task, "end_s");
    if (std::isfinite(decided_s) && std::isfinite(ready_s)) {
      Bar(img, ax, decided_s, ready_s, robot_top + 2, robot_top + 8, kPlanning);
    }
    if (!std::isfinite(start_s) || !std::isfinite(end)) continue;
    const int y0 = robot_top + 10, y1 = robot_top + L.robot_row_px - 4;
    const cv::Scalar colour = flip ? kFlip : kTransfer;
    Bar(img, ax, start_s, end, y0, y1, colour);
    double t = start_s;
    int k = 0;
    for (const nlohmann::json& seg : task["segments"]) {
      const double d = Get(seg, "duration_s");
      if (!std::isfinite(d)) continue;
      // Alternate segments lighter, a thin line between them.
      if (k++ % 2 == 1) Bar(img, ax, t, std::min(t + d, end), y0 + 3, y1 - 3, colour * 0.5 + cv::Scalar(127, 127, 127));
      t += d;
      if (t < end) cv::line(*img, {ax.X(t), y0}, {ax.X(t), y1}, kBackground, 1);
    }
    if (!task.value("success", false)) {
      const cv::Rect r(ax.X(start_s), y0, std::max(ax.X(end) - ax.X(start_s), 2), y1 - y0);
      cv::rectangle(*img, r, kFailed, 2);
    }
    const std::string label = fmt::format("{}{}", flip ? "F" : "T", task.value("burger", -1));
    if (ax.X(end) - ax.X(start_s) > 22) Text(img, label, {ax.X(start_s) + 3, y1 - 5}, 0.38, kBackground);
  }
}

// One shift's panel from row `top`: heading, a row per patty, the robot's
// row, the time axis.
void Panel(cv::Mat* img, const nlohmann::json& report, const nlohmann::json& sh, const TimeAxis& ax,
           const TimelineLayout& L, int top) {
  const nlohmann::json& service = report["scenario"]["service"];
  const size_t patties = service["burgers"].size();
  std::string head = fmt::format("shift {}  (seed {})", sh.value("shift", -1), sh.value("seed", uint64_t{0}));
  if (sh.value("ok", false)) {
    head += fmt::format(":  flipped {}/{}, on tray {}/{}, busy {:.0f} s of {:.0f} s, planning {:.1f} s, collisions {}",
                        sh.value("flipped", 0), patties, sh.value("transferred", 0), patties, Get(sh, "busy_s"),
                        Get(sh, "shift_s"), Get(sh, "planning_s"), sh.value("collisions", 0));
  } else {
    head += ":  did not run: " + sh.value("message", std::string("?"));
  }
  Text(img, head, {L.margin_left_px - 100, top + 19}, 0.5, sh.value("ok", false) ? kInk : kFailed, 1);
  const int rows_top = top + L.panel_head_px;
  const int robot_top = rows_top + static_cast<int>(patties) * L.row_px;
  const int axis_top = robot_top + L.robot_row_px;
  // Grid lines at the ticks, under the bars.
  const double step_s = TickStepS(ax.span_s);
  for (double t = 0; t <= ax.span_s + 1e-9; t += step_s) {
    cv::line(*img, {ax.X(t), rows_top}, {ax.X(t), axis_top}, kGridLine, 1);
  }
  const double end_s = std::isfinite(Get(sh, "shift_s")) && Get(sh, "shift_s") > 0 ? Get(sh, "shift_s") : ax.span_s;
  for (size_t i = 0; i < patties; ++i) PattyRow(img, service, sh, i, ax, L, rows_top, end_s);
  RobotRow(img, sh, ax, L, robot_top);
  // The time axis.
  cv::line(*img, {ax.x0_px, axis_top}, {ax.x1_px, axis_top}, kInk, 1);
  for (double tick = 0; tick <= ax.span_s + 1e-9; tick += step_s) {
    cv::line(*img, {ax.X(tick), axis_top}, {ax.X(tick), axis_top + 5}, kInk, 1);
    const std::string label = fmt::format("{:g}", tick);
    const int w = cv::getTextSize(label, kFont, 0.4, 1, nullptr).width;
    Text(img, label, {ax.X(tick) - w / 2, axis_top + 18}, 0.4);
  }
  Text(img, "shift time (s)", {ax.x1_px - 100, axis_top + 31}, 0.4);
}

int Panels(const nlohmann::json& report, const TimelineLayout& L) {
  return std::min(static_cast<int>(report["shifts"].size()), L.max_panels);
}

int PanelHeightPx(const nlohmann::json& report, const TimelineLayout& L) {
  const int patties = static_cast<int>(report["scenario"]["service"]["burgers"].size());
  return L.panel_head_px + patties * L.row_px + L.robot_row_px + L.axis_px + L.panel_gap_px;
}

}  // namespace

int TimelineHeightPx(const nlohmann::json& report, const TimelineLayout& L) {
  return L.title_px + std::max(1, Panels(report, L)) * PanelHeightPx(report, L);
}

bool WriteTimeline(const nlohmann::json& report, const std::string& path, std::string* error,
                   const TimelineLayout& L) {
  const int panels = Panels(report, L);
  cv::Mat img(TimelineHeightPx(report, L), L.width_px, CV_8UC3, kBackground);
  const nlohmann::json& sc = report["scenario"];
  const nlohmann::json& service = sc["service"];
  std::string title = fmt::format("Grill service '{}': {} patties, cook {:g} s + {:g} s", sc.value("name", ""),
                                  service["burgers"].size(), service["cook_s"][0].get<double>(),
                                  service["cook_s"][1].get<double>());
  if (static_cast<int>(report["shifts"].size()) > panels) {
    title += fmt::format("  (first {} of {} shifts)", panels, report["shifts"].size());
  }
  Text(&img, title, {20, 24}, 0.65, kInk, 2);
  Legend(&img, 50);
  const TimeAxis ax{L.margin_left_px, L.width_px - L.margin_right_px, TimeSpanS(report, panels)};
  for (int i = 0; i < panels; ++i) {
    Panel(&img, report, report["shifts"][i], ax, L, L.title_px + i * PanelHeightPx(report, L));
  }
  if (panels == 0) Text(&img, "no shift finished", {L.margin_left_px, L.title_px + 40}, 0.6, kFailed);
  try {
    if (cv::imwrite(path, img)) return true;
    *error = "cannot write " + path;
  } catch (const cv::Exception& e) {
    *error = "cannot write " + path + ": " + e.what();
  }
  return false;
}

}  // namespace spatula::scenarios
