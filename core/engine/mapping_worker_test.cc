#include "core/engine/mapping_worker.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <memory>

#include "core/camera/pinhole_camera.h"

namespace ego {
namespace {

// A textured image: smooth blobs, so that the depth mapper finds gradients.
cv::Mat Texture(int width, int height, int shift) {
  cv::Mat image(height, width, CV_8UC1);
  cv::RNG random(3);
  random.fill(image, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 3.0);
  cv::normalize(image, image, 0, 255, cv::NORM_MINMAX);
  const cv::Mat moved = cv::Mat::zeros(image.size(), image.type());
  image(cv::Rect(0, 0, width - shift, height))
      .copyTo(moved(cv::Rect(shift, 0, width - shift, height)));
  return moved;
}

std::unique_ptr<Keyframe> MakeKeyframe(const DepthMapper& mapper, const PinholeCamera& camera) {
  auto keyframe = std::make_unique<Keyframe>();
  keyframe->id = 0;
  keyframe->pyramid = std::make_shared<const ImagePyramid>(Texture(160, 120, 0), camera);
  keyframe->depth = DepthMap(camera.width(), camera.height());
  mapper.InitializeRandom(keyframe.get(), 5);
  return keyframe;
}

// The update in the worker thread and the one run at Complete give the same
// depth map: the engine's results do not depend on the thread.
TEST(MappingWorkerTest, ThreadedAndInlineUpdatesAgree) {
  const PinholeCamera camera(160, 120, 120.0, 120.0, 80.0, 60.0);
  const DepthMapper mapper{DepthMapperOptions{}};
  const auto frame = std::make_shared<const ImagePyramid>(Texture(160, 120, 2), camera);
  const SE3d frame_from_keyframe(SO3d(), Eigen::Vector3d(-0.02, 0.0, 0.0));
  std::unique_ptr<Keyframe> keyframes[2] = {MakeKeyframe(mapper, camera),
                                            MakeKeyframe(mapper, camera)};
  for (int threaded = 0; threaded < 2; ++threaded) {
    DirectTracker tracker{TrackerOptions{}};
    tracker.SetKeyframe(*keyframes[threaded]);
    MappingWorker worker(&mapper, &tracker, threaded == 1);
    EXPECT_FALSE(worker.pending());
    worker.Schedule(keyframes[threaded].get(), frame, frame_from_keyframe);
    EXPECT_TRUE(worker.pending());
    worker.Complete();
    EXPECT_FALSE(worker.pending());
  }
  ASSERT_GT(keyframes[0]->depth.CountValid(), 0);
  ASSERT_EQ(keyframes[0]->depth.CountValid(), keyframes[1]->depth.CountValid());
  for (int y = 0; y < camera.height(); ++y) {
    for (int x = 0; x < camera.width(); ++x) {
      ASSERT_EQ(keyframes[0]->depth.at(x, y).inverse_depth,
                keyframes[1]->depth.at(x, y).inverse_depth)
          << x << ", " << y;
    }
  }
}

TEST(MappingWorkerTest, CompleteWithoutAnUpdateDoesNothing) {
  const DepthMapper mapper{DepthMapperOptions{}};
  DirectTracker tracker{TrackerOptions{}};
  MappingWorker worker(&mapper, &tracker, true);
  const MappingWorker::Timing timing = worker.Complete();
  EXPECT_EQ(timing.map, 0.0);
  EXPECT_FALSE(worker.pending());
}

}  // namespace
}  // namespace ego
