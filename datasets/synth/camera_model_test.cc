#include "datasets/synth/camera_model.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/base/math.h"
#include "core/camera/equidistant_camera.h"
#include "core/camera/pinhole_camera.h"

namespace ego::synth {
namespace {

TEST(CameraModelTest, FisheyeRoundTripsOverTheFieldOfView) {
  const SynthCamera camera = SynthCamera::Fisheye(640, 480, 110.0);
  const Status status = camera.Validate();
  ASSERT_TRUE(status.ok()) << status.message();
  const double max_theta = camera.MaxTheta();
  ASSERT_GT(max_theta, DegToRad(75.0));  // beyond the image diagonal
  int tested = 0;
  for (double theta = 0.0; theta <= 0.99 * max_theta; theta += 0.01) {
    for (double phi = -M_PI; phi < M_PI; phi += 0.1) {
      const Eigen::Vector3d ray(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                std::cos(theta));
      Eigen::Vector2d pixel;
      ASSERT_TRUE(camera.Project(3.7 * ray, &pixel)) << theta;
      Eigen::Vector3d back;
      ASSERT_TRUE(camera.Unproject(pixel, &back)) << theta;
      EXPECT_NEAR((back - ray).norm(), 0.0, 1e-9) << "theta " << theta << " phi " << phi;
      ++tested;
    }
  }
  EXPECT_GT(tested, 5000);
}

TEST(CameraModelTest, FisheyeHasTheRequestedHorizontalFieldOfView) {
  const SynthCamera camera = SynthCamera::Fisheye(640, 480, 110.0);
  Eigen::Vector3d left, right;
  ASSERT_TRUE(camera.Unproject(Eigen::Vector2d(-0.5, camera.cy), &left));
  ASSERT_TRUE(camera.Unproject(Eigen::Vector2d(639.5, camera.cy), &right));
  const double fov = RadToDeg(std::acos(left.dot(right)));
  EXPECT_NEAR(fov, 110.0, 0.5);
  // Distortion is real: a pinhole of the same focal length would see less.
  EXPECT_GT(std::abs(camera.k[0]) + std::abs(camera.k[1]), 0.0);
}

TEST(CameraModelTest, PinholeRoundTripsAndMatchesTheFormula) {
  const SynthCamera camera = SynthCamera::Pinhole(320, 240, 90.0);
  EXPECT_NEAR(camera.fx, 160.0, 1e-9);
  const Eigen::Vector3d point(0.4, -0.3, 2.0);
  Eigen::Vector2d pixel;
  ASSERT_TRUE(camera.Project(point, &pixel));
  EXPECT_NEAR(pixel.x(), 160.0 * 0.2 + 159.5, 1e-12);
  EXPECT_NEAR(pixel.y(), 160.0 * -0.15 + 119.5, 1e-12);
  Eigen::Vector3d back;
  ASSERT_TRUE(camera.Unproject(pixel, &back));
  EXPECT_NEAR((back - point.normalized()).norm(), 0.0, 1e-12);
  EXPECT_FALSE(camera.Project(Eigen::Vector3d(0.0, 0.0, -1.0), &pixel));
}

// The generator's camera is the math of core's pinhole and equidistant
// models: with the same parameters, projections and rays agree to rounding
// (the last bits differ, which is why the renderer keeps its own camera: see
// camera_model.h).
TEST(CameraModelTest, AgreesWithCoreModelsOfTheSameParameters) {
  for (const bool fisheye : {true, false}) {
    const SynthCamera camera =
        fisheye ? SynthCamera::Fisheye(640, 480, 110.0) : SynthCamera::Pinhole(640, 480, 110.0);
    EquidistantCamera::Params params;
    params << camera.fx, camera.fy, camera.cx, camera.cy, camera.k[0], camera.k[1], camera.k[2],
        camera.k[3];
    const EquidistantCamera core_fisheye(camera.width, camera.height, params);
    const PinholeCamera core_pinhole(camera.width, camera.height, camera.fx, camera.fy, camera.cx,
                                     camera.cy);
    int tested = 0;
    for (int y = 0; y < camera.height; y += 7) {
      for (int x = 0; x < camera.width; x += 7) {
        const Eigen::Vector2d pixel(x, y);
        Eigen::Vector3d ray, core_ray;
        ASSERT_TRUE(camera.Unproject(pixel, &ray));
        ASSERT_TRUE(fisheye ? core_fisheye.Unproject(pixel, &core_ray)
                            : core_pinhole.Unproject(pixel, &core_ray));
        EXPECT_NEAR((ray - core_ray).norm(), 0.0, 1e-12) << x << ", " << y;
        const Eigen::Vector3d point = 2.5 * ray;
        Eigen::Vector2d projected, core_projected;
        ASSERT_TRUE(camera.Project(point, &projected));
        ASSERT_TRUE(fisheye ? core_fisheye.Project(point, &core_projected)
                            : core_pinhole.Project(point, &core_projected));
        EXPECT_NEAR((projected - core_projected).norm(), 0.0, 1e-9) << x << ", " << y;
        ++tested;
      }
    }
    EXPECT_GT(tested, 6000);
  }
}

TEST(CameraModelTest, CheckRejectsFisheyeCornersBeyondTheModel) {
  SynthCamera camera = SynthCamera::Fisheye(640, 480, 110.0);
  camera.fx = camera.fy = 60.0;  // corners would need theta far beyond 100 degrees
  const Status status = camera.Validate();
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(status.message().empty());
}

}  // namespace
}  // namespace ego::synth
