#include "scenarios/scenario_values.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "common/utf8.h"

namespace spatula::scenarios {
namespace {

// Values quoted in messages are cut to this many bytes.
constexpr size_t kMaxQuotedBytes = 60;
// Keys longer than this get no "did you mean" (the edit distance is quadratic).
constexpr size_t kMaxSuggestedKeyBytes = 64;

// Levenshtein distance, for "did you mean".
int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

void Throw(const YAML::Node& at, const std::string& field, const std::string& what) {
  const YAML::Mark m = at.Mark();
  throw ScenarioError{m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, field, what};
}

std::string Show(const YAML::Node& node) {
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    const std::string_view quoted = Utf8Prefix(s, kMaxQuotedBytes);
    if (quoted.size() == s.size()) return "'" + s + "'";
    return "'" + std::string(quoted) + "...' (" + std::to_string(s.size()) + " bytes)";
  }
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

std::string UnknownKeyMessage(const std::string& key, const std::vector<std::string>& allowed) {
  std::string best;
  int best_d = 1 << 20;
  for (const std::string& a : allowed) {
    if (key.size() > kMaxSuggestedKeyBytes) break;
    const int d = EditDistance(a, key);
    if (d < best_d) best_d = d, best = a;
  }
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  return "unknown key" + (best_d <= 3 ? " (did you mean '" + best + "'?)" : std::string()) + "; allowed: " + list;
}

void CheckKeys(const YAML::Node& map, const std::string& prefix, const std::vector<std::string>& allowed) {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) Throw(key, prefix.empty() ? "(key)" : prefix, "keys must be plain names");
    const std::string k = key.Scalar();
    if (!seen.insert(k).second) Throw(key, prefix + k, "appears twice");
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      Throw(key, prefix + std::string(Utf8Prefix(k, kMaxQuotedBytes)) + (k.size() > kMaxQuotedBytes ? "..." : ""),
            UnknownKeyMessage(k, allowed));
    }
  }
}

double Number(const YAML::Node& node, const std::string& field, const Quantity& q) {
  const std::string range = RangeText(q);
  if (!node.IsScalar()) Throw(node, field, "expected a number in " + range + ", got " + Show(node));
  const std::string& s = node.Scalar();
  double v = 0;
  if (s == ".nan" || s == ".NaN" || s == ".NAN") {
    v = std::nan("");
  } else if (s == ".inf" || s == "+.inf" || s == ".Inf") {
    v = INFINITY;
  } else if (s == "-.inf" || s == "-.Inf") {
    v = -INFINITY;
  } else {
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size()) {
      Throw(node, field, "expected a number in " + range + ", got " + Show(node));
    }
  }
  std::string why;
  if (!CheckInRange(q, v, &why)) Throw(node, field, why);
  return v;
}

long long Integer(const YAML::Node& node, const std::string& field, const Quantity& q) {
  const std::string range = "an integer in " + RangeText(q);
  if (!node.IsScalar()) Throw(node, field, "expected " + range + ", got " + Show(node));
  const std::string& s = node.Scalar();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno != 0) {
    Throw(node, field, "expected " + range + ", got " + Show(node));
  }
  std::string why;
  if (!CheckInRange(q, static_cast<double>(v), &why)) Throw(node, field, why);
  return v;
}

bool Bool(const YAML::Node& node, const std::string& field) {
  const std::string s = node.IsScalar() ? node.Scalar() : "";
  if (s == "true" || s == "True" || s == "yes") return true;
  if (s == "false" || s == "False" || s == "no") return false;
  Throw(node, field, "expected true or false, got " + Show(node));
}

std::string Text(const YAML::Node& node, const std::string& field, bool multiline) {
  if (!node.IsScalar()) Throw(node, field, "expected text, got " + Show(node));
  const std::string& s = node.Scalar();
  if (FindInvalidUtf8(s) != std::string::npos) Throw(node, field, "is not valid UTF-8 text");
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\t' && !(multiline && c == '\n')) || c == 0x7F) {
      char code[16];
      std::snprintf(code, sizeof code, "U+%04X", c);
      Throw(node, field, std::string("contains the control character ") + code +
                             (multiline ? "" : "; it is one line of text"));
    }
  }
  return s;
}

Range RangeOf(const YAML::Node& node, const std::string& field, const Quantity& q) {
  if (node.IsScalar()) {
    const double v = Number(node, field, q);
    return {v, v};
  }
  if (!node.IsSequence() || node.size() != 2) {
    Throw(node, field, "expected [lo, hi] (or one number) within " + RangeText(q) + ", got " +
                           (node.IsSequence() ? "a list of " + std::to_string(node.size()) : Show(node)));
  }
  Range r{Number(node[0], field + "[0]", q), Number(node[1], field + "[1]", q)};
  if (r.lo > r.hi) {
    Throw(node, field, "[" + node[0].Scalar() + ", " + node[1].Scalar() + "] is inverted; need lo <= hi");
  }
  return r;
}

std::pair<int, int> IntegerRangeOf(const YAML::Node& node, const std::string& field, const Quantity& q) {
  if (!node.IsSequence() || node.size() != 2) {
    const int v = static_cast<int>(Integer(node, field, q));
    return {v, v};
  }
  const std::pair<int, int> r{static_cast<int>(Integer(node[0], field + "[0]", q)),
                              static_cast<int>(Integer(node[1], field + "[1]", q))};
  if (r.first > r.second) {
    Throw(node, field, "[" + node[0].Scalar() + ", " + node[1].Scalar() + "] is inverted; need lo <= hi");
  }
  return r;
}

std::pair<double, double> PairOf(const YAML::Node& node, const std::string& field, const Quantity& q,
                                 const std::string& what) {
  if (!node.IsSequence() || node.size() != 2) {
    Throw(node, field, "expected [" + what + "], two numbers in " + RangeText(q) + ", got " +
                           (node.IsSequence() ? "a list of " + std::to_string(node.size()) : Show(node)));
  }
  return {Number(node[0], field + "[0]", q), Number(node[1], field + "[1]", q)};
}

Eigen::Vector3d Point(const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != 3) Throw(node, field, "expected [x, y, z] in m, got " + Show(node));
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = Number(node[k], field + "." + "xyz"[k], kPointCoordinateM);
  return v;
}

std::vector<Eigen::Vector3d> Points(const YAML::Node& node, const std::string& field, std::vector<int>* lines) {
  if (!node.IsSequence() || node.size() == 0) {
    Throw(node, field, "expected a non-empty list of [x, y, z] in m, got " + Show(node));
  }
  if (node.size() > kMaxScenarioPoints) {
    Throw(node, field, "lists " + std::to_string(node.size()) + " points; allowed: at most " +
                           std::to_string(kMaxScenarioPoints));
  }
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < node.size(); ++i) {
    const YAML::Node p = node[i];
    out.push_back(Point(p, field + "[" + std::to_string(i) + "]"));
    lines->push_back(p.Mark().line + 1);
  }
  return out;
}

}  // namespace spatula::scenarios
