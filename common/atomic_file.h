#pragma once

#include <string>

namespace spatula {

/// Writes `text` to `path` atomically: a temporary file beside it, then
/// rename, so that a reader never sees half a file. False with a message
/// naming the path on failure (and nothing left behind).
bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error);

/// Writes all of `text` to the file descriptor `fd`, retrying short writes
/// and interrupted calls; false if the descriptor refuses it.
bool WriteAllToFd(int fd, const std::string& text);

}  // namespace spatula
