// Seeded mutations of a scenario file's text, for fuzzing the parser: the
// kinds of damage a file gets from editors, copy and paste, other encodings,
// truncated downloads and people probing the tool.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace spatula::scenarios::fuzzing {

/// How large the inserted long strings and nestings may grow (a quick test
/// keeps them small; the parser's own limits are tested past them).
struct MutatorLimits {
  size_t max_string_bytes = 1200000;  ///< past the parser's file-size limit
  size_t max_depth = 20000;           ///< past yaml-cpp's nesting limit
};

/// Mutates scenario texts; the same seed gives the same mutants.
class ScenarioMutator {
 public:
  explicit ScenarioMutator(uint64_t seed, MutatorLimits limits = {}) : rng_(seed), limits_(limits) {}

  /// One mutant of `text`: one to three mutations in a row. `other` (may be
  /// empty) is a second file that lines are spliced in from.
  std::string Mutate(const std::string& text, const std::string& other = "") {
    std::string out = text;
    kinds_.clear();
    const int n = 1 + Below(3);
    for (int i = 0; i < n; ++i) out = MutateOnce(out, other);
    return out;
  }

  /// The mutations the last Mutate applied, e.g. "flip_bit,odd_number".
  const std::string& kinds() const { return kinds_; }

 private:
  // Numbers and scalars at the edges of what a parser handles.
  static const std::vector<std::string>& OddValues() {
    static const std::vector<std::string> kValues = {
        "1e308", "1e400", "-1e400", "4.9e-324", "1e-400", "-0", "-0.0", "+0", "nan", "NaN", ".nan", ".NaN",
        ".inf", "-.inf", "+.inf", ".INF", "inf", "-inf", "infinity", "0x10", "0x1p-3", "0o17", "1_000", "1,5",
        "99999999999999999999999999", "-9223372036854775808", "9223372036854775807", "9223372036854775808",
        "18446744073709551616", "9007199254740993", "-1", "0", "", "~", "null", "[]", "{}", "true", "''",
        "\"\"", "1.", ".5", "5e", "--1", "1e+", "0.0000000000000000000000000000000000001", "1 2", "!!int 3",
        "!!float .nan", "&a 1", "*a", "\"\\x00\"", "\"\\uD800\"", "\"\\U0010FFFF\"", "\"\\U00110000\"",
        "\"\\e[2J\"", "'caf\xc3\xa9'"};
    return kValues;
  }

  // Fragments of YAML syntax, inserted anywhere.
  static const std::vector<std::string>& YamlTokens() {
    static const std::vector<std::string> kTokens = {
        "&a ", "*a", "*undefined", "!!str ", "!!map ", "!<tag:x> ", "!local ", "? ", "- ", ": ", "|", ">-",
        "---\n", "...\n", "%YAML 1.2\n", "%TAG ! tag:x\n", "{", "}", "[", "]", ",", "#", "'", "\"", "\\",
        "<<: *a\n", "\"\\", "\"\\x\"", "\"\\u12\"", "- &a [*a]\n", "a: &b [*b, *b]\n", "? [1, 2]\n: x\n",
        "{? }", "[: ]", "- - - -\n", "\t", " \t ", ":\n", "-\n"};
    return kTokens;
  }

  size_t Below(size_t n) { return n == 0 ? 0 : static_cast<size_t>(rng_() % n); }
  bool Coin() { return (rng_() & 1) != 0; }
  char RandomByte() { return static_cast<char>(Coin() ? 0x80 + Below(0x80) : Below(0x100)); }
  void Note(const char* kind) { kinds_ += (kinds_.empty() ? "" : ",") + std::string(kind); }

