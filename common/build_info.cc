#include "common/build_info.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <vector>

#ifndef SPATULA_GIT_DESCRIBE
#define SPATULA_GIT_DESCRIBE "unknown"
#endif

namespace spatula {

std::string FileDigest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  // FNV-1a: not a cryptographic hash, but any change of a byte changes it,
  // which is all "same binary, same library file" needs.
  uint64_t h = 0xcbf29ce484222325ull;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 0x100000001b3ull;
    }
  }
  if (in.bad()) return "";
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

const BuildInfo& CurrentBuild() {
  static const BuildInfo build{SPATULA_GIT_DESCRIBE, FileDigest("/proc/self/exe")};
  return build;
}

}  // namespace spatula
