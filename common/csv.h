#pragma once

#include <string>
#include <vector>

namespace spatula {

/// `text` as one CSV field (RFC 4180): as it is when it holds no comma,
/// double quote, CR or LF; else in double quotes, its double quotes doubled.
std::string CsvField(const std::string& text);

/// `v` as a CSV field: the shortest text that reads back as `v`; empty when
/// `v` is not finite (NaN: a value never measured).
std::string CsvNumber(double v);

/// CSV text: a header row, then rows of as many fields, each field quoted
/// where RFC 4180 needs it (CsvField), each row ended by LF.
class CsvWriter {
 public:
  /// Starts the text with the header row (column names).
  explicit CsvWriter(const std::vector<std::string>& header);
  /// Appends a row; it must have as many fields as the header.
  void Row(const std::vector<std::string>& fields);
  /// Everything written so far.
  const std::string& text() const { return text_; }

 private:
  void Append(const std::vector<std::string>& fields);
  size_t columns_;
  std::string text_;
};

}  // namespace spatula
