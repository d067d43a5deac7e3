#include "core/engine/two_view_initializer.h"

#include <gtest/gtest.h>

#include <random>

#include "core/base/math.h"

namespace ego {
namespace {

// Corners of points 2-6 units in front of the reference, seen again after
// `current_from_reference`.
void MakeTracks(const PinholeCamera& camera, const SE3d& current_from_reference,
                std::vector<cv::Point2f>* reference, std::vector<cv::Point2f>* current) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> depth(2.0, 6.0);
  while (reference->size() < 200) {
    const double z = depth(random);
    const Eigen::Vector3d p(u(random) * 0.6 * z, u(random) * 0.45 * z, z);
    Eigen::Vector2d a;
    Eigen::Vector2d b;
    if (!camera.Project(p, &a) || !camera.Project(current_from_reference * p, &b)) continue;
    if (a.x() < 0 || a.y() < 0 || a.x() >= camera.width() || a.y() >= camera.height()) continue;
    reference->emplace_back(static_cast<float>(a.x()), static_cast<float>(a.y()));
    current->emplace_back(static_cast<float>(b.x()), static_cast<float>(b.y()));
  }
}

TEST(TwoViewGeometryTest, RecoversTheMotionOfASidewaysStep) {
  const PinholeCamera camera(640, 480, 400.0, 400.0, 320.0, 240.0);
  const SO3d rotation = SO3d::Exp(Eigen::Vector3d(0.0, DegToRad(3.0), 0.0));
  const SE3d current_from_reference(rotation, Eigen::Vector3d(-0.4, 0.0, 0.05));
  std::vector<cv::Point2f> reference;
  std::vector<cv::Point2f> current;
  MakeTracks(camera, current_from_reference, &reference, &current);
  const std::optional<TwoViewStart> start = TwoViewGeometry(reference, current, camera);
  ASSERT_TRUE(start);
  EXPECT_LT(RadToDeg(AngularDistance(start->current_from_reference.rotation(), rotation)), 0.2);
  const Eigen::Vector3d direction = start->current_from_reference.translation().normalized();
  EXPECT_GT(direction.dot(current_from_reference.translation().normalized()), 0.999);
  ASSERT_GE(start->points.size(), 30u);
  double mean = 0.0;
  for (const auto& point : start->points) mean += point.second;
  EXPECT_NEAR(mean / static_cast<double>(start->points.size()), 1.0, 1e-9);
}

TEST(TwoViewGeometryTest, PureRotationGivesNoStart) {
  const PinholeCamera camera(640, 480, 400.0, 400.0, 320.0, 240.0);
  const SE3d current_from_reference(SO3d::Exp(Eigen::Vector3d(0.0, DegToRad(8.0), 0.0)),
                                    Eigen::Vector3d::Zero());
  std::vector<cv::Point2f> reference;
  std::vector<cv::Point2f> current;
  MakeTracks(camera, current_from_reference, &reference, &current);
  EXPECT_FALSE(TwoViewGeometry(reference, current, camera));
}

TEST(TwoViewOptionsTest, ValidateNamesTheField) {
  TwoViewOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.max_frames = 1;
  const Status status = options.Validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("init.max_frames"), std::string::npos) << status.message();
}

}  // namespace
}  // namespace ego
