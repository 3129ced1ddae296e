#include "sim/model_loader.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/demand.h"
#include "common/resources.h"

namespace spatula::sim {
namespace {

namespace fs = std::filesystem;

constexpr int kErrorSize = 1024;

}  // namespace

std::string ResolveRepoPath(const std::string& path) { return FindResource(path); }

ModelPtr LoadModelFromFile(const std::string& path, std::string* error) {
  SPATULA_DEMAND(error != nullptr);
  const std::string resolved = ResolveRepoPath(path);
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec)) {
    *error = "model " + path + ": no such file";
    return nullptr;
  }
  std::array<char, kErrorSize> buffer{};
  mjModel* model = mj_loadXML(resolved.c_str(), nullptr, buffer.data(), kErrorSize);
  if (model == nullptr) {
    *error = "model " + path + ": " + std::string(buffer.data());
    return nullptr;
  }
  return ModelPtr(model);
}

ModelPtr LoadModelFromString(const std::string& xml, std::string* error) {
  SPATULA_DEMAND(error != nullptr);
  // MuJoCo 2.2 loads XML from a virtual file system entry.
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* kName = "inline_model.xml";
  if (mj_makeEmptyFileVFS(&vfs, kName, static_cast<int>(xml.size())) != 0) {
    *error = "inline model: could not allocate a virtual file";
    mj_deleteVFS(&vfs);
    return nullptr;
  }
  const int index = mj_findFileVFS(&vfs, kName);
  SPATULA_DEMAND(index >= 0);
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[index]));
  std::array<char, kErrorSize> buffer{};
  mjModel* model = mj_loadXML(kName, &vfs, buffer.data(), kErrorSize);
  mj_deleteVFS(&vfs);
  if (model == nullptr) {
    *error = "inline model: " + std::string(buffer.data());
    return nullptr;
  }
  return ModelPtr(model);
}

DataPtr MakeData(const mjModel* model) {
  SPATULA_DEMAND(model != nullptr);
  mjData* data = mj_makeData(model);
  SPATULA_DEMAND(data != nullptr);
  return DataPtr(data);
}

}  // namespace spatula::sim
