// Reading one value of a scenario file, with the message a person needs
// when it is wrong: the field, what was there and what is allowed. Used by
// the scenario parser and its schema table only (not a public header of
// the library).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "common/quantities.h"
#include "scenarios/scenario.h"

namespace spatula::scenarios {

/// A problem with a scenario: where, which field, what. Thrown by the
/// readers below and caught at the parser's boundary (ParseScenario,
/// SetScenarioField), which formats it.
struct ScenarioError {
  int line = 0, column = 0;  ///< 1-based; 0 = not known (reported at the file's start)
  std::string field, what;
};

/// Throws ScenarioError at `at`'s position.
[[noreturn]] void Throw(const YAML::Node& at, const std::string& field, const std::string& what);

/// The node as a message quotes it: 'text' (cut to a few dozen bytes), "a
/// list", "a mapping" or "nothing".
std::string Show(const YAML::Node& node);

/// "unknown key (did you mean 'NEAREST'?); allowed: A, B, ...", the
/// suggestion when one of `allowed` is within three edits of `key`.
std::string UnknownKeyMessage(const std::string& key, const std::vector<std::string>& allowed);
/// Every key of `map` is a plain name, appears once and is one of
/// `allowed`; otherwise throws naming the key as `prefix` + key, with the
/// nearest allowed key ("did you mean") and the allowed list.
void CheckKeys(const YAML::Node& map, const std::string& prefix, const std::vector<std::string>& allowed);

/// A number within `q`'s range (YAML's .nan and .inf read, then refused).
double Number(const YAML::Node& node, const std::string& field, const Quantity& q);
/// An integer within `q`'s range.
long long Integer(const YAML::Node& node, const std::string& field, const Quantity& q);
/// true/True/yes or false/False/no.
bool Bool(const YAML::Node& node, const std::string& field);
/// Text on one line (or, with `multiline`, several), valid UTF-8, without
/// control characters (a quoted escape such as "\x1b" would make one).
std::string Text(const YAML::Node& node, const std::string& field, bool multiline = false);
/// A number (a fixed value) or [lo, hi], both within `q`'s range, lo <= hi.
Range RangeOf(const YAML::Node& node, const std::string& field, const Quantity& q);
/// An integer or [lo, hi] of integers within `q`'s range, lo <= hi.
std::pair<int, int> IntegerRangeOf(const YAML::Node& node, const std::string& field, const Quantity& q);
/// Two numbers [first, second] within `q`'s range; `what` names them in
/// the message ("first side, second side").
std::pair<double, double> PairOf(const YAML::Node& node, const std::string& field, const Quantity& q,
                                 const std::string& what);
/// One [x, y, z] in m, world, each coordinate within kPointCoordinateM.
Eigen::Vector3d Point(const YAML::Node& node, const std::string& field);
/// A non-empty list of at most kMaxScenarioPoints [x, y, z]; the 1-based
/// line of each is appended to `*lines`.
std::vector<Eigen::Vector3d> Points(const YAML::Node& node, const std::string& field, std::vector<int>* lines);

/// Lists of points longer than this are refused: every location is checked
/// for reach (every waypoint by inverse kinematics) before a run starts.
inline constexpr size_t kMaxScenarioPoints = 1000;

}  // namespace spatula::scenarios
