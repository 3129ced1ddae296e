#include "common/xml_text.h"

#include "common/utf8.h"

namespace spatula {
namespace {

constexpr const char* kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// The bytes of one valid UTF-8 sequence starting with `lead`.
size_t SequenceLength(unsigned char lead) { return lead < 0x80 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4; }

void AppendAscii(char c, std::string* out) {
  switch (c) {
    case '&': *out += "&amp;"; return;
    case '<': *out += "&lt;"; return;
    case '>': *out += "&gt;"; return;
    case '"': *out += "&quot;"; return;
    case '\'': *out += "&apos;"; return;
    case '\t': *out += "&#9;"; return;
    case '\n': *out += "&#10;"; return;
    case '\r': *out += "&#13;"; return;
    default: break;
  }
  // XML 1.0 allows no other C0 control character, even as a reference.
  if (static_cast<unsigned char>(c) < 0x20) {
    *out += kReplacement;
  } else {
    *out += c;
  }
}

}  // namespace

std::string XmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  size_t i = 0;
  while (i < text.size()) {
    // The valid UTF-8 run from i; a byte that starts no valid sequence is replaced.
    const size_t bad = FindInvalidUtf8(text.substr(i));
    const size_t valid_end = bad == std::string_view::npos ? text.size() : i + bad;
    while (i < valid_end) {
      const auto lead = static_cast<unsigned char>(text[i]);
      const size_t n = SequenceLength(lead);
      const std::string_view seq = text.substr(i, n);
      if (n == 1) {
        AppendAscii(text[i], &out);
      } else if (seq == "\xEF\xBF\xBE" || seq == "\xEF\xBF\xBF") {
        out += kReplacement;  // U+FFFE and U+FFFF are not XML characters
      } else {
        out += seq;
      }
      i += n;
    }
    if (i < text.size()) {
      out += kReplacement;
      ++i;
    }
  }
  return out;
}

}  // namespace spatula