  static std::vector<std::string> Lines(const std::string& text) {
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < text.size()) {
      const size_t end = text.find('\n', start);
      if (end == std::string::npos) {
        lines.push_back(text.substr(start));
        break;
      }
      lines.push_back(text.substr(start, end - start + 1));
      start = end + 1;
    }
    return lines;
  }

  static std::string Join(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += l;
    return out;
  }

  // Where the numbers are: [begin, end) of each run of [-+.0-9eE].
  static std::vector<std::pair<size_t, size_t>> NumberTokens(const std::string& text) {
    std::vector<std::pair<size_t, size_t>> out;
    auto numeric = [](char c) { return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+'; };
    for (size_t i = 0; i < text.size();) {
      if (text[i] >= '0' && text[i] <= '9') {
        size_t b = i, e = i;
        while (b > 0 && numeric(text[b - 1])) --b;
        while (e < text.size() && (numeric(text[e]) || text[e] == 'e' || text[e] == 'E')) ++e;
        out.emplace_back(b, e);
        i = e;
      } else {
        ++i;
      }
    }
    return out;
  }

  std::string MutateOnce(std::string s, const std::string& other) {
    const size_t at = Below(s.size() + 1);
    switch (Below(21)) {
      case 0:
        Note("flip_bit");
        if (!s.empty()) s[Below(s.size())] ^= static_cast<char>(1 << Below(8));
        return s;
      case 1:
        Note("random_byte");
        if (!s.empty()) s[Below(s.size())] = RandomByte();
        return s;
      case 2: {
        Note("insert_bytes");
        std::string bytes;
        for (size_t i = 0, n = 1 + Below(4); i < n; ++i) bytes += RandomByte();
        return s.insert(at, bytes);
      }
      case 3:
        Note("delete_bytes");
        return s.erase(at, 1 + Below(16));
      case 4: {
        Note("cut_line");
        std::vector<std::string> lines = Lines(s);
        if (!lines.empty()) lines.erase(lines.begin() + static_cast<long>(Below(lines.size())));
        return Join(lines);
      }
      case 5: {
        Note("double_line");
        std::vector<std::string> lines = Lines(s);
        if (!lines.empty()) {
          const size_t i = Below(lines.size());
          lines.insert(lines.begin() + static_cast<long>(i), lines[i]);
        }
        return Join(lines);
      }
      case 6: {
        Note("swap_lines");
        std::vector<std::string> lines = Lines(s);
        if (lines.size() > 1) std::swap(lines[Below(lines.size())], lines[Below(lines.size())]);
        return Join(lines);
      }
      case 7:
        Note("truncate");
        return s.substr(0, at);
      case 8: {
        Note("odd_number");
        const std::vector<std::pair<size_t, size_t>> numbers = NumberTokens(s);
        const std::string& v = OddValues()[Below(OddValues().size())];
        if (numbers.empty()) return s.insert(at, v);
        const auto [b, e] = numbers[Below(numbers.size())];
        return s.replace(b, e - b, v);
      }
      case 9:
        Note("empty");
        return Coin() ? std::string() : std::string(Below(4), Coin() ? '\n' : ' ');
      case 10: {
        Note("deep_nesting");
        const size_t depth = 1 + Below(Coin() ? std::min<size_t>(100, limits_.max_depth) : limits_.max_depth);
        const int style = static_cast<int>(Below(3));
        std::string nest;
        if (style == 0) nest = std::string(depth, '[') + "0.7" + std::string(Coin() ? depth : depth / 2, ']');
        if (style == 1) {
          for (size_t i = 0; i < depth; ++i) nest += "{a: ";
          nest += "1" + std::string(depth, '}');
        }
        if (style == 2) {
          for (size_t i = 0; i < std::min<size_t>(depth, 3000); ++i) nest += "\n" + std::string(i, ' ') + "- ";
          nest += "1\n";
        }
        const std::vector<std::pair<size_t, size_t>> numbers = NumberTokens(s);
        if (numbers.empty() || Coin()) return s.insert(at, nest);
        const auto [b, e] = numbers[Below(numbers.size())];
        return s.replace(b, e - b, nest);
      }
      case 11: {
        Note("long_string");
        const size_t n = Below(Coin() ? std::min<size_t>(10000, limits_.max_string_bytes) : limits_.max_string_bytes);
        std::string text;
        switch (Below(4)) {
          case 0: text.assign(n, 'a'); break;
          case 1: for (size_t i = 0; i < n / 2; ++i) text += "\xc3\xa9"; break;
          case 2: text = "\"" + std::string(n, 'x') + "\""; break;
          default: text = "# " + std::string(n, '#') + "\n"; break;
        }
        return s.insert(at, text);
      }
      case 12: {
        Note("tab");
        std::vector<std::string> lines = Lines(s);
        if (lines.empty()) return "\t";
        std::string& l = lines[Below(lines.size())];
        if (!l.empty() && l[0] == ' ') {
          l[0] = '\t';
        } else {
          l.insert(Below(l.size() + 1), "\t");
        }
        return Join(lines);
      }
      case 13:
        Note("bom");
        switch (Below(4)) {
          case 0: return "\xef\xbb\xbf" + s;
          case 1: return s.insert(at, "\xef\xbb\xbf");
          case 2: return "\xff\xfe" + s;  // UTF-16 little-endian's mark on UTF-8 text
          default: return "\xef\xbb\xbf\xef\xbb\xbf" + s;
        }
      case 14: {
        Note("crlf");
        std::string out;
        const int style = static_cast<int>(Below(3));
        for (char c : s) {
          if (c == '\n' && style == 0) out += "\r\n";
          else if (c == '\n' && style == 1) out += Coin() ? "\r\n" : "\n";
          else if (c == '\n' && style == 2) out += '\r';
          else out += c;
        }
        return out;
      }
      case 15:
        Note("yaml_token");
        return s.insert(at, YamlTokens()[Below(YamlTokens().size())]);
      case 16: {
        Note("control_byte");
        static const std::vector<std::string> kControl = {std::string(1, '\0'), "\x04", "\x1b", "\x7f",
                                                          "\xc2\x85", "\x0b", "\x0c", "\x08"};
        return s.insert(at, kControl[Below(kControl.size())]);
      }
      case 17: {
        Note("bad_utf8");
        static const char* kBad[] = {"\xff", "\xc3", "\xc0\xaf", "\xe0\x80\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80",
                                     "\xf8\x88\x80\x80\x80", "\x80", "\xe2\x82"};
        const std::string bad = kBad[Below(9)];
        switch (Below(3)) {
          case 0: return s + "# " + bad + "\n";
          case 1: {
            const size_t hash = s.find('#');
            return hash == std::string::npos ? s.insert(at, bad) : s.insert(hash + 1, bad);
          }
          default: {
            const size_t name = s.find("name: ");
            return name == std::string::npos ? s.insert(at, bad) : s.insert(name + 6, bad);
          }
        }
      }
      case 18: {
        Note("alias");
        // An anchor that names itself, and a list of many aliases of one node.
        std::string text = Coin() ? "x: &a [*a, *a]\n" : "locations: &p [[0.7, 0, 0.072]]\n";
        for (size_t i = 0, n = Below(5); i < n; ++i) text += "y" + std::to_string(i) + ": [*a, *p]\n";
        return s.insert(Coin() ? s.size() : 0, text);
      }
      case 20: {
        // Another behaviour's name over the file's: its keys meet a parser
        // that refuses them (a service's burgers in a flip file, ...).
        Note("other_behavior");
        static const char* kBehaviors[] = {"flip", "translate", "service"};
        const size_t key = s.find("behavior: ");
        if (key == std::string::npos) return s.insert(at, std::string("behavior: ") + kBehaviors[Below(3)] + "\n");
        const size_t from = key + 10, to = s.find('\n', from);
        return s.replace(from, (to == std::string::npos ? s.size() : to) - from, kBehaviors[Below(3)]);
      }
      default: {
        Note("splice");
        std::vector<std::string> lines = Lines(s), donor = Lines(other.empty() ? s : other);
        if (donor.empty()) return s;
        const std::string& l = donor[Below(donor.size())];
        lines.insert(lines.begin() + static_cast<long>(Below(lines.size() + 1)), l.back() == '\n' ? l : l + "\n");
        return Join(lines);
      }
    }
  }

  std::mt19937_64 rng_;
  MutatorLimits limits_;
  std::string kinds_;
};

}  // namespace spatula::scenarios::fuzzing
