#include "sim/renderer.h"

#include <cmath>
#include <optional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "common/demand.h"
#include "sim/egl_context.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "test/test_models.h"

namespace spatula::sim {
namespace {

using ::testing::HasSubstr;

constexpr int kWidth = 640;
constexpr int kHeight = 480;
// A lit scene spans most of the 8-bit range; a blank or uniform frame (failed
// render, all clear colour) has a standard deviation near 0.
constexpr double kMinIntensityStdDev = 20.0;
// The grill is rgba 0.12 0.12 0.13: lit, it renders around 55 of 255; a
// mid-grey or brighter would mean wrong lighting or wrong pixels.
constexpr double kMaxGrillMeanIntensity = 90.0;
// The projection of a point and the centroid of the pixels that show it
// agree to a fraction of a pixel; 1 px leaves room for the patty's side band,
// which its silhouette includes.
constexpr double kProjectionTolerancePx = 1.0;
// 24-bit depth at 1.2 m with MuJoCo's near plane resolves ~10 um; 1 mm is
// far above that and far below a wrong conversion (cm to m).
constexpr double kDepthToleranceM = 1e-3;

// The kitchen at its home keyframe with the burger laid flat at (x, y).
struct Kitchen {
  ModelPtr model;
  DataPtr data;
  KitchenLayout layout;

  static Kitchen Load() {
    Kitchen k;
    std::string error;
    k.model = LoadModelFromFile(test::KitchenModelPath(), &error);
    SPATULA_DEMAND(k.model != nullptr);
    SPATULA_DEMAND(ResolveKitchenLayout(k.model.get(), "kitchen", &k.layout, &error));
    k.data = MakeData(k.model.get());
    mj_resetDataKeyframe(k.model.get(), k.data.get(), k.layout.home_key_id);
    mj_forward(k.model.get(), k.data.get());
    return k;
  }

  // Half the burger's thickness: the core cylinder of its body.
  double BurgerHalfThickness() const {
    const mjModel* m = model.get();
    const int b = layout.burger_body_id;
    for (int g = m->body_geomadr[b]; g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
      if (m->geom_type[g] == mjGEOM_CYLINDER && m->geom_contype[g] != 0) {
        return m->geom_size[3 * g + 1];
      }
    }
    return 0;
  }

