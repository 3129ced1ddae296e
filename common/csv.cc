#include "common/csv.h"

#include <cmath>

#include <fmt/format.h>

#include "common/demand.h"

namespace spatula {

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string CsvNumber(double v) { return std::isfinite(v) ? fmt::format("{}", v) : ""; }

CsvWriter::CsvWriter(const std::vector<std::string>& header) : columns_(header.size()) { Append(header); }

void CsvWriter::Row(const std::vector<std::string>& fields) {
  SPATULA_DEMAND(fields.size() == columns_);
  Append(fields);
}

void CsvWriter::Append(const std::vector<std::string>& fields) {
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) text_ += ',';
    text_ += CsvField(fields[i]);
  }
  text_ += '\n';
}

}  // namespace spatula
