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

namespace {

// Adds a file of `bytes` named `name` to `vfs`; false if it cannot.
bool AddToVfs(mjVFS* vfs, const std::string& name, const std::string& bytes) {
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(bytes.size())) != 0) return false;
  const int index = mj_findFileVFS(vfs, name.c_str());
  SPATULA_DEMAND(index >= 0);
  std::copy(bytes.begin(), bytes.end(), static_cast<char*>(vfs->filedata[index]));
  return true;
}

}  // namespace

ModelPtr LoadModelFromString(const std::string& xml, std::string* error, const std::string& asset_dir) {
  SPATULA_DEMAND(error != nullptr);
  // MuJoCo 2.2 loads XML from a virtual file system entry.
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* kName = "inline_model.xml";
  if (!AddToVfs(&vfs, kName, xml)) {
    *error = "inline model: could not allocate a virtual file";
    mj_deleteVFS(&vfs);
    return nullptr;
  }
  // The model's assets, by file name (MuJoCo looks a file up in the VFS by
  // its name without the directory).
  std::error_code ec;
  if (!asset_dir.empty() && fs::is_directory(asset_dir, ec)) {
    for (const fs::directory_entry& entry : fs::directory_iterator(asset_dir, ec)) {
      if (!entry.is_regular_file(ec) || entry.path().extension() != ".png") continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::stringstream bytes;
      bytes << in.rdbuf();
      if (!AddToVfs(&vfs, entry.path().filename().string(), bytes.str())) {
        *error = "inline model: could not add " + entry.path().filename().string() + " to its virtual files";
        mj_deleteVFS(&vfs);
        return nullptr;
      }
    }
  }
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