  void PlaceBurger(double x, double y) {
    mjtNum* q = data->qpos + model->jnt_qposadr[layout.burger_joint_id];
    q[0] = x;
    q[1] = y;
    q[2] = layout.grill_height_m + BurgerHalfThickness();
    q[3] = 1;
    q[4] = q[5] = q[6] = 0;
    mj_forward(model.get(), data.get());
  }
};

double Intensity(const vision::Image& image, int u, int v) {
  const std::uint8_t* p = image.pixel(u, v);
  return (p[0] + p[1] + p[2]) / 3.0;
}

TEST(EglContextTest, HeadlessContextComesUp) {
  EglContextResult egl = CreateEglContext();
  ASSERT_NE(egl.context, nullptr) << egl.message;
  EXPECT_THAT(egl.message, HasSubstr("EGL"));
  EXPECT_FALSE(egl.context->gl_description().empty());
  std::string error;
  EXPECT_TRUE(egl.context->MakeCurrent(&error)) << error;
}

TEST(EglContextTest, SurfacelessFallbackAloneGivesAContext) {
  EglContextOptions options;
  options.try_device = false;
  EglContextResult egl = CreateEglContext(options);
  ASSERT_NE(egl.context, nullptr) << egl.message;
  EXPECT_EQ(egl.context->platform(), EglPlatform::kSurfaceless);
}

TEST(EglContextTest, TwoContextsOnOneDisplayOutliveEachOther) {
  EglContextResult first = CreateEglContext();
  ASSERT_NE(first.context, nullptr) << first.message;
  {
    EglContextResult second = CreateEglContext();
    ASSERT_NE(second.context, nullptr) << second.message;
  }
  // The display the two shared must still be initialised for the first.
  std::string error;
  EXPECT_TRUE(first.context->MakeCurrent(&error)) << error;
}

TEST(EglContextTest, NoPlatformAllowedIsAnErrorNotACrash) {
  EglContextOptions options;
  options.try_device = false;
  options.try_surfaceless = false;
  EglContextResult egl = CreateEglContext(options);
  EXPECT_EQ(egl.context, nullptr);
  EXPECT_THAT(egl.message, HasSubstr("allow no platform"));
}

TEST(RendererTest, ImageLargerThanTheOffscreenBufferIsRefused) {
  Kitchen k = Kitchen::Load();
  RendererOptions options;
  options.width = k.model->vis.global.offwidth + 1;
  RendererResult made = Renderer::Create(k.model.get(), options);
  EXPECT_EQ(made.renderer, nullptr);
  EXPECT_EQ(made.status, RendererStatus::kInvalidOptions);
  EXPECT_THAT(made.message, HasSubstr("larger than the model's offscreen buffer"));
  EXPECT_THAT(made.message, HasSubstr("offwidth"));
}

TEST(RendererTest, UnknownCameraIsNamed) {
  Kitchen k = Kitchen::Load();
  RendererResult made = Renderer::Create(k.model.get());
  ASSERT_NE(made.renderer, nullptr) << made.message;
  RenderResult frame = made.renderer->Render(k.model.get(), k.data.get(), "no_such_camera");
  EXPECT_FALSE(frame.ok());
  EXPECT_THAT(frame.message, HasSubstr("no camera 'no_such_camera'"));
}

TEST(RendererTest, OverheadViewIsNotUniformAndTheGrillIsDark) {
  Kitchen k = Kitchen::Load();
  k.PlaceBurger(0.85, -0.35);
  RendererResult made = Renderer::Create(k.model.get());
  ASSERT_NE(made.renderer, nullptr) << made.message;
  const RenderResult frame =
      made.renderer->Render(k.model.get(), k.data.get(), k.layout.overhead_camera_id);
  ASSERT_TRUE(frame.ok()) << frame.message;
  ASSERT_EQ(frame.image.width, kWidth);
  ASSERT_EQ(frame.image.height, kHeight);
  ASSERT_EQ(frame.image.rgb.size(), 3u * kWidth * kHeight);

  double sum = 0, sum2 = 0;
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      const double i = Intensity(frame.image, u, v);
      sum += i;
      sum2 += i * i;
    }
  }
  const double n = kWidth * kHeight;
  const double stddev = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_GT(stddev, kMinIntensityStdDev);

  // Which pixels are the grill: from MuJoCo's own segmentation render.
  const SegmentationResult seg =
      made.renderer->RenderSegmentation(k.model.get(), k.data.get(), k.layout.overhead_camera_id);
  ASSERT_TRUE(seg.ok()) << seg.message;
  double grill_sum = 0;
  int grill_px = 0;
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      if (seg.geom_id[v * kWidth + u] != k.layout.grill_geom_id) continue;
      grill_sum += Intensity(frame.image, u, v);
      ++grill_px;
    }
  }
  // The grill fills a large part of the view (the camera is above it).
  ASSERT_GT(grill_px, kWidth * kHeight / 5);
  EXPECT_LT(grill_sum / grill_px, kMaxGrillMeanIntensity);
}

TEST(RendererTest, CameraModelProjectsTheBurgerWhereItIsRendered) {
  Kitchen k = Kitchen::Load();
  // Off the image centre in both axes, so that a flipped row order or a
  // swapped axis would show.
  k.PlaceBurger(0.90, -0.40);
  RendererResult made = Renderer::Create(k.model.get());
  ASSERT_NE(made.renderer, nullptr) << made.message;
  const int cam = k.layout.overhead_camera_id;
  const RenderResult frame = made.renderer->Render(k.model.get(), k.data.get(), cam);
  ASSERT_TRUE(frame.ok()) << frame.message;
  const SegmentationResult seg = made.renderer->RenderSegmentation(k.model.get(), k.data.get(), cam);
  ASSERT_TRUE(seg.ok()) << seg.message;

  const mjModel* m = k.model.get();
  double su = 0, sv = 0;
  int count = 0;
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      const int g = seg.geom_id[v * kWidth + u];
      if (g >= 0 && m->geom_bodyid[g] == k.layout.burger_body_id) {
        su += u;
        sv += v;
        ++count;
      }
    }
  }
  ASSERT_GT(count, 0) << "the burger is not in view";
  const int b = k.layout.burger_body_id;
  const Eigen::Vector3d p_W(k.data->xpos[3 * b], k.data->xpos[3 * b + 1],
                            k.data->xpos[3 * b + 2] + k.BurgerHalfThickness());
  const std::optional<Eigen::Vector2d> uv = frame.camera.Project(p_W);
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), su / count, kProjectionTolerancePx);
  EXPECT_NEAR(uv->y(), sv / count, kProjectionTolerancePx);
}

