#include "sim/egl_context.h"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <vector>

// Keep X11 out: eglplatform.h would otherwise pull in Xlib and its macros.
#define EGL_NO_X11
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include "common/demand.h"

namespace spatula::sim {

// Builds EglContext objects (its constructor is private).
struct EglContextFactory {
  static std::unique_ptr<EglContext> Make(EGLDisplay display, EGLContext context,
                                          EglPlatform platform, std::string gl_description) {
    std::unique_ptr<EglContext> out(new EglContext());
    out->display_ = display;
    out->context_ = context;
    out->platform_ = platform;
    out->gl_description_ = std::move(gl_description);
    return out;
  }
};

namespace {

// At most this many EGL devices are tried (a machine has a handful).
constexpr EGLint kMaxDevices = 16;

const char* EglErrorName(EGLint code) {
  switch (code) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return "unknown EGL error";
  }
}

// "eglInitialize failed: EGL error 0x3001 (EGL_NOT_INITIALIZED)", reading
// (and so clearing) the thread's EGL error.
std::string EglFailure(const char* call) {
  const EGLint code = eglGetError();
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), "%s failed: EGL error 0x%04X (%s)", call,
                static_cast<unsigned>(code), EglErrorName(code));
  return buffer;
}

// eglTerminate ends every context of a display, and eglGetPlatformDisplay
// returns the same EGLDisplay to everyone who asks for the same device, so
// two EglContexts on one device share it: count the users of each display
// and terminate only when the last one goes.
std::mutex display_mutex;
std::map<EGLDisplay, int> display_users;

void AcquireDisplay(EGLDisplay display) {
  std::lock_guard<std::mutex> lock(display_mutex);
  ++display_users[display];
}

void ReleaseDisplay(EGLDisplay display) {
  std::lock_guard<std::mutex> lock(display_mutex);
  auto it = display_users.find(display);
  if (it == display_users.end()) return;
  if (--it->second == 0) {
    display_users.erase(it);
    eglTerminate(display);
  }
}

// Releases a display that was initialised here but did not give a context.
void AbandonDisplay(EGLDisplay display) {
  std::lock_guard<std::mutex> lock(display_mutex);
  if (display_users.count(display) == 0) eglTerminate(display);
}

std::string GlString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s != nullptr ? reinterpret_cast<const char*>(s) : "?";
}

// On an initialised display: a desktop-GL context on an RGBA8 / depth-24
// pbuffer-capable config, current without a surface. Appends each failing
// call to `*failures`.
std::unique_ptr<EglContext> MakeContextOn(EGLDisplay display, EglPlatform platform,
                                          std::vector<std::string>* failures) {
  const std::string where = std::string(EglPlatformName(platform)) + " platform: ";
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    failures->push_back(where + EglFailure("eglBindAPI(EGL_OPENGL_API)"));
    return nullptr;
  }
  const EGLint config_attributes[] = {
      EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,   EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
      EGL_RED_SIZE,     8,                 EGL_GREEN_SIZE,      8,
      EGL_BLUE_SIZE,    8,                 EGL_ALPHA_SIZE,      8,
      EGL_DEPTH_SIZE,   24,                EGL_NONE};
  EGLConfig config = nullptr;
  EGLint num_configs = 0;
  if (eglChooseConfig(display, config_attributes, &config, 1, &num_configs) != EGL_TRUE) {
    failures->push_back(where + EglFailure("eglChooseConfig"));
    return nullptr;
  }
  if (num_configs < 1) {
    failures->push_back(where +
                        "eglChooseConfig found no config with EGL_PBUFFER_BIT, "
                        "EGL_OPENGL_BIT, RGBA8 and 24-bit depth");
    return nullptr;
  }
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) {
    failures->push_back(where + EglFailure("eglCreateContext"));
    return nullptr;
  }
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
    failures->push_back(where + EglFailure("eglMakeCurrent(EGL_NO_SURFACE)"));
    eglDestroyContext(display, context);
    return nullptr;
  }
  AcquireDisplay(display);
  const std::string gl = GlString(GL_VENDOR) + " / " + GlString(GL_RENDERER) + " / " +
                         GlString(GL_VERSION);
  return EglContextFactory::Make(display, context, platform, gl);
}

