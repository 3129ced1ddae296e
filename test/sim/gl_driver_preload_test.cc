#include "sim/gl_driver_preload.h"

#include <dlfcn.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/egl_context.h"

namespace spatula::sim {
namespace {

using ::testing::Contains;
using ::testing::EndsWith;

bool Mapped(const std::string& library) { return dlopen(library.c_str(), RTLD_NOW | RTLD_NOLOAD) != nullptr; }

// Mesa's vendor library and its software driver are mapped and pinned: an
// EGL context made and torn down afterwards (eglTerminate unloads the
// driver it loaded) leaves both mapped, so a process forked later still
// finds them; and a context can still be made.
TEST(GlDriverPreloadTest, MapsTheVendorAndTheDriverAndKeepsThemPastEglTerminate) {
  const std::vector<std::string> mapped = PreloadGlDriver();
  ASSERT_THAT(mapped, Contains("libEGL_mesa.so.0")) << "Mesa's EGL (libegl-mesa0) is a dependency";
  ASSERT_EQ(mapped.size(), 2u) << "no swrast_dri.so beside libEGL_mesa";
  EXPECT_THAT(mapped[1], EndsWith("/dri/swrast_dri.so"));
  {
    EglContextResult made = CreateEglContext();
    ASSERT_NE(made.context, nullptr) << made.message;
  }
  for (const std::string& library : mapped) EXPECT_TRUE(Mapped(library)) << library;
}

// LIBGL_DRIVERS_PATH names the driver's folders, as for Mesa's loader: a
// folder without the driver maps only the vendor library.
TEST(GlDriverPreloadTest, AFolderWithoutTheDriverMapsOnlyTheVendorLibrary) {
  const std::filesystem::path empty = std::filesystem::temp_directory_path() / "spatula_no_dri_driver";
  std::filesystem::create_directories(empty);
  ASSERT_EQ(setenv("LIBGL_DRIVERS_PATH", empty.c_str(), 1), 0);
  const std::vector<std::string> mapped = PreloadGlDriver();
  unsetenv("LIBGL_DRIVERS_PATH");
  EXPECT_EQ(mapped, std::vector<std::string>{"libEGL_mesa.so.0"});
}

}  // namespace
}  // namespace spatula::sim