TEST(RendererTest, DepthIsTheDistanceAlongTheOpticalAxis) {
  Kitchen k = Kitchen::Load();
  RendererResult made = Renderer::Create(k.model.get());
  ASSERT_NE(made.renderer, nullptr) << made.message;
  const int cam = k.layout.overhead_camera_id;
  const RenderResult frame = made.renderer->Render(k.model.get(), k.data.get(), cam);
  ASSERT_TRUE(frame.ok()) << frame.message;
  ASSERT_TRUE(frame.image.has_depth());
  const SegmentationResult seg = made.renderer->RenderSegmentation(k.model.get(), k.data.get(), cam);
  ASSERT_TRUE(seg.ok()) << seg.message;

  // Every 7th grill pixel: its ray meets the grill's top face at p_W, whose z
  // in the camera frame is the depth.
  int checked = 0;
  for (int i = 0; i < kWidth * kHeight; i += 7) {
    if (seg.geom_id[i] != k.layout.grill_geom_id) continue;
    const int u = i % kWidth, v = i / kWidth;
    const std::optional<Eigen::Vector3d> p_W =
        frame.camera.BackProjectToPlaneZ(Eigen::Vector2d(u, v), k.layout.grill_height_m);
    ASSERT_TRUE(p_W.has_value());
    const double z_C = (frame.camera.X_WC.inverse() * *p_W).z();
    ASSERT_NEAR(frame.image.depth(u, v), z_C, kDepthToleranceM) << "pixel " << u << ", " << v;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(RendererTest, CameraModelFollowsMujocoCameraAxes) {
  Kitchen k = Kitchen::Load();
  const mjModel* m = k.model.get();
  const int cam = k.layout.overhead_camera_id;
  const vision::CameraModel camera = MakeCameraModel(m, k.data.get(), cam, kWidth, kHeight);
  std::string error;
  EXPECT_TRUE(camera.IsValid(&error)) << error;
  EXPECT_DOUBLE_EQ(camera.fovy_deg, m->cam_fovy[cam]);
  // MuJoCo's camera looks along its -z; OpenCV's frame along +z.
  const Eigen::Vector3d forward_W = camera.X_WC.linear().col(2);
  const mjtNum* R = k.data->cam_xmat + 9 * cam;
  EXPECT_NEAR(forward_W.x(), -R[2], 1e-12);
  EXPECT_NEAR(forward_W.y(), -R[5], 1e-12);
  EXPECT_NEAR(forward_W.z(), -R[8], 1e-12);
  // A point straight ahead lands on the principal point.
  const Eigen::Vector3d ahead_W = camera.X_WC.translation() + 0.7 * forward_W;
  const std::optional<Eigen::Vector2d> uv = camera.Project(ahead_W);
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), 0.5 * (kWidth - 1), 1e-9);
  EXPECT_NEAR(uv->y(), 0.5 * (kHeight - 1), 1e-9);
}

TEST(WritePngTest, WritesTheImageRowsTopDown) {
  vision::Image image;
  image.width = 4;
  image.height = 3;
  image.rgb.assign(3 * 4 * 3, 0);
  image.rgb[0] = 255;                    // pixel (0, 0): red
  image.rgb[3 * (2 * 4 + 3) + 2] = 255;  // pixel (3, 2): blue
  const std::string path = ::testing::TempDir() + "spatula_write_png_test.png";
  std::string error;
  ASSERT_TRUE(WritePng(image, path, &error)) << error;
  const cv::Mat read = cv::imread(path, cv::IMREAD_COLOR);  // BGR
  ASSERT_EQ(read.cols, 4);
  ASSERT_EQ(read.rows, 3);
  EXPECT_EQ(read.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(read.at<cv::Vec3b>(2, 3), cv::Vec3b(255, 0, 0));
}

TEST(WritePngTest, UnwritablePathIsNamed) {
  vision::Image image;
  image.width = image.height = 2;
  image.rgb.assign(12, 128);
  std::string error;
  EXPECT_FALSE(WritePng(image, "/no/such/folder/out.png", &error));
  EXPECT_THAT(error, HasSubstr("cannot write /no/such/folder/out.png"));
}

}  // namespace
}  // namespace spatula::sim
