// RunSweep: a scenario's sweep cells, each an ordinary run folder through
// RunScenario, and the sweep's reports from the cells' report.json.
#include "scenarios/expectations.h"
#include "scenarios/sweep.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/markdown_table.h"
#include "common/proportion.h"
#include "scenarios/html_report.h"
#include "scenarios/json_file.h"
#include "scenarios/run_log.h"
#include "scenarios/scenario_schema.h"
#include "scenarios/shard.h"
#include "scenarios/sweep_crossings.h"
#include "trials/plots.h"

namespace spatula::scenarios {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// "a,[b, c],d" split at the commas outside brackets: "a", "[b, c]", "d".
std::vector<std::string> SplitLevels(const std::string& text) {
  std::vector<std::string> out(1);
  int depth = 0;
  for (const char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// The stages a cell's report.json totals count, each with its count of tries.
struct Stage {
  const char* name;
  const char* successes;
  const char* trials;
};
constexpr Stage kFlipStages[] = {
    {"scoop", "scoop", "trials"}, {"pickup", "pickup", "trials"}, {"flip", "flip", "trials"},
    {"flip_paper", "flip_paper", "trials"}};
constexpr Stage kTranslateStages[] = {{"legs", "legs_passed", "legs"}};

std::vector<Stage> StagesOf(const Scenario& s) {
  if (s.behavior == Behavior::kTranslate) return {std::begin(kTranslateStages), std::end(kTranslateStages)};
  return {std::begin(kFlipStages), std::end(kFlipStages)};
}

// What sweep_spec.json records: the fields, their levels, the cells and the
// base scenario's fingerprint. --resume finishes only the same sweep.
Json SweepSpec(const Scenario& base, const std::vector<SweepCell>& cells) {
  Json fields = Json::array(), levels = Json::array(), dirs = Json::array();
  for (const SweepAxis& a : base.sweep) {
    fields.push_back(a.path);
    levels.push_back(a.levels);
  }
  for (const SweepCell& c : cells) dirs.push_back({{"dir", c.dir_name}, {"levels", c.levels}});
  Scenario plain = base;
  plain.sweep.clear();
  return {{"scenario", base.name},
          {"base_fingerprint", ScenarioFingerprint(plain)},
          {"fields", fields},
          {"levels", levels},
          {"cells", dirs}};
}

// Why DIR cannot take this sweep (empty: it can). A new or empty DIR takes
// any; one holding a sweep only the same sweep with --resume.
std::string DirRefusal(const fs::path& dir, const Json& spec, bool resume) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return "";
  if (!fs::is_directory(dir, ec)) return dir.string() + " exists and is not a folder; choose another --out";
  const fs::path spec_path = dir / kSweepSpecName;
  if (!fs::exists(spec_path, ec)) {
    if (fs::is_empty(dir, ec)) return "";
    return dir.string() + " is not empty and holds no sweep (no " + kSweepSpecName + "); choose another --out";
  }
  if (!resume) return spec_path.string() + " exists: pass --resume to finish that sweep, or choose another --out";
  std::ifstream in(spec_path);
  const Json recorded = Json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (recorded != spec) {
    return "--resume: " + spec_path.string() +
           " is from another sweep (other fields, levels or scenario); choose another --out";
  }
  return "";
}

// "3/10 0.30 [0.11, 0.60]": a stage of a cell as sweep.md shows it.
std::string StageCell(const Json& p) {
  if (p["trials"].get<int>() == 0) return "-";
  return fmt::format("{}/{} {:.2f} [{:.2f}, {:.2f}]", p["successes"].get<int>(), p["trials"].get<int>(),
                     p["rate"].get<double>(), p["lo"].get<double>(), p["hi"].get<double>());
}

// sweep.md's "where success crosses" table: per stage (and level of the
// first field, for two), where the rate falls below 90 % and 50 %.
std::string CrossingsMarkdown(const Json& r) {
  const std::vector<SweepCrossing> crossings = SweepCrossings(r);
  const std::vector<double>& thresholds = SweepCrossingThresholds();
  if (crossings.empty() || crossings.size() % thresholds.size() != 0) return "";
  const std::string along = "`" + r["fields"].back().get<std::string>() + "`";
  std::vector<std::string> header;
  if (r["fields"].size() == 2) header.push_back("`" + r["fields"][0].get<std::string>() + "`");
  header.push_back("stage");
  for (const double t : thresholds) header.push_back(fmt::format("{:g} %", t * 100));
  MarkdownTable table(header);
  // SweepCrossings gives each row's stage once per threshold, in order.
  for (size_t k = 0; k < crossings.size(); k += thresholds.size()) {
    std::vector<std::string> row = crossings[k].fixed_levels;
    row.push_back(crossings[k].stage);
    for (size_t t = 0; t < thresholds.size(); ++t) row.push_back(SweepCrossingText(crossings[k + t]));
    table.Row(row);
  }
  return "Where each stage's rate (the point estimate) first falls below 90 % and 50 % along " + along +
         ", between two levels; \"about\" is where the straight line between their rates crosses:\n\n" +
         table.text();
}

// sweep.json, .csv, .md and .png into `dir`. The exit status.
int WriteSweepReports(const fs::path& dir, const Json& report, std::string* error) {
  if (!WriteFileAtomically((dir / "sweep.json").string(), report.dump(2, ' ', false, kReplaceInvalidUtf8) + "\n",
                           error) ||
      !WriteFileAtomically((dir / "sweep.csv").string(), SweepCsv(report), error) ||
      !WriteFileAtomically((dir / "sweep.md").string(), SweepMarkdown(report), error)) {
    return 1;
  }
  // A missing plotter costs the picture only.
  std::string plot_error;
  if (!trials::RunPlotScript("plot_sweep.py", {(dir / "sweep.json").string(), (dir / "sweep.png").string()},
                             &plot_error)) {
    std::fprintf(stderr, "spatula sweep: no sweep.png: %s\n", plot_error.c_str());
  }
  // The page: the sweep's table and plot, a link to each cell's own page.
  SummaryPage page;
  page.title = "Sweep " + report.value("scenario", std::string());
  page.markdown = SweepMarkdown(report);
  page.images = {"sweep.png"};
  for (const Json& c : report.value("cells", Json::array())) {
    page.links.push_back({c.value("dir", std::string()) + ": " + c.value("levels", Json::array()).dump(),
                          c.value("dir", std::string()) + "/" + kHtmlReportName});
  }
  page.report = report;
  return WriteSummaryHtmlReport(dir.string(), page, error) ? 0 : 1;
}

}  // namespace

bool AddVaryFlag(const std::string& flag, Scenario* scenario, std::string* error) {
  const size_t eq = flag.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == flag.size()) {
    *error = "--vary '" + flag + "': expected FIELD=LEVEL,LEVEL,... (e.g. realism.control_delay_steps=0,2,4)";
    return false;
  }
  SweepAxis axis;
  axis.path = flag.substr(0, eq);
  for (const std::string& level : SplitLevels(flag.substr(eq + 1))) {
    Scenario probe = *scenario;
    std::string why;
    if (!SetScenarioFieldFromText(&probe, axis.path, level, &why)) {
      *error = "--vary " + why;
      return false;
    }
    axis.levels.push_back(level);
  }
  std::vector<SweepAxis> sweep = scenario->sweep;
  auto same = std::find_if(sweep.begin(), sweep.end(), [&](const SweepAxis& a) { return a.path == axis.path; });
  if (same != sweep.end()) {
    *same = axis;
  } else {
    sweep.push_back(axis);
  }
  if (sweep.size() > kMaxSweepAxes) {
    std::string fields;
    for (const SweepAxis& a : sweep) fields += (fields.empty() ? "" : ", ") + a.path;
    *error = "--vary " + axis.path + ": a sweep varies at most " + std::to_string(kMaxSweepAxes) +
             " fields, and this one would vary " + std::to_string(sweep.size()) + " (" + fields + ")";
    return false;
  }
  scenario->sweep = std::move(sweep);
  return true;
}

