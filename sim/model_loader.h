#pragma once

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

namespace spatula::sim {

/// Deleters so that mjModel / mjData live in std::unique_ptr.
struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using DataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// The repository's default world, relative to the repository root.
inline constexpr const char* kDefaultModelPath = "sim/models/kitchen.xml";

/// Where the data file `path` is: common/resources.h's FindResource (the
/// path itself, the installed share/spatula/, or the source tree).
std::string ResolveRepoPath(const std::string& path);

/// Loads an MJCF file. On failure returns nullptr and sets `*error` to a
/// message that names the file and says what went wrong (missing file, parse
/// error with MuJoCo's line information, compile error).
ModelPtr LoadModelFromFile(const std::string& path, std::string* error);

/// Loads MJCF from a string (tests use tiny inline models). Files the model
/// names (textures: the kitchen's grill_top.png) are read from `asset_dir`
/// (every regular file in it, by its name) when it is not empty: a model
/// made from a file's text (a service kitchen) finds its file's assets.
ModelPtr LoadModelFromString(const std::string& xml, std::string* error, const std::string& asset_dir = "");

/// Allocates mjData for `model`; never null.
DataPtr MakeData(const mjModel* model);

}  // namespace spatula::sim