// EGL_EXT_platform_device: each enumerated device in turn.
std::unique_ptr<EglContext> TryDevicePlatform(std::vector<std::string>* failures) {
  const char* where = "device platform: ";
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (query_devices == nullptr || get_platform_display == nullptr) {
    failures->push_back(std::string(where) +
                        "eglGetProcAddress found no eglQueryDevicesEXT / "
                        "eglGetPlatformDisplayEXT (EGL_EXT_device_enumeration and "
                        "EGL_EXT_platform_device missing)");
    return nullptr;
  }
  EGLDeviceEXT devices[kMaxDevices];
  EGLint num_devices = 0;
  if (query_devices(kMaxDevices, devices, &num_devices) != EGL_TRUE) {
    failures->push_back(where + EglFailure("eglQueryDevicesEXT"));
    return nullptr;
  }
  if (num_devices == 0) {
    failures->push_back(std::string(where) + "eglQueryDevicesEXT found no device");
    return nullptr;
  }
  for (EGLint i = 0; i < num_devices; ++i) {
    const std::string device = std::string(where) + "device " + std::to_string(i) + ": ";
    EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    if (display == EGL_NO_DISPLAY) {
      failures->push_back(device + EglFailure("eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT)"));
      continue;
    }
    EGLint major = 0, minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
      failures->push_back(device + EglFailure("eglInitialize"));
      continue;
    }
    std::vector<std::string> device_failures;
    std::unique_ptr<EglContext> context =
        MakeContextOn(display, EglPlatform::kDevice, &device_failures);
    if (context) return context;
    for (const std::string& f : device_failures) failures->push_back(device + f);
    AbandonDisplay(display);
  }
  return nullptr;
}

// Mesa's surfaceless platform through the default display.
std::unique_ptr<EglContext> TrySurfacelessPlatform(std::vector<std::string>* failures) {
  const char* where = "surfaceless platform: ";
  // Mesa picks the platform of EGL_DEFAULT_DISPLAY from the environment, once.
  if (setenv("EGL_PLATFORM", "surfaceless", /*overwrite=*/1) != 0) {
    failures->push_back(std::string(where) + "setenv(EGL_PLATFORM=surfaceless) failed");
    return nullptr;
  }
  EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (display == EGL_NO_DISPLAY) {
    failures->push_back(where + EglFailure("eglGetDisplay(EGL_DEFAULT_DISPLAY)"));
    return nullptr;
  }
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
    failures->push_back(where + EglFailure("eglInitialize"));
    return nullptr;
  }
  std::unique_ptr<EglContext> context =
      MakeContextOn(display, EglPlatform::kSurfaceless, failures);
  if (!context) AbandonDisplay(display);
  return context;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += "\n  - " + line;
  return out;
}

}  // namespace

const char* EglPlatformName(EglPlatform platform) {
  switch (platform) {
    case EglPlatform::kDevice: return "device";
    case EglPlatform::kSurfaceless: return "surfaceless";
  }
  return "?";
}

bool EglContextOptions::IsValid(std::string* error) const {
  if (try_device || try_surfaceless) return true;
  if (error != nullptr) {
    *error = "EGL options allow no platform: set try_device or try_surfaceless";
  }
  return false;
}

EglContext::~EglContext() {
  SPATULA_DEMAND(display_ != nullptr && context_ != nullptr);
  if (eglGetCurrentContext() == context_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(display_, context_);
  ReleaseDisplay(display_);
}

bool EglContext::MakeCurrent(std::string* error) const {
  if (eglGetCurrentContext() == context_) return true;
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE) {
    return true;
  }
  if (error != nullptr) *error = EglFailure("eglMakeCurrent(EGL_NO_SURFACE)");
  return false;
}

EglContextResult CreateEglContext(const EglContextOptions& options) {
  EglContextResult result;
  if (!options.IsValid(&result.message)) return result;
  std::vector<std::string> failures;
  if (options.try_device) result.context = TryDevicePlatform(&failures);
  if (!result.context && options.try_surfaceless) {
    result.context = TrySurfacelessPlatform(&failures);
  }
  if (result.context) {
    result.message = std::string("EGL ") + EglPlatformName(result.context->platform()) +
                     " platform: " + result.context->gl_description();
    if (!failures.empty()) result.message += "; skipped:" + Join(failures);
  } else {
    result.message = "no headless OpenGL context (EGL):" + Join(failures) +
                     "\n  (needs Mesa's EGL: Debian packages libegl1, libegl-mesa0, "
                     "libgl1-mesa-dri)";
  }
  return result;
}

}  // namespace spatula::sim