bool SweepCells(const Scenario& base, std::vector<SweepCell>* cells, std::string* error) {
  cells->clear();
  if (base.sweep.empty() || base.sweep.size() > kMaxSweepAxes) {
    *error = base.file + ": a sweep varies 1 or " + std::to_string(kMaxSweepAxes) +
             " fields; add sweep: {vary: {FIELD: [level, ...]}} or pass --vary FIELD=LEVEL,...";
    return false;
  }
  // Every combination, the first field's levels outermost.
  size_t count = 1;
  for (const SweepAxis& a : base.sweep) count *= a.levels.size();
  for (size_t k = 0; k < count; ++k) {
    SweepCell cell;
    cell.index = static_cast<int>(k);
    cell.dir_name = fmt::format("cell_{:02d}", k);
    cell.scenario = base;
    cell.scenario.sweep.clear();
    size_t rest = k;
    std::vector<size_t> at(base.sweep.size());
    for (size_t a = base.sweep.size(); a-- > 0;) {
      at[a] = rest % base.sweep[a].levels.size();
      rest /= base.sweep[a].levels.size();
    }
    for (size_t a = 0; a < base.sweep.size(); ++a) {
      const std::string& level = base.sweep[a].levels[at[a]];
      if (!SetScenarioFieldFromText(&cell.scenario, base.sweep[a].path, level, error)) return false;
      cell.levels.push_back(level);
    }
    cells->push_back(std::move(cell));
  }
  return true;
}

