#include "core/engine/two_view_initializer.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>

#include <Eigen/Dense>

#include "core/base/logging.h"
#include "core/base/math.h"
#include "core/base/stats.h"

namespace ego {

std::optional<TwoViewStart> TwoViewGeometry(const std::vector<cv::Point2f>& reference,
                                            const std::vector<cv::Point2f>& current,
                                            const PinholeCamera& camera) {
  const cv::Matx33d K(camera.fx(), 0, camera.cx(), 0, camera.fy(), camera.cy(), 0, 0, 1);
  cv::Mat inliers;
  const cv::Mat essential =
      cv::findEssentialMat(reference, current, K, cv::RANSAC, 0.999, 1.0, inliers);
  if (essential.rows != 3 || essential.cols != 3) return std::nullopt;
  cv::Mat rotation;
  cv::Mat translation;
  cv::Mat triangulated;
  const int good = cv::recoverPose(essential, reference, current, K, rotation, translation, 50.0,
                                   inliers, triangulated);
  if (good < 30) return std::nullopt;
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  for (int i = 0; i < 3; ++i) {
    t[i] = translation.at<double>(i);
    for (int j = 0; j < 3; ++j) r(i, j) = rotation.at<double>(i, j);
  }
  // Parallax: the angle between the two rays of each triangulated point.
  const Eigen::Vector3d center_current_in_reference = -r.transpose() * t;
  std::vector<double> angles;
  std::vector<std::pair<Eigen::Vector2d, double>> found;
  for (int k = 0; k < triangulated.cols; ++k) {
    if (!inliers.at<uint8_t>(k)) continue;
    const double w = triangulated.at<double>(3, k);
    if (std::abs(w) < 1e-12) continue;
    const Eigen::Vector3d p(triangulated.at<double>(0, k) / w, triangulated.at<double>(1, k) / w,
                            triangulated.at<double>(2, k) / w);
    if (p.z() <= 0.0 || (r * p + t).z() <= 0.0) continue;
    const Eigen::Vector3d ray_current = p - center_current_in_reference;
    angles.push_back(
        std::acos(std::clamp(p.normalized().dot(ray_current.normalized()), -1.0, 1.0)));
    found.push_back(
        {Eigen::Vector2d(reference[static_cast<size_t>(k)].x, reference[static_cast<size_t>(k)].y),
         1.0 / p.z()});
  }
  if (found.size() < 30 || Median(angles) < DegToRad(1.0)) return std::nullopt;
  // Normalise to a mean inverse depth of 1; lengths scale by the same factor.
  double mean = 0.0;
  for (const auto& f : found) mean += f.second;
  mean /= static_cast<double>(found.size());
  for (auto& f : found) f.second /= mean;
  TwoViewStart start;
  start.points = std::move(found);
  start.current_from_reference = SE3d(SO3d::FromMatrix(r), t * mean);
  return start;
}

void TwoViewInitializer::DetectCorners(BufferedFrame* frame) const {
  cv::goodFeaturesToTrack(frame->working, frame->corners, options_.corners, 0.01, 8.0);
}

TwoViewInitializer::Next TwoViewInitializer::Add(const cv::Mat& working, double timestamp_s,
                                                 int64_t index) {
  BufferedFrame frame{index, timestamp_s, working, {}};
  if (buffer_.empty()) {
    DetectCorners(&frame);
    buffer_.push_back(std::move(frame));
    return Next::kWait;
  }
  const BufferedFrame& previous = buffer_.back();
  std::vector<cv::Point2f> tracked;
  std::vector<uint8_t> ok;
  std::vector<float> error;
  if (!previous.corners.empty()) {
    cv::calcOpticalFlowPyrLK(previous.working, working, previous.corners, tracked, ok, error,
                             cv::Size(21, 21), 3);
  }
  // Corners lost in this frame are dropped from every buffered frame, so
  // that index k names the same corner everywhere.
  std::vector<size_t> keep;
  for (size_t k = 0; k < tracked.size(); ++k) {
    if (ok[k] && tracked[k].x >= 0 && tracked[k].y >= 0 && tracked[k].x < working.cols &&
        tracked[k].y < working.rows) {
      keep.push_back(k);
    }
  }
  for (size_t b = reference_; b < buffer_.size(); ++b) {
    std::vector<cv::Point2f> kept;
    for (size_t k : keep) kept.push_back(buffer_[b].corners[k]);
    buffer_[b].corners = std::move(kept);
  }
  for (size_t k : keep) frame.corners.push_back(tracked[k]);
  buffer_.push_back(std::move(frame));

  if (static_cast<int>(buffer_.size()) > options_.max_frames) return Next::kForceRandom;
  if (buffer_.back().corners.size() < 30) {
    // The view changed completely: this frame becomes the reference.
    EGO_LOG(kDebug) << "two-view start: corners lost, new reference at frame " << index;
    reference_ = buffer_.size() - 1;
    DetectCorners(&buffer_.back());
    return Next::kWait;
  }
  return Next::kTry;
}

std::optional<TwoViewStart> TwoViewInitializer::TryTwoView(const PinholeCamera& camera) const {
  const BufferedFrame& first = buffer_[reference_];
  const BufferedFrame& current = buffer_.back();
  std::vector<double> motion;
  for (size_t k = 0; k < current.corners.size(); ++k) {
    motion.push_back(cv::norm(current.corners[k] - first.corners[k]));
  }
  if (Median(motion) < options_.min_parallax_px) return std::nullopt;
  return TwoViewGeometry(first.corners, current.corners, camera);
}

std::vector<BufferedFrame> TwoViewInitializer::TakeFramesAfterReference() {
  std::vector<BufferedFrame> rest(std::make_move_iterator(buffer_.begin() + reference_ + 1),
                                  std::make_move_iterator(buffer_.end()));
  Clear();
  return rest;
}

void TwoViewInitializer::Clear() {
  buffer_.clear();
  reference_ = 0;
}

}  // namespace ego
