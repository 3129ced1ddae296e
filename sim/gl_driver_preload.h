#pragma once

#include <string>
#include <vector>

namespace spatula::sim {

/// Maps Mesa's EGL vendor library (libEGL_mesa.so.0, the one glvnd names
/// in its vendor file) and its software driver (swrast_dri.so, llvmpipe,
/// with LLVM) into this process, bound and pinned, without initialising
/// either: no display, no context, no thread. A process forked afterwards
/// inherits them mapped, so its first Renderer::Create skips loading and
/// relocating them (about a tenth of a vision trial's CPU time with
/// llvmpipe); the driver that renders, and every pixel, is the same.
/// The driver is looked for in LIBGL_DRIVERS_PATH's folders, as Mesa's
/// loader does, else in the folder `dri/` beside libEGL_mesa. A library
/// that is not installed is skipped: it returns the paths now mapped,
/// possibly none. Call before forking, from one thread.
std::vector<std::string> PreloadGlDriver();

}  // namespace spatula::sim
