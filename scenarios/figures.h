#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spatula::scenarios {

/// The README's "current figures": one Markdown table made from finished
/// runs' reports, so that no figure is typed by hand.
///
/// A run is a folder `spatula run` left (its report.json: flip or
/// translate) or `spatula service` left (service.json); a sweep is a folder
/// `spatula sweep` left (sweep.json); a bench is the JSON
/// `spatula bench --out` wrote. Every rate is printed with its 95 % Wilson
/// interval (common/proportion.h).
struct FiguresInput {
  std::string label;     ///< the row's name (the run folder's last component)
  nlohmann::json report;  ///< report.json, service.json or bench.json's content
};

/// The table's Markdown: a flip table (scoop, pickup, flip with intervals,
/// planning time per trial), a service table, a bench table and a sweep
/// table (where each sweep's flips cross 90 % and 50 %), each only
/// when some input is of its kind. Inputs of an unknown kind are named in a
/// line under the tables.
std::string FiguresMarkdown(const std::vector<FiguresInput>& inputs);

/// Reads `dir`/report.json, `dir`/service.json or `dir`/sweep.json, or `path` itself when it is
/// a JSON file (a bench). False with a message naming the path.
bool ReadFiguresInput(const std::string& path, FiguresInput* out, std::string* error);

/// The README's block between the lines `<!-- BLOCK:begin -->` and
/// `<!-- BLOCK:end -->` (BLOCK = `block`, "figures" by default): `text` with
/// what lies between them replaced by `table`. False with a message when the
/// markers are missing or out of order; `text` is then unchanged.
bool ReplaceFiguresBlock(const std::string& text, const std::string& table, std::string* out, std::string* error,
                         const std::string& block = "figures");

inline constexpr const char* kFiguresBegin = "<!-- figures:begin -->";
inline constexpr const char* kFiguresEnd = "<!-- figures:end -->";

}  // namespace spatula::scenarios
