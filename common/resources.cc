#include "common/resources.h"

#include <filesystem>
#include <system_error>

namespace spatula {
namespace fs = std::filesystem;

std::string ExecutableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

std::string FindResource(const std::string& path) {
  std::error_code ec;
  if (path.empty() || fs::exists(path, ec)) return path;
  const fs::path p(path);
  if (!p.is_relative()) return path;
  // An installed tree: PREFIX/bin/spatula and PREFIX/share/spatula/...; the
  // build tree's test binaries sit one level deeper (build/PRESET/test/).
  const std::string exe_dir = ExecutableDir();
  if (!exe_dir.empty()) {
    const fs::path installed = fs::path(exe_dir) / ".." / "share" / "spatula" / p;
    if (fs::exists(installed, ec)) return installed.lexically_normal().string();
  }
  // The source tree this program was built from (only this file knows it,
  // so that nothing else is compiled with the path in it).
  const fs::path in_source = fs::path(SPATULA_SOURCE_DIR) / p;
  if (fs::exists(in_source, ec)) return in_source.string();
  return path;
}

}  // namespace spatula
