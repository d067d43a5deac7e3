#include "datasets/synth/renderer.h"

#include <cmath>

#include <gtest/gtest.h>

#include "datasets/synth/scenario.h"

namespace ego::synth {
namespace {

// One white box on a uniform dark backdrop, seen by a camera at the origin
// looking along +z (the pose is the identity, so world = camera frame). The
// box reaches past the optical axis on the left and top, so its front-top-left
// corner (-0.3, -0.2, 4) is a silhouette corner (no side face shows beyond it).
Scene BoxOnBackdrop() {
  Scene scene;
  const int white = scene.AddTexture(Texture(cv::Mat1f(8, 8, 1.0f), 0.1));
  const int material = scene.AddMaterial({white, 1.0f, Eigen::Vector2d::Zero()});
  scene.AddAxisBox({-0.3, -0.2, 4.0}, {1.5, 1.2, 5.0}, material, material);
  scene.lighting.ambient = 1.0;
  scene.lighting.diffuse = 0.0;
  scene.sky.horizon = scene.sky.zenith = 0.1;
  scene.sky.cloud_contrast = 0.0;
  scene.sky.sun_glow = 0.0;
  scene.Build();
  return scene;
}

RenderOptions CleanOptions(int threads) {
  RenderOptions options;
  options.num_threads = threads;
  options.vignetting = 0.0;
  return options;
}

TEST(RendererTest, BoxEdgesLandWherePinholeProjectsThem) {
  const Scene scene = BoxOnBackdrop();
  RenderOptions options = CleanOptions(2);
  options.supersampling = 4;  // area coverage: the 50 % level crossing is the true edge
  const SynthCamera camera = SynthCamera::Pinhole(320, 240, 70.0);
  Renderer renderer(scene, camera, options);
  const RenderedFrame frame = renderer.RenderFrame(SE3d(), 0.0, 0);
  Eigen::Vector2d corner;
  ASSERT_TRUE(camera.Project(Eigen::Vector3d(-0.3, -0.2, 4.0), &corner));
  const double mid = 0.5 * (255.0 * 0.1 + 255.0);
  // Left edge: along rows below the corner, the crossing column is corner.x().
  for (int row = static_cast<int>(corner.y()) + 4; row < corner.y() + 30; row += 5) {
    int x = static_cast<int>(corner.x()) - 5;
    while (frame.image(row, x + 1) < mid) ++x;
    const double a = frame.image(row, x), b = frame.image(row, x + 1);
    // Pixel x averages [x - 0.5, x + 0.5]: its value is half way at the edge.
    EXPECT_NEAR(x + (mid - a) / (b - a), corner.x(), 0.35) << "row " << row;
  }
  // Top edge: along columns right of the corner.
  for (int col = static_cast<int>(corner.x()) + 4; col < corner.x() + 30; col += 5) {
    int y = static_cast<int>(corner.y()) - 5;
    while (frame.image(y + 1, col) < mid) ++y;
    const double a = frame.image(y, col), b = frame.image(y + 1, col);
    EXPECT_NEAR(y + (mid - a) / (b - a), corner.y(), 0.35) << "col " << col;
  }
  // Depth: the front face is at z = 4 exactly; the backdrop has depth 0.
  EXPECT_NEAR(frame.depth(static_cast<int>(corner.y()) + 10, static_cast<int>(corner.x()) + 10),
              4.0f, 1e-5);
  EXPECT_EQ(frame.depth(5, 5), 0.0f);
}

TEST(RendererTest, BoxEdgesLandWhereFisheyeProjectsThem) {
  const Scene scene = BoxOnBackdrop();
  const SynthCamera camera = SynthCamera::Fisheye(320, 240, 110.0);
  Renderer renderer(scene, camera, CleanOptions(2));
  // Rotate the camera so the box sits off-centre, where distortion is strong.
  const SE3d world_from_cam(Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()) *
                                               Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())),
                            Eigen::Vector3d::Zero());
  const RenderedFrame frame = renderer.RenderFrame(world_from_cam, 0.0, 0);
  const SE3d cam_from_world = world_from_cam.inverse();
  int checked = 0;
  // Points along the top and left edges: 1.5 px inside is bright, 1.5 px outside dark.
  for (double f = 0.05; f <= 0.95; f += 0.05) {
    for (const bool top : {true, false}) {
      const Eigen::Vector3d edge_point = top ? Eigen::Vector3d(-0.3 + f * 1.8, -0.2, 4.0)
                                             : Eigen::Vector3d(-0.3, -0.2 + f * 1.4, 4.0);
      Eigen::Vector2d pixel, pixel_next;
      const Eigen::Vector3d step = top ? Eigen::Vector3d(0.01, 0, 0) : Eigen::Vector3d(0, 0.01, 0);
      ASSERT_TRUE(camera.Project(cam_from_world * edge_point, &pixel));
      ASSERT_TRUE(camera.Project(cam_from_world * (edge_point + step), &pixel_next));
      const Eigen::Vector2d along = (pixel_next - pixel).normalized();
      // Inward normal in the image: towards the box interior.
      Eigen::Vector2d inward(-along.y(), along.x());
      Eigen::Vector2d probe;
      ASSERT_TRUE(camera.Project(
          cam_from_world *
              (edge_point + (top ? Eigen::Vector3d(0, 0.05, 0) : Eigen::Vector3d(0.05, 0, 0))),
          &probe));
      if (inward.dot(probe - pixel) < 0.0) inward = -inward;
      const Eigen::Vector2d inside = pixel + 1.5 * inward, outside = pixel - 1.5 * inward;
      const int xi = static_cast<int>(std::lround(inside.x())),
                yi = static_cast<int>(std::lround(inside.y()));
      const int xo = static_cast<int>(std::lround(outside.x())),
                yo = static_cast<int>(std::lround(outside.y()));
      ASSERT_TRUE(xi >= 0 && yi >= 0 && xi < 320 && yi < 240 && xo >= 0 && yo >= 0 && xo < 320 &&
                  yo < 240);
      EXPECT_GT(frame.image(yi, xi), 200) << "inside at " << inside.transpose();
      EXPECT_LT(frame.image(yo, xo), 60) << "outside at " << outside.transpose();
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

// Bilinear sample of an 8-bit image; false outside.
bool SampleImage(const cv::Mat1b& image, const Eigen::Vector2d& p, double* value) {
  const int x0 = static_cast<int>(std::floor(p.x())), y0 = static_cast<int>(std::floor(p.y()));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= image.cols || y0 + 1 >= image.rows) return false;
  const double fx = p.x() - x0, fy = p.y() - y0;
  *value = (1 - fy) * ((1 - fx) * image(y0, x0) + fx * image(y0, x0 + 1)) +
           fy * ((1 - fx) * image(y0 + 1, x0) + fx * image(y0 + 1, x0 + 1));
  return true;
}

TEST(RendererTest, DepthAndTruePoseWarpOneFrameOntoTheNext) {
  ScenarioOptions scenario_options;
  scenario_options.name = "street_walk";
  scenario_options.num_frames = 120;
  scenario_options.texture_size = 512;
  StatusOr<Scenario> scenario = BuildScenario(scenario_options);
  ASSERT_TRUE(scenario.ok()) << scenario.status().ToString();
  const HeadTrajectory& trajectory = scenario->trajectory;
  // The frame pair with the largest rotation among the first 100 frames.
  int k = 0;
  double largest = 0.0;
  for (int i = 0; i < 100; ++i) {
    const double angle = AngularDistance(trajectory.WorldFromCam(i).rotation(),
                                         trajectory.WorldFromCam(i + 1).rotation());
    if (angle > largest) {
      largest = angle;
      k = i;
    }
  }
  const SynthCamera camera = DefaultHeadCamera(320, 240, true);
  RenderOptions options = CleanOptions(2);
  options.supersampling = 2;
  Renderer renderer(scenario->world->scene, camera, options);
  const RenderedFrame a =
      renderer.RenderFrame(trajectory.WorldFromCam(k), trajectory.FrameTime(k), k);
  const RenderedFrame b =
      renderer.RenderFrame(trajectory.WorldFromCam(k + 1), trajectory.FrameTime(k + 1), k + 1);
  const SE3d next_from_this = trajectory.WorldFromCam(k + 1).inverse() * trajectory.WorldFromCam(k);
  double warp_error = 0.0, identity_error = 0.0;
  int count = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const float depth = a.depth(y, x);
      if (depth <= 0.0f) continue;
      Eigen::Vector3d ray;
      ASSERT_TRUE(camera.Unproject(Eigen::Vector2d(x, y), &ray));
      const Eigen::Vector3d point_in_next = next_from_this * (ray * (depth / ray.z()));
      Eigen::Vector2d pixel;
      double warped = 0.0;
      if (!camera.Project(point_in_next, &pixel) || !SampleImage(b.image, pixel, &warped)) continue;
      warp_error += std::abs(warped - a.image(y, x));
      identity_error += std::abs(static_cast<double>(b.image(y, x)) - a.image(y, x));
      ++count;
    }
  }
  ASSERT_GT(count, 240 * 320 / 2);
  warp_error /= count;
  identity_error /= count;
  EXPECT_LT(warp_error, 0.3 * identity_error) << "rotation " << largest * 180 / M_PI << " deg";
  EXPECT_LT(warp_error, 4.0);
}

