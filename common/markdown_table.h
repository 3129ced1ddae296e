#pragma once

#include <string>
#include <vector>

namespace spatula {

/// `text` made safe inside a Markdown table row: each '|' becomes '/', each
/// line break a space.
std::string MarkdownCell(std::string text);

/// A Markdown table (GitHub's pipe tables): a header row, the `|---|` rule,
/// then rows of as many cells. Every cell goes through MarkdownCell; a cell
/// is written with a space either side ("| a | b |"), an empty one as "| |".
class MarkdownTable {
 public:
  /// The column headings (empty headings are allowed: "| | |").
  explicit MarkdownTable(const std::vector<std::string>& header);
  /// Appends a row; it must have as many cells as the header.
  void Row(const std::vector<std::string>& cells);
  /// The table so far, each row ended by LF.
  const std::string& text() const { return text_; }

 private:
  void Append(const std::vector<std::string>& cells);
  size_t columns_;
  std::string text_;
};

}  // namespace spatula
