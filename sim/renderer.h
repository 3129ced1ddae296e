#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/egl_context.h"
#include "vision/camera_model.h"
#include "vision/image.h"

namespace spatula::sim {

/// Options of Renderer::Create.
struct RendererOptions {
  int width = 640;   ///< image width, px; at most the model's <visual><global offwidth>
  int height = 480;  ///< image height, px; at most the model's <visual><global offheight>
  /// Capacity of the abstract scene (mjvScene maxgeom): geoms, sites and
  /// decorations drawn per frame. The kitchen has ~40.
  int max_geoms = 2000;
  /// Also read the depth buffer and convert it to metres (Image::depth_m).
  bool read_depth = true;
  /// Draw sites (markers such as the spatula site): off, as a real camera
  /// would not see them.
  bool show_sites = false;
  /// Which EGL platforms to try for the headless context.
  EglContextOptions egl;

  /// False, with the bad value and its limit in `*error` (if not null), if a
  /// size is not positive or the EGL options allow no platform. The limit of
  /// the model's offscreen buffer is checked by Renderer::Create.
  bool IsValid(std::string* error) const;
};

/// The outcome of one Renderer::Render.
struct RenderResult {
  /// RGB, rows top-down, plus depth in m if RendererOptions::read_depth; empty
  /// on failure.
  vision::Image image;
  /// The pinhole model of the camera that took `image` (OpenCV convention, see
  /// vision/camera_model.h), posed from mjData cam_xpos / cam_xmat.
  vision::CameraModel camera;
  /// Empty on success; otherwise what went wrong.
  std::string message;

  bool ok() const { return !image.empty(); }
};

/// The outcome of Renderer::RenderSegmentation: which geom each pixel sees.
struct SegmentationResult {
  int width = 0;   ///< px
  int height = 0;  ///< px
  /// mjModel geom id per pixel, size width * height, row-major, rows top-down;
  /// -1 where no geom is seen (background or a non-geom decoration).
  std::vector<int> geom_id;
  /// Empty on success; otherwise what went wrong.
  std::string message;

  bool ok() const { return !geom_id.empty(); }
};

/// Why Renderer::Create failed, if it did.
enum class RendererStatus {
  kOk,
  kInvalidOptions,  ///< the caller's fault: bad options, or larger than the model allows
  kNoGlContext,     ///< EGL could not give an OpenGL context
  kNoFramebuffer,   ///< MuJoCo could not make its offscreen framebuffer
};

/// The outcome of Renderer::Create.
class Renderer;
struct RendererResult {
  std::unique_ptr<Renderer> renderer;  ///< null on failure
  RendererStatus status = RendererStatus::kOk;
  std::string message;  ///< how the GL context came up, or why it or the renderer did not
};

/// Off-screen MuJoCo renderer (MuJoCo 2.2 API) on its own headless EGL
/// context. Owns the mjvScene, mjvCamera, mjvOption and mjrContext, all freed
/// in the destructor while its GL context is current. Renders a model camera
/// into MuJoCo's offscreen framebuffer and reads it back.
///
/// A Renderer is tied to the mjModel it was created for (textures and meshes
/// are uploaded to the GL context), and to one thread at a time.
class Renderer {
 public:
  /// Creates the EGL context, then the MuJoCo scene and rendering context for
  /// `model`. Fails with a message, never crashes, if the options are invalid,
  /// the image is larger than the model's offscreen buffer
  /// (<visual><global offwidth offheight>), or EGL is unavailable.
  static RendererResult Create(const mjModel* model, const RendererOptions& options = {});

  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders model camera `camera_id` (0 <= id < ncam) with the state in
  /// `data` (mjv_updateScene reads positions computed by mj_forward or
  /// mj_kinematics + mj_camlight; call one first). `model` must be the model
  /// the renderer was created for.
  RenderResult Render(const mjModel* model, mjData* data, int camera_id);
  /// As above, for the camera named `camera_name`.
  RenderResult Render(const mjModel* model, mjData* data, const std::string& camera_name);

  /// Renders camera `camera_id` with MuJoCo's segmentation colouring and
  /// decodes which geom each pixel sees: ground truth for tests of vision.
  SegmentationResult RenderSegmentation(const mjModel* model, mjData* data, int camera_id);

  int width() const { return width_; }    ///< px
  int height() const { return height_; }  ///< px
  const EglContext& egl() const { return *egl_; }

 private:
  Renderer() = default;
  // Checks the model and camera id and makes the context current; on failure
  // returns the message.
  std::string Prepare(const mjModel* model, int camera_id);
  // mjv_updateScene for fixed camera `camera_id`, then mjr_render offscreen.
  void Draw(const mjModel* model, mjData* data, int camera_id);

  std::unique_ptr<EglContext> egl_;  // first member: destroyed last
  const mjModel* model_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  bool read_depth_ = true;
  bool scene_made_ = false;
  bool context_made_ = false;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
  std::vector<unsigned char> rgb_bottom_up_;  // mjr_readPixels output, rows bottom-up
  std::vector<float> depth_bottom_up_;        // in [0, 1], non-linear
};

/// The pinhole model of model camera `camera_id` for a `width` x `height` px
/// image: fovy from mjModel cam_fovy, pose from mjData cam_xpos / cam_xmat
/// (call mj_forward or mj_kinematics + mj_camlight first), converted from
/// MuJoCo's camera axes (looks along -z, +y up) to the OpenCV camera frame C
/// (+z forward, +x right, +y down): R_WC = R_W,mj * diag(1, -1, -1).
vision::CameraModel MakeCameraModel(const mjModel* model, const mjData* data, int camera_id,
                                    int width, int height);

/// Writes `image` (RGB, rows top-down) to `path` as an 8-bit PNG. False, with
/// the path and the reason in `*error`, if the image is empty or the file
/// cannot be written.
bool WritePng(const vision::Image& image, const std::string& path, std::string* error);

}  // namespace spatula::sim
