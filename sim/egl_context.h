#pragma once

#include <memory>
#include <string>

namespace spatula::sim {

/// How the EGL display was obtained.
enum class EglPlatform {
  /// EGL_EXT_platform_device: eglQueryDevicesEXT + eglGetPlatformDisplayEXT(
  /// EGL_PLATFORM_DEVICE_EXT, ...). Works on a GPU and on Mesa's software
  /// device (llvmpipe) alike, with no window system.
  kDevice,
  /// eglGetDisplay(EGL_DEFAULT_DISPLAY) with EGL_PLATFORM=surfaceless set in
  /// the environment (Mesa's surfaceless platform).
  kSurfaceless,
};

/// "device" or "surfaceless".
const char* EglPlatformName(EglPlatform platform);

/// Which platforms CreateEglContext may try, in order.
struct EglContextOptions {
  bool try_device = true;       ///< try EglPlatform::kDevice first
  bool try_surfaceless = true;  ///< then fall back to EglPlatform::kSurfaceless

  /// False, with the reason in `*error` (if not null), if no platform is allowed.
  bool IsValid(std::string* error) const;
};

/// A headless desktop-OpenGL context (eglBindAPI(EGL_OPENGL_API); config with
/// EGL_PBUFFER_BIT, RGBA8, 24-bit depth) made current without a surface
/// (EGL_KHR_surfaceless_context): MuJoCo renders into its own offscreen
/// framebuffer object. RAII: the destructor releases and destroys the context
/// and terminates the display. Not copyable or movable (the handles are
/// process-wide EGL state).
class EglContext {
 public:
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Makes this context current on the calling thread (each thread that
  /// renders must do so; CreateEglContext already did for its own thread).
  /// False with the failing EGL call and its error code in `*error`.
  bool MakeCurrent(std::string* error) const;

  EglPlatform platform() const { return platform_; }
  /// GL_VENDOR, GL_RENDERER and GL_VERSION of the context, e.g.
  /// "Mesa / llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Compatibility Profile) Mesa 22.3.6".
  const std::string& gl_description() const { return gl_description_; }

 private:
  friend struct EglContextFactory;
  EglContext() = default;

  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  EglPlatform platform_ = EglPlatform::kDevice;
  std::string gl_description_;
};

/// The outcome of CreateEglContext.
struct EglContextResult {
  /// The current context; null on failure.
  std::unique_ptr<EglContext> context;
  /// On success: the platform used, the GL description, and why any earlier
  /// platform was skipped. On failure: every EGL call that failed, with its
  /// eglGetError() code in hex and name, e.g.
  /// "eglInitialize failed: EGL error 0x3001 (EGL_NOT_INITIALIZED)".
  std::string message;
};

/// Sets up a headless OpenGL context and makes it current on this thread:
/// first the EGL device platform (each enumerated device in turn), then the
/// default display with EGL_PLATFORM=surfaceless. Never crashes on a missing
/// driver: a failure is a null context with the reason.
///
/// Note: the surfaceless fallback sets EGL_PLATFORM=surfaceless in this
/// process's environment (setenv, before eglGetDisplay), as Mesa reads it
/// there; it is left set.
EglContextResult CreateEglContext(const EglContextOptions& options = {});

}  // namespace spatula::sim
