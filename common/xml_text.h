#pragma once

#include <string>
#include <string_view>

namespace spatula {

/// `text` as XML 1.0 character data, safe in an element's text and in a
/// quoted attribute value alike: & < > " ' as entity references, tab, line
/// feed and carriage return as character references (an attribute keeps
/// them), and what XML 1.0 cannot hold at all (other control characters,
/// U+FFFE, U+FFFF, bytes that are not UTF-8) as U+FFFD, the replacement
/// character. Any bytes give well-formed output.
std::string XmlEscape(std::string_view text);

}  // namespace spatula
