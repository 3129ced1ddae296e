#pragma once

#include <cstddef>
#include <string_view>

namespace spatula {

/// Byte offset of the first byte in `text` that does not start a valid UTF-8
/// sequence (RFC 3629: no overlong forms, no surrogates U+D800..U+DFFF,
/// nothing above U+10FFFF, no sequence cut short), or std::string_view::npos
/// when all of `text` is valid UTF-8. Text that passes can be written into
/// JSON as it is.
size_t FindInvalidUtf8(std::string_view text);

/// The longest prefix of `text` of at most `max_bytes` bytes that does not
/// end inside a multi-byte character (for quoting long values in messages).
std::string_view Utf8Prefix(std::string_view text, size_t max_bytes);

}  // namespace spatula
