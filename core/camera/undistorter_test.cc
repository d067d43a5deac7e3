#include "core/camera/undistorter.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "core/camera/camera_presets.h"

namespace ego {
namespace {

CameraModel GoProAt960() { return *MakeCameraModel(*CameraPreset("gopro-hero3-wide", 960, 540)); }

// Renders what `camera` sees of a world given as brightness per ray.
cv::Mat Render(const CameraModel& camera,
               const std::function<float(const Eigen::Vector3d&)>& brightness) {
  cv::Mat image(camera.height(), camera.width(), CV_32FC1, cv::Scalar(0));
  for (int v = 0; v < camera.height(); ++v) {
    for (int u = 0; u < camera.width(); ++u) {
      Eigen::Vector3d ray;
      if (camera.Unproject(Eigen::Vector2d(u, v), &ray)) image.at<float>(v, u) = brightness(ray);
    }
  }
  return image;
}

// The image of a 3D line is the set of rays in the plane through the camera
// centre and the line; a soft stripe of `half_width` radians around it.
std::function<float(const Eigen::Vector3d&)> LineWorld(const Eigen::Vector3d& plane_normal,
                                                       double half_width) {
  const Eigen::Vector3d n = plane_normal.normalized();
  return [n, half_width](const Eigen::Vector3d& ray) {
    return static_cast<float>(255.0 * std::max(0.0, 1.0 - std::abs(n.dot(ray)) / half_width));
  };
}

// Largest distance (pixels, vertical) of the stripe's per-column centroids
// from their least-squares straight line.
double StripeStraightness(const cv::Mat& image, int* columns_used) {
  std::vector<Eigen::Vector2d> centroids;
  for (int u = 0; u < image.cols; ++u) {
    double weight = 0.0, weighted_v = 0.0;
    for (int v = 0; v < image.rows; ++v) {
      const double w = image.at<float>(v, u);
      weight += w;
      weighted_v += w * v;
    }
    if (weight > 200.0) centroids.emplace_back(u, weighted_v / weight);
  }
  *columns_used = static_cast<int>(centroids.size());
  Eigen::MatrixXd a(centroids.size(), 2);
  Eigen::VectorXd b(centroids.size());
  for (size_t i = 0; i < centroids.size(); ++i) {
    a(i, 0) = centroids[i].x();
    a(i, 1) = 1.0;
    b(i) = centroids[i].y();
  }
  const Eigen::Vector2d line = a.colPivHouseholderQr().solve(b);
  return (a * line - b).cwiseAbs().maxCoeff();
}

TEST(UndistorterTest, ChoosesACroppedWorkingCameraForAWideFisheye) {
  StatusOr<Undistorter> undistorter = Undistorter::Create(GoProAt960(), UndistortOptions{});
  ASSERT_TRUE(undistorter.ok()) << undistorter.status().ToString();
  const PinholeCamera& working = undistorter->working_camera();
  EXPECT_EQ(working.width(), 640);
  EXPECT_EQ(working.height(), 360);
  EXPECT_EQ(working.fx(), working.fy());
  // 100 degrees across: the cap, well inside the fisheye's 122.6.
  const double hfov = 2.0 * std::atan(320.0 / working.fx()) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(hfov, 100.0, 1e-9);
}

TEST(UndistorterTest, StraightLinesBecomeStraight) {
  const CameraModel source = GoProAt960();
  const Undistorter undistorter = *Undistorter::Create(source, UndistortOptions{});
  // The line through (0, 0.35, 1) with direction (1, 0.2, 0): below the
  // centre and sloped, where the fisheye bends it most visibly.
  const Eigen::Vector3d normal =
      Eigen::Vector3d(0.0, 0.35, 1.0).cross(Eigen::Vector3d(1.0, 0.2, 0.0));
  const cv::Mat source_image = Render(source, LineWorld(normal, 0.008));
  cv::Mat working_image;
  undistorter.Apply(source_image, &working_image);
  ASSERT_EQ(working_image.cols, 640);
  ASSERT_EQ(working_image.rows, 360);
  ASSERT_EQ(working_image.type(), CV_32FC1);

  int source_columns = 0, working_columns = 0;
  const double source_deviation = StripeStraightness(source_image, &source_columns);
  const double working_deviation = StripeStraightness(working_image, &working_columns);
  // The stripe crosses both images from side to side...
  EXPECT_GT(source_columns, 900);
  EXPECT_GT(working_columns, 600);
  // ...bent in the fisheye image and straight in the working image.
  EXPECT_GT(source_deviation, 5.0);
  EXPECT_LT(working_deviation, 0.15);
}

TEST(UndistorterTest, WorkingPixelsSeeTheSourceRays) {
  const CameraModel source = GoProAt960();
  const Undistorter undistorter = *Undistorter::Create(source, UndistortOptions{});
  const PinholeCamera& working = undistorter.working_camera();
  for (int v = 0; v < working.height(); v += 7) {
    for (int u = 0; u < working.width(); u += 7) {
      Eigen::Vector3d working_ray, source_ray;
      ASSERT_TRUE(working.Unproject(Eigen::Vector2d(u, v), &working_ray));
      const cv::Point2f source_pixel = undistorter.SourcePixel(u, v);
      ASSERT_GE(source_pixel.x, -0.5f);
      ASSERT_TRUE(source.Unproject(Eigen::Vector2d(source_pixel.x, source_pixel.y), &source_ray));
      EXPECT_LT(std::acos(std::min(1.0, working_ray.dot(source_ray))), 2e-6)
          << "working pixel " << u << "," << v;
    }
  }
}

TEST(UndistorterTest, ResamplesTheImageThroughTheMaps) {
  const CameraModel source = GoProAt960();
  const Undistorter undistorter = *Undistorter::Create(source, UndistortOptions{});
  const auto smooth_world = [](const Eigen::Vector3d& ray) {
    return static_cast<float>(128.0 + 100.0 * std::sin(6.0 * ray.x()) * std::cos(6.0 * ray.y()));
  };
  cv::Mat working_image;
  undistorter.Apply(Render(source, smooth_world), &working_image);
  const cv::Mat expected = Render(CameraModel(undistorter.working_camera()), smooth_world);
  double max_error = 0.0;
  for (int v = 0; v < expected.rows; ++v) {
    for (int u = 0; u < expected.cols; ++u) {
      max_error = std::max<double>(
          max_error, std::abs(working_image.at<float>(v, u) - expected.at<float>(v, u)));
    }
  }
  EXPECT_LT(max_error, 0.2);
}

// A pinhole source whose field of view is inside the cap is worked on as it
// is: the same camera, the image copied, not resampled.
void ExpectKeptAsItIs(const PinholeCamera& pinhole) {
  const Undistorter undistorter = *Undistorter::Create(CameraModel(pinhole), UndistortOptions{});
  EXPECT_EQ(undistorter.working_camera().width(), pinhole.width());
  EXPECT_EQ(undistorter.working_camera().height(), pinhole.height());
  EXPECT_DOUBLE_EQ(undistorter.working_camera().fx(), pinhole.fx());
  cv::Mat image(pinhole.height(), pinhole.width(), CV_8UC1);
  cv::randu(image, 0, 256);
  cv::Mat copy;
  undistorter.Apply(image, &copy);
  EXPECT_EQ(cv::norm(image, copy, cv::NORM_INF), 0.0);
}

TEST(UndistorterTest, KeepsANarrowPinholeAsItIs) {
  ExpectKeptAsItIs(PinholeCamera(640, 480, 500.0, 500.0, 319.5, 239.5));
}

// A video narrower than the working width is worked on at its own size,
// not resampled larger.
TEST(UndistorterTest, KeepsASmallVideoAtItsOwnSize) {
  ExpectKeptAsItIs(PinholeCamera(160, 120, 125.0, 125.0, 79.5, 59.5));
}

TEST(UndistorterTest, RejectsBadOptions) {
  UndistortOptions options;
  options.working_width = 0;
  EXPECT_FALSE(Undistorter::Create(GoProAt960(), options).ok());
  options = UndistortOptions{};
  options.max_horizontal_fov_deg = 180.0;
  StatusOr<Undistorter> failed = Undistorter::Create(GoProAt960(), options);
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.status().message().find("max_horizontal_fov_deg"), std::string::npos);
}

}  // namespace
}  // namespace ego
