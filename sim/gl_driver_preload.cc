#include "sim/gl_driver_preload.h"

#include <dlfcn.h>
#include <limits.h>

#include <cstdlib>
#include <sstream>

namespace spatula::sim {
namespace {

// RTLD_NODELETE: eglTerminate's dlclose of the driver then leaves it mapped;
// Mesa's and glvnd's own dlopen of the same file get this object.
constexpr int kPinned = RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE;
constexpr const char* kVendorLibrary = "libEGL_mesa.so.0";
constexpr const char* kSoftwareDriver = "swrast_dri.so";

// The folders the driver may be in: LIBGL_DRIVERS_PATH's (colon-separated),
// else `dri/` beside the vendor library.
std::vector<std::string> DriverFolders(void* vendor) {
  std::vector<std::string> folders;
  if (const char* env = std::getenv("LIBGL_DRIVERS_PATH"); env != nullptr && *env != '\0') {
    std::istringstream list(env);
    for (std::string folder; std::getline(list, folder, ':');) {
      if (!folder.empty()) folders.push_back(folder);
    }
    return folders;
  }
  char origin[PATH_MAX] = {};
  if (vendor != nullptr && dlinfo(vendor, RTLD_DI_ORIGIN, origin) == 0) folders.push_back(std::string(origin) + "/dri");
  return folders;
}

}  // namespace

std::vector<std::string> PreloadGlDriver() {
  std::vector<std::string> mapped;
  void* vendor = dlopen(kVendorLibrary, kPinned);
  if (vendor != nullptr) mapped.push_back(kVendorLibrary);
  for (const std::string& folder : DriverFolders(vendor)) {
    const std::string path = folder + "/" + kSoftwareDriver;
    if (dlopen(path.c_str(), kPinned) != nullptr) {
      mapped.push_back(path);
      break;
    }
  }
  return mapped;
}

}  // namespace spatula::sim
