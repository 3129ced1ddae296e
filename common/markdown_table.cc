#include "common/markdown_table.h"

#include "common/demand.h"

namespace spatula {

std::string MarkdownCell(std::string text) {
  for (char& c : text) {
    if (c == '|') c = '/';
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

MarkdownTable::MarkdownTable(const std::vector<std::string>& header) : columns_(header.size()) {
  Append(header);
  text_ += '|';
  for (size_t i = 0; i < columns_; ++i) text_ += "---|";
  text_ += '\n';
}

void MarkdownTable::Row(const std::vector<std::string>& cells) {
  SPATULA_DEMAND(cells.size() == columns_);
  Append(cells);
}

void MarkdownTable::Append(const std::vector<std::string>& cells) {
  text_ += '|';
  for (const std::string& cell : cells) text_ += cell.empty() ? " |" : " " + MarkdownCell(cell) + " |";
  text_ += '\n';
}

}  // namespace spatula
