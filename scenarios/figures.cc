// The README's current figures from run folders and bench files.
#include "scenarios/figures.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/proportion.h"

namespace spatula::scenarios {
namespace {

enum class Kind { kFlip, kService, kBench, kUnknown };

Kind KindOf(const nlohmann::json& j) {
  if (!j.is_object()) return Kind::kUnknown;
  if (j.contains("pickup_and_flip") && j.contains("segments")) return Kind::kBench;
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
  for (const FiguresInput& f : inputs) {
    if (KindOf(f.report) == Kind::kUnknown) out << "\n`" << f.label << "`: not a run report or a bench file\n";
  }
  if (Any(inputs, Kind::kFlip) || Any(inputs, Kind::kService)) {
    out << "\nCounts of trials (or patties) with their 95 % Wilson score interval.\n";
  }
  return out.str();
}

bool ReadFiguresInput(const std::string& path, FiguresInput* out, std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path file = path;
  if (fs::is_directory(file, ec)) {
    file = fs::exists(file / "report.json", ec) ? file / "report.json" : file / "service.json";
    out->label = fs::path(path).lexically_normal().filename().string();
    if (out->label.empty()) out->label = fs::path(path).lexically_normal().parent_path().filename().string();
  } else {
    out->label = file.stem().string();
  }
  std::ifstream in(file);
  if (!in) {
    *error = file.string() + ": cannot read it (a run folder holds report.json or service.json)";
    return false;
  }
  out->report = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (out->report.is_discarded()) {
    *error = file.string() + ": not valid JSON";
    return false;
  }
  return true;
}

bool ReplaceFiguresBlock(const std::string& text, const std::string& table, std::string* out, std::string* error) {
  const std::string begin = std::string(kFiguresBegin) + "\n", end = kFiguresEnd;
  const size_t b = text.find(begin);
  const size_t e = b == std::string::npos ? std::string::npos : text.find(end, b + begin.size());
  if (b == std::string::npos || e == std::string::npos) {
    *error = std::string("no block between a line '") + kFiguresBegin + "' and a line '" + kFiguresEnd + "'";
    return false;
  }
  *out = text.substr(0, b + begin.size()) + table + text.substr(e);
  return true;
}

}  // namespace spatula::scenarios
