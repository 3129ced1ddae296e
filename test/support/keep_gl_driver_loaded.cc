// Sanitizer builds only (test/CMakeLists.txt): keeps Mesa's DRI driver
// loaded for the whole test process. eglTerminate unloads it, and then the
// few bytes it allocates once per process (in a pthread_once at display
// initialisation) are reported at exit from frames with no module name,
// which no suppression can name; pinned, they are named swrast_dri and
// test/lsan.supp ignores them. Every leak of spatula's own is still checked.
#include <dlfcn.h>

#ifndef SPATULA_DRI_DRIVER
#error "SPATULA_DRI_DRIVER: the DRI driver's path"
#endif

namespace {

struct KeepGlDriverLoaded {
  KeepGlDriverLoaded() {
    // RTLD_NODELETE: Mesa's own dlopen of this file then gets this object,
    // and its dlclose leaves it mapped. No driver, no harm: the GL tests
    // then fail or skip on their own.
    dlopen(SPATULA_DRI_DRIVER, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  }
};
const KeepGlDriverLoaded keep_gl_driver_loaded;

}  // namespace
