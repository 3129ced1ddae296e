#pragma once

#include <string>

namespace spatula {

/// Writes `text` to `path` atomically: a temporary file beside it, then
/// rename, so that a reader never sees half a file. False with a message
/// naming the path on failure (and nothing left behind).
bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error);

}  // namespace spatula