TEST(RendererTest, SameSeedRendersIdenticalBytesWithAnyThreadCount) {
  ScenarioOptions scenario_options;
  scenario_options.name = "corridor_walk";
  scenario_options.num_frames = 60;
  scenario_options.texture_size = 256;
  StatusOr<Scenario> scenario = BuildScenario(scenario_options);
  ASSERT_TRUE(scenario.ok()) << scenario.status().ToString();
  const HeadTrajectory& trajectory = scenario->trajectory;
  auto render = [&](int threads, int frame) {
    RenderOptions options;
    options.num_threads = threads;
    options.motion_blur = true;
    options.blur_samples = 3;
    options.sensor_noise = true;
    options.exposure_drift = true;
    Renderer renderer(scenario->world->scene, DefaultHeadCamera(160, 120, true), options);
    return renderer.RenderFrame([&](double t) { return trajectory.WorldFromCamAt(t); },
                                trajectory.FrameTime(frame), frame);
  };
  const RenderedFrame one = render(1, 30), two = render(2, 30), three = render(3, 30);
  EXPECT_EQ(cv::norm(one.image, two.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(one.image, three.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(one.depth, two.depth, cv::NORM_INF), 0.0);
  // And the frame is not trivially constant, and noise differs between frames.
  cv::Scalar mean, stddev;
  cv::meanStdDev(one.image, mean, stddev);
  EXPECT_GT(stddev[0], 10.0);
  EXPECT_GT(cv::norm(render(1, 31).image, one.image, cv::NORM_L1), 0.0);
}

TEST(RendererTest, ExposureDriftStaysWithinItsAmplitude) {
  const Scene scene = BoxOnBackdrop();
  RenderOptions options = CleanOptions(1);
  options.exposure_drift = true;
  options.drift_amplitude = 0.1;
  Renderer renderer(scene, SynthCamera::Pinhole(32, 24, 60.0), options);
  double lo = 10.0, hi = 0.0;
  for (double t = 0.0; t < 300.0; t += 0.5) {
    lo = std::min(lo, renderer.ExposureGain(t));
    hi = std::max(hi, renderer.ExposureGain(t));
    EXPECT_LT(std::abs(renderer.ExposureGain(t + 1.0 / 30) - renderer.ExposureGain(t)),
              0.002);  // slow
  }
  EXPECT_GE(lo, 0.9 - 1e-12);
  EXPECT_LE(hi, 1.1 + 1e-12);
  EXPECT_GT(hi - lo, 0.1);
}

}  // namespace
}  // namespace ego::synth
