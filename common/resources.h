#pragma once

#include <string>

namespace spatula {

/// Where spatula's data files (the MJCF world, scenarios, plot scripts) are
/// found, for a path relative to the project's root such as
/// "sim/models/kitchen.xml": the path itself if it names an existing file
/// (relative to the working directory); else beside the running program in
/// an installed tree (PREFIX/share/spatula/PATH for PREFIX/bin/spatula);
/// else in the source tree the program was built from, if it is still
/// there. Returns `path` unchanged when none has it.
std::string FindResource(const std::string& path);

/// The folder of the running executable ("" if unknown).
std::string ExecutableDir();

}  // namespace spatula