int RunSweep(const Scenario& base, const std::string& scenario_text, const RunOptions& options,
             std::string* error) {
  error->clear();
  if (!options.IsValid(error)) return 2;
  std::vector<SweepCell> cells;
  if (!SweepCells(base, &cells, error)) return 2;
  const fs::path dir(options.out_dir);
  const Json spec = SweepSpec(base, cells);
  *error = DirRefusal(dir, spec, options.resume);
  if (!error->empty()) return 2;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    *error = dir.string() + ": cannot make the folder: " + ec.message();
    return 1;
  }
  if (!WriteFileAtomically((dir / kSweepSpecName).string(), spec.dump(2) + "\n", error)) return 1;
  if (!options.shard.whole() &&
      !WriteFileAtomically((dir / kShardFileName).string(), ShardJson(options.shard, 0).dump(2) + "\n", error)) {
    return 1;
  }

  // Each cell an ordinary run; --resume finishes the cells' logs. A shard
  // takes its share by the run-wide index cell * trials + trial.
  for (const SweepCell& cell : cells) {
    if (options.progress) {
      std::string what;
      for (size_t a = 0; a < cell.levels.size(); ++a) {
        what += (a ? ", " : "") + base.sweep[a].path + " = " + cell.levels[a];
      }
      std::fprintf(stderr, "spatula sweep: %s (%d of %zu): %s\n", cell.dir_name.c_str(), cell.index + 1,
                   cells.size(), what.c_str());
    }
    RunOptions run = options;
    run.out_dir = (dir / cell.dir_name).string();
    run.shard_first_global_index = SweepCellFirstIndex(cell);
    if (const int status = RunScenario(cell.scenario, scenario_text, run, error); status != 0) {
      *error = cell.dir_name + ": " + *error;
      return status == 2 ? 2 : 1;
    }
  }
  return WriteSweepFolderReports(base, cells, dir.string(), error);
}

long long SweepCellFirstIndex(const SweepCell& cell) {
  return static_cast<long long>(cell.index) * NumTrials(cell.scenario);
}

int WriteSweepFolderReports(const Scenario& base, const std::vector<SweepCell>& cells, const std::string& dir_name,
                            std::string* error) {
  const fs::path dir(dir_name);
  std::vector<Json> reports;
  for (const SweepCell& cell : cells) {
    Json report;
    if (!ReadJsonFile(dir / cell.dir_name / "report.json", &report, error)) return 1;
    if (!report.is_object()) {
      *error = (dir / cell.dir_name / "report.json").string() + ": cannot read the cell's report";
      return 1;
    }
    reports.push_back(std::move(report));
  }
  return WriteSweepReports(dir, BuildSweepReport(base, cells, reports), error);
}

bool ReadSweepBase(const std::string& dir_name, Scenario* base, std::string* error) {
  const fs::path dir(dir_name);
  Json spec, meta;
  if (!ReadJsonFile(dir / kSweepSpecName, &spec, error)) return false;
  const std::string first = spec.value("cells", Json::array()).empty()
                                ? std::string()
                                : spec["cells"][0].value("dir", std::string());
  if (first.empty() || !ReadJsonFile(dir / first / "scenario.json", &meta, error)) {
    if (error->empty()) *error = (dir / kSweepSpecName).string() + " names no cell";
    return false;
  }
  std::optional<Scenario> parsed =
      ParseScenario(meta.value("text", std::string()), meta.value("file", std::string()), error);
  if (!parsed) return false;
  parsed->sweep.clear();
  const Json fields = spec.value("fields", Json::array()), levels = spec.value("levels", Json::array());
  for (size_t a = 0; a < fields.size() && a < levels.size(); ++a) {
    parsed->sweep.push_back({fields[a].get<std::string>(), levels[a].get<std::vector<std::string>>()});
  }
  std::vector<SweepCell> cells;
  if (!SweepCells(*parsed, &cells, error)) return false;
  if (SweepSpec(*parsed, cells) != spec) {
    *error = (dir / kSweepSpecName).string() + " is not the sweep of its cells' scenario (another version of it?)";
    return false;
  }
  *base = std::move(*parsed);
  return true;
}

