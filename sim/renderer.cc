#include "sim/renderer.h"

#include <algorithm>
#include <exception>

// OpenCV only here, for the PNG encoder: libopencv-dev is already a project
// dependency (vision/), so the PNG writer costs no new package; it stays out
// of every sim/ header.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/demand.h"

namespace spatula::sim {
namespace {

std::string Size(int width, int height) {
  return std::to_string(width) + " x " + std::to_string(height) + " px";
}

// Copies rows of `row_bytes` bytes from a bottom-up buffer into a top-down
// one (OpenGL's origin is the bottom-left pixel, images' the top-left).
template <typename T>
void FlipRows(const std::vector<T>& bottom_up, int width, int height, int channels,
              std::vector<T>* top_down) {
  const std::size_t row = static_cast<std::size_t>(width) * channels;
  top_down->resize(row * height);
  for (int v = 0; v < height; ++v) {
    std::copy_n(bottom_up.data() + (height - 1 - v) * row, row, top_down->data() + v * row);
  }
}

}  // namespace

bool RendererOptions::IsValid(std::string* error) const {
  std::string message;
  if (width <= 0 || height <= 0) {
    message = "renderer image size " + Size(width, height) + " must be positive";
  } else if (max_geoms <= 0) {
    message = "renderer max_geoms = " + std::to_string(max_geoms) + " must be positive";
  } else if (!egl.IsValid(&message)) {
    // message set
  }
  if (message.empty()) return true;
  if (error != nullptr) *error = message;
  return false;
}

RendererResult Renderer::Create(const mjModel* model, const RendererOptions& options) {
  SPATULA_DEMAND(model != nullptr);
  RendererResult result;
  result.status = RendererStatus::kInvalidOptions;
  if (!options.IsValid(&result.message)) return result;

  // MuJoCo renders off-screen into a framebuffer of the model's size.
  const int off_width = model->vis.global.offwidth;
  const int off_height = model->vis.global.offheight;
  if (options.width > off_width || options.height > off_height) {
    result.message = "requested image " + Size(options.width, options.height) +
                     " is larger than the model's offscreen buffer " +
                     Size(off_width, off_height) + "; raise <visual><global offwidth=\"" +
                     std::to_string(std::max(options.width, off_width)) + "\" offheight=\"" +
                     std::to_string(std::max(options.height, off_height)) +
                     "\"/> in the MJCF or request a smaller image";
    return result;
  }

  EglContextResult egl = CreateEglContext(options.egl);
  result.status = RendererStatus::kNoGlContext;
  result.message = egl.message;
  if (!egl.context) return result;
  result.status = RendererStatus::kNoFramebuffer;

  std::unique_ptr<Renderer> r(new Renderer());
  r->egl_ = std::move(egl.context);
  r->model_ = model;
  r->width_ = options.width;
  r->height_ = options.height;
  r->read_depth_ = options.read_depth;

  mjv_defaultCamera(&r->camera_);
  mjv_defaultOption(&r->option_);
  if (!options.show_sites) std::fill_n(r->option_.sitegroup, mjNGROUP, 0);
  mjv_defaultScene(&r->scene_);
  mjv_makeScene(model, &r->scene_, options.max_geoms);
  r->scene_made_ = true;
  mjr_defaultContext(&r->context_);
  mjr_makeContext(model, &r->context_, mjFONTSCALE_150);
  r->context_made_ = true;

  // Render to MuJoCo's framebuffer object: there is no window surface.
  mjr_setBuffer(mjFB_OFFSCREEN, &r->context_);
  if (r->context_.currentBuffer != mjFB_OFFSCREEN || r->context_.offFBO == 0) {
    result.message += "; MuJoCo could not make its offscreen framebuffer (mjr_setBuffer)";
    return result;
  }
  if (r->context_.offWidth < options.width || r->context_.offHeight < options.height) {
    result.message += "; MuJoCo's offscreen buffer is " +
                      Size(r->context_.offWidth, r->context_.offHeight) + ", smaller than " +
                      Size(options.width, options.height);
    return result;
  }
  const std::size_t pixels = static_cast<std::size_t>(options.width) * options.height;
  r->rgb_bottom_up_.resize(3 * pixels);
  if (options.read_depth) r->depth_bottom_up_.resize(pixels);
  result.renderer = std::move(r);
  result.status = RendererStatus::kOk;
  return result;
}

Renderer::~Renderer() {
  // MuJoCo frees GL objects, so its context must be current (egl_ goes last).
  std::string ignored;
  const bool current = egl_ && egl_->MakeCurrent(&ignored);
  if (context_made_ && current) mjr_freeContext(&context_);
  if (scene_made_) mjv_freeScene(&scene_);
}

std::string Renderer::Prepare(const mjModel* model, int camera_id) {
  if (model != model_) {
    return "Render: this Renderer was created for another mjModel (its meshes and textures "
           "are on the GPU); create one per model";
  }
  if (camera_id < 0 || camera_id >= model->ncam) {
    return "Render: camera id " + std::to_string(camera_id) + " is not in [0, " +
           std::to_string(model->ncam) + ") (the model's cameras)";
  }
  std::string error;
  if (!egl_->MakeCurrent(&error)) return "Render: " + error;
  return "";
}

void Renderer::Draw(const mjModel* model, mjData* data, int camera_id) {
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = camera_id;
  mjv_updateScene(model, data, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(rgb_bottom_up_.data(), read_depth_ ? depth_bottom_up_.data() : nullptr,
                 viewport, &context_);
}

RenderResult Renderer::Render(const mjModel* model, mjData* data, int camera_id) {
  SPATULA_DEMAND(model != nullptr && data != nullptr);
  RenderResult result;
  result.message = Prepare(model, camera_id);
  if (!result.message.empty()) return result;

  Draw(model, data, camera_id);
  vision::Image& image = result.image;
  image.width = width_;
  image.height = height_;
  FlipRows(rgb_bottom_up_, width_, height_, 3, &image.rgb);
  if (read_depth_) {
    // The depth buffer holds d = (1/n - 1/z) / (1/n - 1/f) for eye depth z
    // (glFrustum with near n, far f); invert it. n and f are what MuJoCo used:
    // m->vis.map.znear / zfar times m->stat.extent.
    const double n = scene_.camera[0].frustum_near;
    const double f = scene_.camera[0].frustum_far;
    FlipRows(depth_bottom_up_, width_, height_, 1, &image.depth_m);
    for (float& d : image.depth_m) d = static_cast<float>(n * f / (f - d * (f - n)));
  }
  result.camera = MakeCameraModel(model, data, camera_id, width_, height_);
  return result;
}

RenderResult Renderer::Render(const mjModel* model, mjData* data, const std::string& camera_name) {
  SPATULA_DEMAND(model != nullptr);
  const int id = mj_name2id(model, mjOBJ_CAMERA, camera_name.c_str());
  if (id < 0) {
    RenderResult result;
    result.message = "Render: the model has no camera '" + camera_name + "'";
    return result;
  }
  return Render(model, data, id);
}

SegmentationResult Renderer::RenderSegmentation(const mjModel* model, mjData* data,
                                                int camera_id) {
  SPATULA_DEMAND(model != nullptr && data != nullptr);
  SegmentationResult result;
  result.message = Prepare(model, camera_id);
  if (!result.message.empty()) return result;

  // IDCOLOR paints scene geom i unlit in colour i + 1 (R low byte first).
  scene_.flags[mjRND_SEGMENT] = 1;
  scene_.flags[mjRND_IDCOLOR] = 1;
  Draw(model, data, camera_id);
  scene_.flags[mjRND_SEGMENT] = 0;
  scene_.flags[mjRND_IDCOLOR] = 0;

  std::vector<unsigned char> rgb;
  FlipRows(rgb_bottom_up_, width_, height_, 3, &rgb);
  result.width = width_;
  result.height = height_;
  result.geom_id.resize(static_cast<std::size_t>(width_) * height_);
  for (std::size_t i = 0; i < result.geom_id.size(); ++i) {
    const int segid = rgb[3 * i] + (rgb[3 * i + 1] << 8) + (rgb[3 * i + 2] << 16) - 1;
    int id = -1;
    if (segid >= 0 && segid < scene_.ngeom && scene_.geoms[segid].objtype == mjOBJ_GEOM) {
      id = scene_.geoms[segid].objid;
    }
    result.geom_id[i] = id;
  }
  return result;
}

vision::CameraModel MakeCameraModel(const mjModel* model, const mjData* data, int camera_id,
                                    int width, int height) {
  SPATULA_DEMAND(model != nullptr && data != nullptr);
  SPATULA_DEMAND(camera_id >= 0 && camera_id < model->ncam);
  vision::CameraModel camera;
  camera.width = width;
  camera.height = height;
  camera.fovy_deg = model->cam_fovy[camera_id];
  // cam_xmat is row-major with the camera's x, y, z axes as columns; MuJoCo's
  // camera looks along -z with +y up, the OpenCV frame along +z with +y down.
  Eigen::Matrix3d R_WMj;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R_WMj(i, j) = data->cam_xmat[9 * camera_id + 3 * i + j];
  }
  camera.X_WC.linear() = R_WMj * Eigen::Vector3d(1, -1, -1).asDiagonal();
  camera.X_WC.translation() = Eigen::Vector3d(data->cam_xpos[3 * camera_id + 0],
                                              data->cam_xpos[3 * camera_id + 1],
                                              data->cam_xpos[3 * camera_id + 2]);
  return camera;
}

bool WritePng(const vision::Image& image, const std::string& path, std::string* error) {
  SPATULA_DEMAND(error != nullptr);
  if (image.empty() ||
      image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * image.height) {
    *error = "cannot write " + path + ": the image is empty or its size is inconsistent";
    return false;
  }
  // OpenCV stores BGR.
  const cv::Mat rgb(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  // Encode in memory, so that the file is a PNG whatever its name ends in.
  std::vector<std::uint8_t> png;
  try {
    if (!cv::imencode(".png", bgr, png)) png.clear();
  } catch (const std::exception& e) {
    *error = "cannot write " + path + ": PNG encoding failed: " + e.what();
    return false;
  }
  if (png.empty()) {
    *error = "cannot write " + path + ": PNG encoding failed";
    return false;
  }
  // Atomically: a reader (a report, a viewer) never sees half an image.
  if (!WriteFileAtomically(path, std::string(png.begin(), png.end()), error)) {
    *error += " (does the folder exist and is it writable?)";
    return false;
  }
  return true;
}

}  // namespace spatula::sim
