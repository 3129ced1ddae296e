#pragma once

#include <string>

namespace spatula {

/// Which build of spatula is running: what a run folder records so that a
/// replay can tell whether the same program reruns its trials.
struct BuildInfo {
  /// `git describe --always --dirty` of the source tree when the build was
  /// configured (CMake), or "unknown" outside a git checkout. It names the
  /// source, not the binary: a rebuild after an edit without reconfiguring
  /// keeps it, which is why `executable_digest` is there too.
  std::string version;
  /// FNV-1a 64 of the running executable's bytes (/proc/self/exe), 16 hex
  /// digits; empty when the file cannot be read. Two binaries with the same
  /// digest are the same program.
  std::string executable_digest;
};

/// This process's build; the digest is computed on the first call and kept.
const BuildInfo& CurrentBuild();

/// FNV-1a 64 of the bytes of the file at `path`, 16 hex digits; empty when
/// the file cannot be read.
std::string FileDigest(const std::string& path);

}  // namespace spatula
