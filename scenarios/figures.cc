// The README's current figures from run folders and bench files.
#include "scenarios/figures.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/proportion.h"
#include "scenarios/json_file.h"
#include "scenarios/sweep_crossings.h"

namespace spatula::scenarios {
namespace {

enum class Kind { kFlip, kService, kBench, kSweep, kUnknown };

Kind KindOf(const nlohmann::json& j) {
  if (!j.is_object()) return Kind::kUnknown;
  if (j.contains("pickup_and_flip") && j.contains("segments")) return Kind::kBench;
  if (j.contains("fields") && j.contains("levels") && j.contains("cells") && j.contains("stages")) {
    return Kind::kSweep;
  }
  const nlohmann::json& t = j.value("totals", nlohmann::json());
  if (!t.is_object()) return Kind::kUnknown;
  if (t.contains("burgers") && t.contains("flipped")) return Kind::kService;
  if (t.contains("trials") && t.contains("flip")) return Kind::kFlip;
  return Kind::kUnknown;
}

int Int(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<int>() : 0;
}

// "99/100 (94.6-99.8 %)": the count and its 95 % Wilson interval.
std::string Rate(int k, int n) { return RateWithInterval(k, n); }

// A number under `path` (keys), or NaN.
double Number(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* at = &j;
  for (const char* key : path) {
    if (!at->is_object() || !at->contains(key)) return std::nan("");
    at = &(*at)[key];
  }
  return at->is_number() ? at->get<double>() : std::nan("");
}

std::string Seconds(double s) { return std::isfinite(s) ? fmt::format("{:.3f} s", s) : "-"; }

void FlipTable(const std::vector<FiguresInput>& in, std::ostringstream* out) {
  *out << "| run | trials | scoop | pickup | flip | planning per trial, median |\n"
       << "|---|---|---|---|---|---|\n";
  for (const FiguresInput& f : in) {
    if (KindOf(f.report) != Kind::kFlip) continue;
    const nlohmann::json& t = f.report["totals"];
    const int n = Int(t, "trials");
    *out << "| `" << f.label << "` | " << n << " | " << Rate(Int(t, "scoop"), n) << " | "
         << Rate(Int(t, "pickup"), n) << " | " << Rate(Int(t, "flip"), n) << " | "
         << Seconds(Number(f.report, {"planning_time_s", "per_trial", "median"})) << " |\n";
  }
}

void ServiceTable(const std::vector<FiguresInput>& in, std::ostringstream* out) {
  *out << "| run | shifts | patties | flipped | on the tray | collisions | longest wait for a plan |\n"
       << "|---|---|---|---|---|---|---|\n";
  for (const FiguresInput& f : in) {
    if (KindOf(f.report) != Kind::kService) continue;
    const nlohmann::json& t = f.report["totals"];
    const int n = Int(t, "burgers");
    *out << "| `" << f.label << "` | " << Int(t, "shifts") << " | " << n << " | " << Rate(Int(t, "flipped"), n)
         << " | " << Rate(Int(t, "transferred"), n) << " | " << Int(t, "collisions") << " | "
         << Seconds(Number(t, {"longest_plan_wait_s"})) << " |\n";
  }
}

void BenchTable(const std::vector<FiguresInput>& in, std::ostringstream* out) {
  *out << "| bench | plans | converged | cold, median | warm, median | baseline, median | default / baseline |\n"
       << "|---|---|---|---|---|---|---|\n";
  for (const FiguresInput& f : in) {
    if (KindOf(f.report) != Kind::kBench) continue;
    const nlohmann::json& j = f.report;
    const int n = Int(j["pickup_and_flip"], "runs");
    const double ratio = Number(j, {"baseline", "default_over_baseline_median"});
    *out << "| `" << f.label << "` | " << n << " | " << Rate(Int(j["pickup_and_flip"], "converged"), n) << " | "
         << Seconds(Number(j, {"pickup_and_flip", "solve_time_s", "median"})) << " | "
         << Seconds(Number(j, {"warm_from_library", "pickup_and_flip", "solve_time_s", "median"})) << " | "
         << Seconds(Number(j, {"baseline", "pickup_and_flip", "solve_time_s", "median"})) << " | "
         << (std::isfinite(ratio) ? fmt::format("{:.2f}x", ratio) : "-") << " |\n";
  }
}

// The stage a sweep's summary row follows: the chained flip when the sweep
// has one, else its last stage.
std::string SummaryStage(const nlohmann::json& sweep) {
  std::string stage;
  for (const nlohmann::json& s : sweep["stages"]) {
    if (!s.is_string()) continue;
    if (s == "flip") return "flip";
    stage = s.get<std::string>();
  }
  return stage;
}

// The summary stage's rate at the first and last cell of a row.
std::string CellRate(const nlohmann::json& sweep, size_t cell, const std::string& stage) {
  if (cell >= sweep["cells"].size()) return "-";
  const nlohmann::json& p = sweep["cells"][cell]["stages"][stage];
  return Rate(Int(p, "successes"), Int(p, "trials"));
}

void SweepTable(const std::vector<FiguresInput>& in, std::ostringstream* out) {
  *out << "| sweep | varied | stage | first level | last level | 90 % | 50 % |\n"
       << "|---|---|---|---|---|---|---|\n";
  for (const FiguresInput& f : in) {
    if (KindOf(f.report) != Kind::kSweep) continue;
    const nlohmann::json& r = f.report;
    const std::string stage = SummaryStage(r);
    const size_t inner = r["levels"].back().size();
    std::vector<SweepCrossing> at90, at50;
    for (const SweepCrossing& c : SweepCrossings(r)) {
      if (c.stage == stage) (c.threshold == 0.9 ? at90 : at50).push_back(c);
    }
    for (size_t row = 0; row < at90.size() && row < at50.size(); ++row) {
      std::string varied = "`" + r["fields"].back().get<std::string>() + "` " +
                           r["levels"].back().front().get<std::string>() + "-" +
                           r["levels"].back().back().get<std::string>();
      if (!at90[row].fixed_levels.empty()) {
        varied += " at `" + r["fields"][0].get<std::string>() + "` = " + at90[row].fixed_levels[0];
      }
      const size_t first = row * inner;
      *out << "| `" << f.label << "` | " << varied << " | " << stage << " | " << CellRate(r, first, stage) << " | "
           << CellRate(r, first + inner - 1, stage) << " | " << SweepCrossingText(at90[row]) << " | "
           << SweepCrossingText(at50[row]) << " |\n";
    }
  }
}

bool Any(const std::vector<FiguresInput>& in, Kind kind) {
  for (const FiguresInput& f : in) {
    if (KindOf(f.report) == kind) return true;
  }
  return false;
}

}  // namespace

std::string FiguresMarkdown(const std::vector<FiguresInput>& inputs) {
  std::ostringstream out;
  bool first = true;
  const auto table = [&](Kind kind, void (*write)(const std::vector<FiguresInput>&, std::ostringstream*)) {
    if (!Any(inputs, kind)) return;
    if (!first) out << "\n";
    first = false;
    write(inputs, &out);
  };
  table(Kind::kFlip, FlipTable);
  table(Kind::kService, ServiceTable);
  table(Kind::kBench, BenchTable);
  table(Kind::kSweep, SweepTable);
  for (const FiguresInput& f : inputs) {
    if (KindOf(f.report) == Kind::kUnknown) out << "\n`" << f.label << "`: not a run report or a bench file\n";
  }
  if (Any(inputs, Kind::kFlip) || Any(inputs, Kind::kService) || Any(inputs, Kind::kSweep)) {
    out << "\nCounts of trials (or patties) with their 95 % Wilson score interval.\n";
  }
  if (Any(inputs, Kind::kSweep)) {
    out << "A sweep's 90 % and 50 % columns say between which levels the stage's rate (the point estimate) "
           "first falls below that, and where the straight line between the two rates crosses it; the levels "
           "share their draws trial by trial.\n";
  }
  return out.str();
}

bool ReadFiguresInput(const std::string& path, FiguresInput* out, std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path file = path;
  if (fs::is_directory(file, ec)) {
    file = fs::exists(file / "report.json", ec)    ? file / "report.json"
           : fs::exists(file / "service.json", ec) ? file / "service.json"
                                                   : file / "sweep.json";
    out->label = fs::path(path).lexically_normal().filename().string();
    if (out->label.empty()) out->label = fs::path(path).lexically_normal().parent_path().filename().string();
  } else {
    out->label = file.stem().string();
  }
  if (!ReadJsonFile(file, &out->report, error)) {
    *error += " (a run folder holds report.json or service.json, a sweep folder sweep.json)";
    return false;
  }
  return true;
}

bool ReplaceFiguresBlock(const std::string& text, const std::string& table, std::string* out, std::string* error,
                         const std::string& block) {
  const std::string begin = "<!-- " + block + ":begin -->\n", end = "<!-- " + block + ":end -->";
  const size_t b = text.find(begin);
  const size_t e = b == std::string::npos ? std::string::npos : text.find(end, b + begin.size());
  if (b == std::string::npos || e == std::string::npos) {
    *error = "no block between a line '" + begin.substr(0, begin.size() - 1) + "' and a line '" + end + "'";
    return false;
  }
  *out = text.substr(0, b + begin.size()) + table + text.substr(e);
  return true;
}

}  // namespace spatula::scenarios