Json BuildSweepReport(const Scenario& base, const std::vector<SweepCell>& cells, const std::vector<Json>& reports) {
  Scenario plain = base;
  plain.sweep.clear();
  Json r;
  r["scenario"] = base.name;
  r["file"] = base.file;
  r["behavior"] = BehaviorName(base.behavior);
  r["seed"] = base.seed;
  r["base_fingerprint"] = ScenarioFingerprint(plain);
  r["interval"] = "Wilson score, 95 %";
  r["common_random_numbers"] = true;
  r["fields"] = Json::array();
  r["levels"] = Json::array();
  for (const SweepAxis& a : base.sweep) {
    r["fields"].push_back(a.path);
    r["levels"].push_back(a.levels);
  }
  r["stages"] = Json::array();
  for (const Stage& st : StagesOf(base)) r["stages"].push_back(st.name);
  r["cells"] = Json::array();
  for (size_t k = 0; k < cells.size(); ++k) {
    const Json& totals = reports[k].contains("totals") ? reports[k]["totals"] : Json::object();
    Json c = {{"cell", cells[k].index}, {"dir", cells[k].dir_name}, {"levels", cells[k].levels}};
    c["trials"] = totals.value("trials", 0);
    for (const Stage& st : StagesOf(base)) {
      const Proportion p = WilsonInterval(totals.value(st.successes, 0), totals.value(st.trials, 0));
      c["stages"][st.name] = {
          {"successes", p.successes}, {"trials", p.trials}, {"rate", p.rate}, {"lo", p.lo}, {"hi", p.hi}};
    }
    // The cell's expectations (its report's verdicts), by name of those that fail.
    c["expectations"] = reports[k].value("expectations", Json::array()).size();
    c["expectations_failed"] = Json::array();
    for (const Json& v : FailedExpectations(reports[k])) c["expectations_failed"].push_back(v.value("name", ""));
    r["cells"].push_back(c);
  }
  r["crossings"] = SweepCrossingsToJson(SweepCrossings(r));
  return r;
}

std::string SweepMarkdown(const Json& r) {
  std::ostringstream md;
  md << "# Sweep: " << r["scenario"].get<std::string>() << "\n\n";
  std::vector<std::string> header;
  for (const Json& f : r["fields"]) header.push_back("`" + f.get<std::string>() + "`");
  header.push_back("trials");
  for (const Json& st : r["stages"]) header.push_back(st.get<std::string>());
  const bool expects = !r["cells"].empty() && r["cells"][0].value("expectations", 0) > 0;
  if (expects) header.push_back("expectations");
  MarkdownTable table(header);
  for (const Json& c : r["cells"]) {
    std::vector<std::string> row;
    for (const Json& level : c["levels"]) row.push_back(level.get<std::string>());
    row.push_back(std::to_string(c["trials"].get<int>()));
    for (const Json& st : r["stages"]) row.push_back(StageCell(c["stages"][st.get<std::string>()]));
    if (expects) {
      const size_t failed = c["expectations_failed"].size();
      row.push_back(failed == 0 ? "hold" : fmt::format("**{} of {} fail**", failed, c.value("expectations", 0)));
    }
    table.Row(row);
  }
  md << table.text() << "\n" << CrossingsMarkdown(r) << "\n"
     << "Each stage is successes/trials, the rate and its Wilson score 95 % interval; a stage counts only after "
        "the one before it, as in report.md. The levels share their draws trial by trial (common random "
        "numbers): trial i sees the same placement, perturbations and realism draw at every level, so a "
        "difference between levels is the varied field's, not the draws'. Each cell's trials and reports are in "
        "its run folder (sweep.csv: `dir`).\n";
  if (expects) {
    md << "\nThe scenario's `expect:` is judged in every cell (each cell's report.json: `expectations`); a sweep "
          "exits 0 whatever they say unless run with `--gate`.\n";
  }
  return md.str();
}

std::string SweepCsv(const Json& r) {
  std::vector<std::string> header = {"cell", "dir"};
  for (const Json& f : r["fields"]) header.push_back(f.get<std::string>());
  header.push_back("trials");
  for (const Json& st : r["stages"]) {
    const std::string s = st.get<std::string>();
    for (const char* part : {"", "_rate", "_lo", "_hi"}) header.push_back(s + part);
  }
  CsvWriter csv(header);
  for (const Json& c : r["cells"]) {
    std::vector<std::string> row = {std::to_string(c["cell"].get<int>()), c["dir"].get<std::string>()};
    for (const Json& level : c["levels"]) row.push_back(level.get<std::string>());
    row.push_back(std::to_string(c["trials"].get<int>()));
    for (const Json& st : r["stages"]) {
      const Json& p = c["stages"][st.get<std::string>()];
      row.push_back(std::to_string(p["successes"].get<int>()));
      for (const char* key : {"rate", "lo", "hi"}) {
        row.push_back(p[key].is_number() ? CsvNumber(p[key].get<double>()) : std::string());
      }
    }
    csv.Row(row);
  }
  return csv.text();
}

}  // namespace spatula::scenarios
