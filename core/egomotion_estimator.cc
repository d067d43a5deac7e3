#include "core/egomotion_estimator.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <future>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/base/logging.h"
#include "core/geometry/sim3.h"
#include "core/image/histogram.h"
#include "core/image/image_pyramid.h"
#include "core/loop/keyframe_path.h"
#include "core/vo/keyframe.h"

namespace ego {
namespace {

using Clock = std::chrono::steady_clock;

// The loop closer's groups of absolute references, each with a bias of its
// own in the averaging (LocalLoopCloser::AbsoluteReference::group).
constexpr int kFloorReferences = 0;
constexpr int kEdgeReferences = 1;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// world_from_cam of a camera whose pose in a keyframe is `keyframe_from_cam`,
// the keyframe being at the similarity `world_from_keyframe`.
SE3d ComposePose(const Sim3d& world_from_keyframe, const SE3d& keyframe_from_cam) {
  return SE3d(world_from_keyframe.rotation() * keyframe_from_cam.rotation(),
              world_from_keyframe * keyframe_from_cam.translation());
}

// The pose a fraction `alpha` of the way along the geodesic from a to b.
SE3d Interpolate(const SE3d& a, const SE3d& b, double alpha) {
  const SE3d a_from_b = a.inverse() * b;
  return a * SE3d::Exp(alpha * a_from_b.Log());
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

struct ActiveKeyframe {
  std::unique_ptr<Keyframe> keyframe;
  Sim3d world_from_keyframe;  // The keyframe's depth unit scaled into the world's.
};

// A frame held back while the two-view start waits for parallax.
struct BufferedFrame {
  int64_t index = 0;
  double timestamp_s = 0.0;
  cv::Mat working;                   // CV_8UC1 working image.
  std::vector<cv::Point2f> corners;  // Positions of the reference's tracked corners.
};

}  // namespace

const char* FrameStatusName(FrameStatus status) {
  switch (status) {
    case FrameStatus::kTracked:
      return "tracked";
    case FrameStatus::kInterpolated:
      return "interpolated";
    case FrameStatus::kLost:
      return "lost";
    case FrameStatus::kInitializing:
      return "initializing";
  }
  return "lost";
}

FloorTiltOptions EgomotionOptions::FloorTilt() const {
  FloorTiltOptions tilt;
  tilt.reference_floors = ground_reference_keyframes;
  tilt.gain = ground_tilt_gain;
  tilt.deadband_deg = ground_tilt_deadband_deg;
  tilt.max_deg = ground_tilt_max_deg;
  tilt.confirm_floors = ground_confirm_keyframes;
  tilt.agree_deg = ground_tilt_agree_deg;
  tilt.confirmed_max_deg = ground_tilt_confirmed_max_deg;
  tilt.confirm_small = ground_tilt_confirm_small;
  return tilt;
}

namespace {
// True when `status` is ok; otherwise copies its message into `why`.
bool Valid(const Status& status, std::string* why) {
  if (!status.ok()) *why = status.message();
  return status.ok();
}
}  // namespace

bool EgomotionOptions::Check(std::string* why) const {
  if (!Valid(undistort.Validate(), why) || !Valid(tracker.Validate(), why) ||
      !Valid(mapper.Validate(), why) || !Valid(rotation_prior.Validate(), why) ||
      !Valid(loop.Validate(), why)) {
    return false;
  }
  if (pyramid_levels < tracker.coarsest_level + 1) {
    *why = "the pyramid needs more levels than the tracker's coarsest level";
    return false;
  }
  if (keyframe_interval < 1 || !(keyframe_distance > 0.0) || keyframe_min_usage < 0.0 ||
      keyframe_min_usage > 1.0 || !(fill_below_coverage >= 0.0 && fill_below_coverage <= 1.0)) {
    *why = "keyframe interval and distance must be positive, usage and fill coverage in [0, 1]";
    return false;
  }
  if (init_corners < 20 || !(init_min_parallax_px > 0.0) || max_init_frames < 2) {
    *why = "two-view start: at least 20 corners, positive parallax, 2 frames";
    return false;
  }
  if (recent_keyframes < 0 || relocalise_max_tries < 1 || !(relocalise_max_angle_deg > 0.0)) {
    *why = "relocalisation: recent keyframes >= 0, tries >= 1, a positive angle";
    return false;
  }
  if (!(motion_prior_weight >= 0.0) || !(motion_prior_sigma_fraction >= 0.0) ||
      !(motion_prior_sigma_min > 0.0) ||
      !(motion_prior_min_angle_deg >= 0.0 && motion_prior_min_angle_deg <= 180.0)) {
    *why = "motion prior: weight and sigma fraction >= 0, minimum sigma > 0";
    return false;
  }
  if (check_keyframe_rotations &&
      (rotation_check_span < 1 || !(rotation_check_prior_veto_deg >= 0.0) ||
       !(rotation_check_edges_veto_deg >= 0.0) || rotation_check_triangle_min_inliers < 5 ||
       !Valid(rotation_check.Validate(), why))) {
    if (rotation_check_span < 1) *why = "rotation_check_span must be at least 1";
    if (rotation_check_triangle_min_inliers < 5)
      *why = "rotation_check_triangle_min_inliers must be at least 5";
    if (!(rotation_check_edges_veto_deg >= 0.0))
      *why = "rotation_check_edges_veto_deg must be >= 0";
    if (!(rotation_check_prior_veto_deg >= 0.0))
      *why = "rotation_check_prior_veto_deg must be >= 0";
    return false;
  }
  if (ground_scale &&
      (!Valid(ground.Validate(), why) || !(ground_scale_gain > 0.0 && ground_scale_gain <= 1.0) ||
       ground_reference_keyframes < 1 || !(ground_max_log_ratio > 0.0) ||
       ground_confirm_keyframes < 1 || !(ground_scale_agree_log >= 0.0))) {
    if (why->empty() || why->rfind("ground", 0) != 0) {
      *why =
          "ground scale: gain in (0, 1], reference and confirm keyframes >= 1, a positive log "
          "ratio";
    }
    return false;
  }
  if (ground_tilt && (!Valid(ground.Validate(), why) || !Valid(FloorTilt().Validate(), why))) {
    return false;
  }
  if (!(rotation_prior_reject_deg >= 0.0)) {
    *why = "rotation_prior_reject_deg must be >= 0";
    return false;
  }
  if (manhattan &&
      (!Valid(manhattan_lines.Validate(), why) || !Valid(manhattan_correction.Validate(), why))) {
    return false;
  }
  if (max_lost_frames < 1 || !(max_rotation_hypothesis_deg >= 0.0)) {
    *why = "max_lost_frames must be at least 1";
    return false;
  }
  return true;
}

std::string EgomotionSummary::BriefReport() const {
  std::ostringstream out;
  out << frames << " frames: " << tracked << " tracked, " << interpolated << " interpolated, "
      << lost << " lost; " << keyframes << " keyframes, " << relocalisations << " relocalisations, "
      << loops << " loops, " << rotation_corrections << " rotation corrections, "
      << rotation_checks_applied << " keyframe rotations from 2D (" << rotation_checks_vetoed
      << " vetoed), " << ground_scale_updates << " scales and " << ground_tilt_updates
      << " tilts from the floor, " << manhattan_updates << " rotations from edges (of "
      << manhattan_frames << " Manhattan frames), " << breaks << " breaks (" << initialization
      << " start)";
  return out.str();
}

class EgomotionEstimator::Impl {
 public:
  Impl(const CameraModel& source, Undistorter undistorter, const EgomotionOptions& options)
      : source_(source),
        undistorter_(std::move(undistorter)),
        options_(options),
        tracker_(options.tracker),
        mapper_(options.mapper),
        loop_closer_(options.loop, undistorter_.working_camera()),
        floor_tilt_(options.FloorTilt()),
        manhattan_(options.manhattan_correction) {}

  ~Impl() { CompletePendingUpdate(); }

  FrameEstimate Process(const cv::Mat& gray, double timestamp_s, int64_t index) {
    const Clock::time_point start = Clock::now();
    cv::Mat working;
    undistorter_.Apply(gray, &working);
    summary_.time_s["undistort"] += SecondsSince(start);
    ++summary_.frames;

    FrameEstimate estimate;
    if (!initialized_) {
      estimate = Initialize(working, timestamp_s, index);
    } else {
      estimate = TrackAndMap(working, timestamp_s, index);
    }
    summary_.time_s["total"] += SecondsSince(start);
    return estimate;
  }

  std::vector<FrameEstimate> Finish() {
    CompletePendingUpdate();
    // A video that ended before the two-view start succeeded: use what there is.
    if (!initialized_ && !buffer_.empty()) StartFromBuffer(/*force_random=*/true);
    if (summary_.rotation_corrections > 0) RecomposeFromKeyframes();
    InterpolateLostRuns();
    summary_.tracked = summary_.interpolated = summary_.lost = 0;
    for (const FrameEstimate& e : estimates_) {
      if (e.status == FrameStatus::kTracked) ++summary_.tracked;
      if (e.status == FrameStatus::kInterpolated) ++summary_.interpolated;
      if (e.status == FrameStatus::kLost || e.status == FrameStatus::kInitializing) {
        ++summary_.lost;
      }
    }
    return estimates_;
  }

  EgomotionSummary summary() const {
    EgomotionSummary summary = summary_;
    const LoopClosureStats& loops = loop_closer_.stats();
    summary.loops = loops.loops;
    summary.loop_edges = loops.edges_used;
    summary.max_correction_deg = loops.max_correction_deg;
    summary.time_s["loop_closure"] = loops.time_s;
    return summary;
  }
  const PinholeCamera& working_camera() const { return undistorter_.working_camera(); }

 private:
  // The Manhattan frame of a new keyframe's straight edges
  // (EgomotionOptions::manhattan), if they give one, and the seconds it took.
  struct TimedEdges {
    std::optional<ManhattanFit> fit;
    double seconds = 0.0;
  };

  std::shared_ptr<const ImagePyramid> MakePyramid(const cv::Mat& working) {
    const Clock::time_point start = Clock::now();
    ImagePyramidOptions pyramid_options;
    pyramid_options.levels = options_.pyramid_levels;
    auto pyramid = std::make_shared<const ImagePyramid>(working, working_camera(), pyramid_options);
    summary_.time_s["pyramid"] += SecondsSince(start);
    return pyramid;
  }

  // --- Mapping ---------------------------------------------------------------

  // Refines the active keyframe's depth with a tracked frame: now, or in the
  // worker thread when threaded_mapping is on. CompletePendingUpdate waits
  // for it (or runs it) and hands the refined depth to the tracker.
  void ScheduleUpdate(std::shared_ptr<const ImagePyramid> pyramid,
                      const SE3d& frame_from_keyframe) {
    CompletePendingUpdate();
    pending_pyramid_ = std::move(pyramid);
    pending_frame_from_keyframe_ = frame_from_keyframe;
    if (options_.threaded_mapping) {
      Keyframe* keyframe = active_.keyframe.get();
      pending_future_ = std::async(std::launch::async, [this, keyframe] {
        const Clock::time_point start = Clock::now();
        mapper_.Update(keyframe, *pending_pyramid_, pending_frame_from_keyframe_);
        // The tracker's points of the refined depth, built here too: the
        // main thread then only swaps them in.
        tracker_.BuildPoints(*keyframe, &worker_scratch_, &worker_points_);
        return SecondsSince(start);
      });
    }
  }

  void CompletePendingUpdate() {
    if (!pending_pyramid_) return;
    const Clock::time_point start = Clock::now();
    if (pending_future_.valid()) {
      summary_.time_s["map"] += pending_future_.get();
      summary_.time_s["map_wait"] += SecondsSince(start);
      tracker_.SwapKeyframePoints(&worker_points_);
    } else {
      mapper_.Update(active_.keyframe.get(), *pending_pyramid_, pending_frame_from_keyframe_);
      summary_.time_s["map"] += SecondsSince(start);
      const Clock::time_point set_start = Clock::now();
      tracker_.SetKeyframe(*active_.keyframe);
      summary_.time_s["track"] += SecondsSince(set_start);
    }
    pending_pyramid_.reset();
  }

  // --- Start ---------------------------------------------------------------

  FrameEstimate Initialize(const cv::Mat& working, double timestamp_s, int64_t index) {
    const Clock::time_point start = Clock::now();
    BufferedFrame frame{index, timestamp_s, working, {}};
    if (buffer_.empty()) {
      cv::goodFeaturesToTrack(working, frame.corners, options_.init_corners, 0.01, 8.0);
      buffer_.push_back(std::move(frame));
      summary_.time_s["initialize"] += SecondsSince(start);
      return Pending(index, timestamp_s);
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

    const bool give_up = static_cast<int>(buffer_.size()) > options_.max_init_frames;
    bool started = false;
    if (give_up) {
      started = StartFromBuffer(/*force_random=*/true);
    } else if (buffer_.back().corners.size() < 30) {
      // The view changed completely: this frame becomes the reference. The
      // frames before it stay buffered for a random start if it comes to that.
      EGO_LOG(kDebug) << "two-view start: corners lost, new reference at frame " << index;
      reference_ = buffer_.size() - 1;
      cv::goodFeaturesToTrack(buffer_.back().working, buffer_.back().corners, options_.init_corners,
                              0.01, 8.0);
    } else {
      started = StartFromBuffer(/*force_random=*/false);
    }
    summary_.time_s["initialize"] += SecondsSince(start);
    if (!started) return Pending(index, timestamp_s);
    return estimates_.back();
  }

  FrameEstimate Pending(int64_t index, double timestamp_s) {
    FrameEstimate e;
    e.index = index;
    e.timestamp_s = timestamp_s;
    e.status = FrameStatus::kInitializing;
    e.segment = segment_;
    return e;
  }

  // Tries the two-view start on the buffer (reference_ .. back); with
  // `force_random`, or when the camera has only rotated, uses the paper's
  // random depth instead. Returns true once the buffered frames have poses.
  bool StartFromBuffer(bool force_random) {
    const BufferedFrame& reference = buffer_[reference_];
    const BufferedFrame& current = buffer_.back();
    std::vector<double> motion;
    for (size_t k = 0; k < current.corners.size(); ++k) {
      motion.push_back(cv::norm(current.corners[k] - reference.corners[k]));
    }
    std::vector<std::pair<Eigen::Vector2d, double>> points;
    SE3d current_from_reference;
    bool two_view = false;
    if (!force_random && Median(motion) >= options_.init_min_parallax_px) {
      two_view = TwoView(reference.corners, current.corners, &current_from_reference, &points);
      if (!two_view) return false;  // Not enough parallax yet (rotation): wait.
    } else if (!force_random) {
      return false;
    }

    // The keyframe is the reference frame.
    auto keyframe = std::make_unique<Keyframe>();
    keyframe->id = next_keyframe_id_++;
    keyframe->frame_index = reference.index;
    keyframe->timestamp_s = reference.timestamp_s;
    keyframe->pyramid = MakePyramid(reference.working);
    keyframe->histogram = ComputeHistogram(reference.working);
    keyframe->depth = DepthMap(working_camera().width(), working_camera().height());
    if (two_view) {
      mapper_.InitializeFromPoints(keyframe.get(), points);
    } else {
      mapper_.InitializeRandom(keyframe.get(), options_.seed + static_cast<uint64_t>(segment_));
    }
    if (summary_.initialization.empty()) summary_.initialization = two_view ? "two-view" : "random";
    EGO_LOG(kDebug) << "start (" << (two_view ? "two-view" : "random") << ") at frame "
                    << reference.index << " after " << buffer_.size() << " frames, "
                    << keyframe->depth.CountValid() << " depth pixels";
    active_.keyframe = std::move(keyframe);
    active_.world_from_keyframe = anchor_;
    keyframe_poses_[active_.keyframe->id] = anchor_;
    loop_closer_.AddKeyframe(active_.keyframe->id, reference.timestamp_s, reference.working,
                             active_.keyframe->histogram, anchor_.rotation(), std::nullopt);
    ++summary_.keyframes;
    tracker_.SetKeyframe(*active_.keyframe);
    initialized_ = true;
    frames_since_keyframe_ = 0;

    // Frames before the reference (kept for a random start) get its pose.
    for (size_t k = 0; k < reference_; ++k) {
      FrameEstimate e = Pending(buffer_[k].index, buffer_[k].timestamp_s);
      e.world_from_cam = ComposePose(active_.world_from_keyframe, SE3d());
      e.status = FrameStatus::kLost;
      e.keyframe_id = active_.keyframe->id;
      estimates_.push_back(e);
    }
    FrameEstimate reference_estimate = Pending(reference.index, reference.timestamp_s);
    reference_estimate.world_from_cam = ComposePose(active_.world_from_keyframe, SE3d());
    reference_estimate.status = FrameStatus::kTracked;
    reference_estimate.keyframe_id = active_.keyframe->id;
    reference_estimate.good_fraction = 1.0;
    estimates_.push_back(reference_estimate);
    last_frame_from_keyframe_ = SE3d();
    last_motion_ = SE3d();

    // With two views, refine the depth with the far frame first, so that the
    // frames in between track against a better map.
    std::vector<BufferedFrame> rest(std::make_move_iterator(buffer_.begin() + reference_ + 1),
                                    std::make_move_iterator(buffer_.end()));
    buffer_.clear();
    reference_ = 0;
    if (two_view && !rest.empty()) {
      const auto pyramid = MakePyramid(rest.back().working);
      TrackingResult result = tracker_.Track(*active_.keyframe, *pyramid, current_from_reference);
      if (result.ok) {
        mapper_.Update(active_.keyframe.get(), *pyramid, result.frame_from_keyframe);
        tracker_.SetKeyframe(*active_.keyframe);
      }
      const double steps = static_cast<double>(rest.size());
      last_motion_ = SE3d::Exp(current_from_reference.Log() / steps);
    }
    for (BufferedFrame& b : rest) {
      estimates_.push_back(TrackAndMap(b.working, b.timestamp_s, b.index, /*record=*/false));
    }
    return true;
  }

  // Relative pose and triangulated inverse depths from corner tracks; false
  // when the motion is too close to a pure rotation to triangulate.
  bool TwoView(const std::vector<cv::Point2f>& reference, const std::vector<cv::Point2f>& current,
               SE3d* current_from_reference,
               std::vector<std::pair<Eigen::Vector2d, double>>* points) {
    const PinholeCamera& camera = working_camera();
    const cv::Matx33d K(camera.fx(), 0, camera.cx(), 0, camera.fy(), camera.cy(), 0, 0, 1);
    cv::Mat inliers;
    const cv::Mat essential =
        cv::findEssentialMat(reference, current, K, cv::RANSAC, 0.999, 1.0, inliers);
    if (essential.rows != 3 || essential.cols != 3) return false;
    cv::Mat rotation;
    cv::Mat translation;
    cv::Mat triangulated;
    const int good = cv::recoverPose(essential, reference, current, K, rotation, translation, 50.0,
                                     inliers, triangulated);
    if (good < 30) return false;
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
      found.push_back({Eigen::Vector2d(reference[static_cast<size_t>(k)].x,
                                       reference[static_cast<size_t>(k)].y),
                       1.0 / p.z()});
    }
    if (found.size() < 30 || Median(angles) < 1.0 * M_PI / 180.0) return false;
    // Normalise to a mean inverse depth of 1; lengths scale by the same factor.
    double mean = 0.0;
    for (const auto& f : found) mean += f.second;
    mean /= static_cast<double>(found.size());
    for (auto& f : found) f.second /= mean;
    *points = std::move(found);
    *current_from_reference = SE3d(SO3d::FromMatrix(r), t * mean);
    return true;
  }

  // --- Tracking --------------------------------------------------------------

  struct Hypothesis {
    SE3d frame_from_keyframe;
    bool skip_sparse_levels = false;  // See DirectTracker::Track.
    bool from_prior = false;
  };

  // The guesses tried in turn: constant velocity; the measured rotation
  // prior; no motion; the prior again from the finer levels only (the head
  // has turned away from the keyframe faster than its depth follows); then
  // extra rotations about the camera's y (yaw) and x (pitch)
  // axes, for the quick head turns that break the prediction.
  std::vector<Hypothesis> Hypotheses(const std::optional<SE3d>& prior_motion) const {
    const SE3d predicted = last_motion_ * last_frame_from_keyframe_;
    std::vector<Hypothesis> guesses = {{predicted}};
    if (prior_motion) {
      const SE3d from_prior = *prior_motion * last_frame_from_keyframe_;
      guesses.push_back({from_prior, false, true});
    }
    guesses.push_back({last_frame_from_keyframe_});
    if (prior_motion) guesses.push_back({*prior_motion * last_frame_from_keyframe_, true, true});
    const double top = options_.max_rotation_hypothesis_deg * M_PI / 180.0;
    if (top > 0.0) {
      for (double fraction : {0.5, 1.0}) {
        for (int axis : {1, 0}) {
          for (double sign : {1.0, -1.0}) {
            Eigen::Vector3d w = Eigen::Vector3d::Zero();
            w[axis] = sign * fraction * top;
            guesses.push_back({SE3d(SO3d::Exp(w), Eigen::Vector3d::Zero()) * predicted});
          }
        }
      }
    }
    return guesses;
  }

  // The depth-free rotation from the previous frame to this one, with the
  // constant-velocity translation; none when it cannot be measured.
  std::optional<SE3d> RotationPrior(const ImagePyramid& pyramid) {
    if (!options_.use_rotation_prior || previous_pyramid_ == nullptr) return std::nullopt;
    const Clock::time_point start = Clock::now();
    const RotationAlignment alignment = AlignRotation(
        *previous_pyramid_, pyramid, last_motion_.rotation(), options_.rotation_prior);
    summary_.time_s["rotation_prior"] += SecondsSince(start);
    if (!alignment.ok) return std::nullopt;
    return SE3d(alignment.current_from_previous, last_motion_.translation());
  }

  // Where the walk so far puts this frame's camera centre (CenterPrior):
  // one more step of the last velocity, in the keyframe's frame.
  CenterPrior MotionPrior() const {
    CenterPrior prior;
    if (options_.motion_prior_weight <= 0.0 || tracked_run_ < 2) return prior;
    const Eigen::Matrix3d keyframe_from_last =
        last_frame_from_keyframe_.rotation().matrix().transpose();
    const Eigen::Vector3d last_centre =
        -keyframe_from_last * last_frame_from_keyframe_.translation();
    const Eigen::Vector3d velocity = -keyframe_from_last * last_motion_.translation();
    // Only while the camera moves sideways to its view (the head turned away
    // from the walking direction), where a yaw and the step explain each
    // other; walking forward, the prior would only hold a drift.
    const Eigen::Vector3d step_in_camera = -last_motion_.translation();
    const double forward = step_in_camera.z() / std::max(step_in_camera.norm(), 1e-12);
    if (forward > std::cos(options_.motion_prior_min_angle_deg * M_PI / 180.0)) return prior;
    prior.centre = last_centre + velocity;
    prior.sigma =
        options_.motion_prior_sigma_fraction * velocity.norm() + options_.motion_prior_sigma_min;
    prior.weight = options_.motion_prior_weight;
    return prior;
  }

  FrameEstimate TrackAndMap(const cv::Mat& working, double timestamp_s, int64_t index,
                            bool record = true) {
    const auto pyramid = MakePyramid(working);
    FrameEstimate estimate;
    estimate.index = index;
    estimate.timestamp_s = timestamp_s;
    estimate.segment = segment_;
    estimate.keyframe_id = active_.keyframe->id;

    // The rotation prior is a second opinion: measured without depth, it is
    // biased by the parallax of forward motion near walls (a degree or so)
    // but not fooled by a head turn that starts or stops between frames.
    // When the tracked rotation disagrees with it by more than
    // rotation_prior_check_deg, tracking from the prior is tried as well and
    // the lower residual wins.
    const std::optional<SE3d> prior_motion = RotationPrior(*pyramid);
    // The rotation priors since the active keyframe, composed, for the
    // rotation check's veto; broken by a frame without one.
    if (prior_motion && index == prior_chain_last_ + 1) {
      prior_chain_ = prior_motion->rotation() * prior_chain_;
      prior_chain_last_ = index;
    } else {
      prior_chain_last_ = -2;
    }
    previous_pyramid_ = pyramid;
    if (prior_motion) {
      EGO_LOG(kDebug) << "frame " << index << ": rotation prior ["
                      << (prior_motion->rotation().Log() * (180.0 / M_PI)).transpose() << "] deg";
    }
    const Clock::time_point track_start = Clock::now();
    TrackingResult result;
    bool tracked = false;
    size_t hypothesis = 0;
    const std::vector<Hypothesis> guesses = Hypotheses(prior_motion);
    const CenterPrior centre_prior = MotionPrior();
    for (; hypothesis < guesses.size(); ++hypothesis) {
      const Hypothesis& guess = guesses[hypothesis];
      result = tracker_.Track(*active_.keyframe, *pyramid, guess.frame_from_keyframe, brightness_,
                              guess.skip_sparse_levels, centre_prior);
      if (result.ok && !PlausibleAfterLoss(result)) {
        result.ok = false;
        result.message = "residual " + std::to_string(result.residual_rms) +
                         " too high to take up tracking again";
      }
      if (result.ok) {
        tracked = true;
        break;
      }
      EGO_LOG(kDebug) << "frame " << index << ": guess " << hypothesis
                      << (guess.from_prior ? " (prior)" : "") << ": " << result.BriefReport();
      // While lost, only the predictions: that keeps the cost bounded.
      if (lost_run_ > 0 && !guesses[std::min(hypothesis + 1, guesses.size() - 1)].from_prior) {
        break;
      }
    }
    if (tracked && !guesses[hypothesis].from_prior && prior_motion) {
      // A result that turned the other way than the measured rotation is
      // suspect: try the prior's guesses too.
      const SE3d step = result.frame_from_keyframe * last_frame_from_keyframe_.inverse();
      const double disagreement_deg =
          AngularDistance(step.rotation(), prior_motion->rotation()) * 180.0 / M_PI;
      if (disagreement_deg > options_.rotation_prior_check_deg) {
        for (const Hypothesis& guess : guesses) {
          if (!guess.from_prior) continue;
          const TrackingResult second =
              tracker_.Track(*active_.keyframe, *pyramid, guess.frame_from_keyframe, brightness_,
                             guess.skip_sparse_levels, centre_prior);
          EGO_LOG(kDebug) << "frame " << index << ": tracked rotation " << disagreement_deg
                          << " deg off the prior; residual " << result.residual_rms << " vs "
                          << second.residual_rms << " from the prior"
                          << (guess.skip_sparse_levels ? " (finer levels)" : "");
          if (second.ok) {
            // Residuals do not decide between the two (a wrong pose with
            // fewer points in view can have the lower one); the result that
            // agrees with an independent measurement does.
            const SE3d second_step =
                second.frame_from_keyframe * last_frame_from_keyframe_.inverse();
            if (AngularDistance(second_step.rotation(), prior_motion->rotation()) * 180.0 / M_PI <
                disagreement_deg) {
              result = second;
            }
            break;
          }
        }
        const double kept_deg =
            AngularDistance(
                (result.frame_from_keyframe * last_frame_from_keyframe_.inverse()).rotation(),
                prior_motion->rotation()) *
            180.0 / M_PI;
        if (options_.rotation_prior_reject_deg > 0.0 &&
            kept_deg > options_.rotation_prior_reject_deg) {
          EGO_LOG(kDebug) << "frame " << index << ": tracked " << kept_deg
                          << " deg off the prior, not taken";
          tracked = false;
          result.ok = false;
        }
      }
    }
    if (!tracked) {
      CompletePendingUpdate();
      const SE3d predicted = prior_motion.value_or(last_motion_) * last_frame_from_keyframe_;
      tracked = Relocalise(*pyramid, predicted, &result);
    }
    summary_.time_s["track"] += SecondsSince(track_start);
    CompletePendingUpdate();

    if (!tracked) {
      ++lost_run_;
      tracked_run_ = 0;
      // Dead reckoning: the next frame is predicted from this one, with the
      // measured rotation when there is one.
      const SE3d predicted = prior_motion.value_or(last_motion_) * last_frame_from_keyframe_;
      if (prior_motion) {
        last_motion_ = *prior_motion;
        last_frame_from_keyframe_ = predicted;
      }
      estimate.world_from_cam = ComposePose(active_.world_from_keyframe, predicted.inverse());
      estimate.keyframe_id = active_.keyframe->id;
      estimate.keyframe_from_cam = predicted.inverse();
      estimate.status = FrameStatus::kLost;
      estimate.residual_rms = result.residual_rms;
      estimate.good_fraction = result.good_fraction;
      EGO_LOG(kDebug) << "frame " << index << " lost: " << result.message;
      if (lost_run_ > options_.max_lost_frames) {
        // The frame becomes the reference of the new segment, whose start records it.
        Restart(working, timestamp_s, index, estimate);
        return estimate;
      }
      if (record) estimates_.push_back(estimate);
      return estimate;
    }

    lost_run_ = 0;
    ++tracked_run_;
    typical_residual_ = typical_residual_ > 0.0
                            ? 0.9 * typical_residual_ + 0.1 * result.residual_rms
                            : result.residual_rms;
    const SE3d frame_from_keyframe = result.frame_from_keyframe;
    last_motion_ = frame_from_keyframe * last_frame_from_keyframe_.inverse();
    last_frame_from_keyframe_ = frame_from_keyframe;
    brightness_ = {result.brightness_a, result.brightness_b};
    estimate.world_from_cam =
        ComposePose(active_.world_from_keyframe, frame_from_keyframe.inverse());
    estimate.keyframe_id = active_.keyframe->id;  // Relocalisation may have changed it.
    estimate.keyframe_from_cam = frame_from_keyframe.inverse();
    estimate.status = FrameStatus::kTracked;
    estimate.residual_rms = result.residual_rms;
    estimate.good_fraction = result.good_fraction;

    ScheduleUpdate(pyramid, frame_from_keyframe);
    ++frames_since_keyframe_;

    const double distance = frame_from_keyframe.translation().norm();
    if (frames_since_keyframe_ >= options_.keyframe_interval ||
        distance > options_.keyframe_distance || result.point_usage < options_.keyframe_min_usage) {
      // The new keyframe's edges are fitted beside the depth update the
      // switch waits for.
      std::future<TimedEdges> edges = StartFitEdges(working, next_keyframe_id_);
      CompletePendingUpdate();
      SwitchKeyframe(pyramid, working, timestamp_s, index, frame_from_keyframe, &edges);
      // The frame is the new keyframe: its pose is the keyframe's, which the
      // rotation check may have corrected.
      estimate.world_from_cam = ComposePose(active_.world_from_keyframe, SE3d());
      estimate.keyframe_id = active_.keyframe->id;
      estimate.keyframe_from_cam = SE3d();
    }
    if (record) estimates_.push_back(estimate);
    return estimate;
  }

  // --- Relocalisation -------------------------------------------------------

  // After lost frames the prediction may be far off and the tracker can
  // settle on a wrong pose that still passes its own tests; taking up
  // tracking again needs a residual near the usual one.
  bool PlausibleAfterLoss(const TrackingResult& result) const {
    if (lost_run_ == 0 || typical_residual_ <= 0.0) return true;
    return result.residual_rms <= options_.reacquire_residual_factor * typical_residual_;
  }

  // Keeps the last `recent_keyframes` keyframes, newest first.
  void Archive(ActiveKeyframe keyframe) {
    if (options_.recent_keyframes <= 0 || keyframe.keyframe == nullptr) return;
    recent_.push_front(std::move(keyframe));
    while (static_cast<int>(recent_.size()) > options_.recent_keyframes) recent_.pop_back();
  }

  // Tracking against the active keyframe failed: tries the recent keyframes
  // that look the way the predicted pose does (a glance away and back
  // returns to the view of a keyframe from before it), nearest view first.
  // After a few lost frames the prediction itself is doubtful (the rotation
  // prior fails on blank or smeared frames), so the keyframes whose
  // intensity histograms are closest to the frame's are tried as well, from
  // their own pose. On success that keyframe becomes the active one again
  // and `result` is relative to it.
  bool Relocalise(const ImagePyramid& pyramid, const SE3d& predicted_frame_from_keyframe,
                  TrackingResult* result) {
    if (recent_.empty()) return false;
    const Clock::time_point start = Clock::now();
    const SE3d world_from_cam =
        ComposePose(active_.world_from_keyframe, predicted_frame_from_keyframe.inverse());
    const Eigen::Vector3d view = world_from_cam.rotation() * Eigen::Vector3d::UnitZ();
    struct Candidate {
      double rank;
      size_t k;
      bool from_prediction;
    };
    // First the keyframes near the predicted view, from the prediction;
    // after a few lost frames all of them, closest histogram first, each
    // from its own pose.
    std::vector<Candidate> candidates;
    const bool trust_prediction = lost_run_ < 2;
    const IntensityHistogram histogram =
        trust_prediction ? IntensityHistogram() : ComputeHistogram(pyramid.level(1).intensity);
    for (size_t k = 0; k < recent_.size(); ++k) {
      if (trust_prediction) {
        const Eigen::Vector3d keyframe_view =
            recent_[k].world_from_keyframe.rotation() * Eigen::Vector3d::UnitZ();
        const double angle_deg =
            std::acos(std::clamp(view.dot(keyframe_view), -1.0, 1.0)) * 180.0 / M_PI;
        if (angle_deg <= options_.relocalise_max_angle_deg)
          candidates.push_back({angle_deg, k, true});
      } else {
        candidates.push_back(
            {SymmetricKlDivergence(histogram, recent_[k].keyframe->histogram), k, false});
      }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.rank < b.rank; });
    const int tries = options_.relocalise_max_tries;
    if (static_cast<int>(candidates.size()) > tries) {
      // The tries rotate through the list over consecutive lost frames.
      const int first = (lost_run_ * tries) % static_cast<int>(candidates.size());
      std::rotate(candidates.begin(), candidates.begin() + first, candidates.end());
      candidates.resize(static_cast<size_t>(tries));
    }
    bool found = false;
    for (const Candidate& candidate : candidates) {
      const size_t k = candidate.k;
      const ActiveKeyframe& old = recent_[k];
      // The predicted pose in the old keyframe's frame and unit; or, when
      // the prediction is doubtful, the predicted position with the
      // keyframe's own orientation (the head turned, the body walked on).
      const Sim3d keyframe_from_world = old.world_from_keyframe.inverse();
      const Eigen::Vector3d position = keyframe_from_world * world_from_cam.translation();
      const SE3d keyframe_from_cam =
          candidate.from_prediction
              ? SE3d(keyframe_from_world.rotation() * world_from_cam.rotation(), position)
              : SE3d(SO3d(), position);
      const TrackingResult attempt =
          tracker_.Track(*old.keyframe, pyramid, keyframe_from_cam.inverse(), brightness_);
      EGO_LOG(kDebug) << "relocalising against keyframe " << old.keyframe->id << " ("
                      << (candidate.from_prediction ? "view " : "histogram ") << candidate.rank
                      << "): "
                      << (attempt.ok ? "tracked, residual " + std::to_string(attempt.residual_rms)
                                     : attempt.message)
                      << " (usual " << typical_residual_ << ")";
      if (!attempt.ok || !PlausibleAfterLoss(attempt)) continue;
      *result = attempt;
      // The old keyframe is active again; the current one goes to the archive.
      const double unit_change =
          active_.world_from_keyframe.scale() / old.world_from_keyframe.scale();
      last_motion_ = SE3d(last_motion_.rotation(), last_motion_.translation() * unit_change);
      // Velocity: kept from the prediction; none after a jump to a histogram match.
      last_frame_from_keyframe_ =
          candidate.from_prediction ? keyframe_from_cam.inverse() : attempt.frame_from_keyframe;
      ActiveKeyframe revived = std::move(recent_[k]);
      recent_.erase(recent_.begin() + static_cast<std::ptrdiff_t>(k));
      Archive(std::move(active_));
      active_ = std::move(revived);
      frames_since_keyframe_ = 0;
      ++summary_.relocalisations;
      found = true;
      break;
    }
    if (!found) tracker_.SetKeyframe(*active_.keyframe);
    summary_.time_s["relocalise"] += SecondsSince(start);
    return found;
  }

  void SwitchKeyframe(const std::shared_ptr<const ImagePyramid>& pyramid, const cv::Mat& working,
                      double timestamp_s, int64_t index, const SE3d& frame_from_keyframe,
                      std::future<TimedEdges>* edges_future) {
    const Clock::time_point start = Clock::now();
    auto keyframe = std::make_unique<Keyframe>();
    keyframe->id = next_keyframe_id_++;
    keyframe->frame_index = index;
    keyframe->timestamp_s = timestamp_s;
    keyframe->pyramid = pyramid;
    keyframe->histogram = ComputeHistogram(working);
    keyframe->depth = DepthMap(working_camera().width(), working_camera().height());
    mapper_.Propagate(*active_.keyframe, frame_from_keyframe, keyframe.get());

    Sim3d world_from_new = active_.world_from_keyframe * Sim3d(frame_from_keyframe.inverse());
    parent_of_[keyframe->id] = active_.keyframe->id;
    children_.emplace(active_.keyframe->id,
                      ChildKeyframe{active_.keyframe->frame_index, keyframe->id, index,
                                    frame_from_keyframe.rotation()});
    assert(keyframe->id == next_keyframe_id_ - 1);
    const std::optional<ManhattanFit> edges = FinishFitEdges(edges_future);
    CheckKeyframeRotation(working, keyframe->id, index, edges, &world_from_new);
    const FloorCorrection floor = CorrectionFromFloor();
    world_from_new.set_scale(world_from_new.scale() * floor.scale);
    bool absolutely_corrected = false;
    if (floor.tilt) {
      absolutely_corrected = true;
      SpreadCorrection(active_.keyframe->frame_index, index, *floor.tilt);
      world_from_new = Sim3d(world_from_new.scale(), *floor.tilt * world_from_new.rotation(),
                             world_from_new.translation());
    }
    std::vector<LocalLoopCloser::AbsoluteReference> references;
    if (const std::optional<SO3d> turn =
            CorrectionFromEdges(edges, keyframe->id, world_from_new, &references)) {
      absolutely_corrected = true;
      SpreadCorrection(active_.keyframe->frame_index, index, *turn);
      world_from_new = Sim3d(world_from_new.scale(), *turn * world_from_new.rotation(),
                             world_from_new.translation());
    }
    // Mean inverse depth back to 1: depths scale by `mean`, so the keyframe's
    // unit is 1/mean of the old one in world terms.
    const double mean = keyframe->depth.MeanInverseDepth();
    if (mean > 0.0 && keyframe->depth.CountValid() > 500) {
      keyframe->depth.Rescale(static_cast<float>(1.0 / mean));
      world_from_new.set_scale(world_from_new.scale() / mean);
      last_motion_ = SE3d(last_motion_.rotation(), last_motion_.translation() * mean);
    }
    const int gradient_pixels = mapper_.CountGradientPixels(*keyframe);
    const int propagated = keyframe->depth.CountValid();
    const double coverage = gradient_pixels > 0 ? double(propagated) / gradient_pixels : 0.0;
    int filled = 0;
    if (coverage < options_.fill_below_coverage) {
      const double prior = keyframe->depth.MeanInverseDepth();
      filled = mapper_.FillUnknown(keyframe.get(), prior > 0.0 ? static_cast<float>(prior) : 1.0f);
    }
    const int parent_id = active_.keyframe->id;
    KeepForLoops(*active_.keyframe);
    EGO_LOG(kDebug) << "keyframe " << keyframe->id << " at frame " << index << " from keyframe "
                    << parent_id << ": " << propagated << " of " << gradient_pixels
                    << " gradient pixels propagated" << (filled > 0 ? ", the rest filled" : "");
    Archive(std::move(active_));
    active_.keyframe = std::move(keyframe);
    active_.world_from_keyframe = world_from_new;
    keyframe_poses_[active_.keyframe->id] = world_from_new;
    last_frame_from_keyframe_ = SE3d();
    frames_since_keyframe_ = 0;
    ++summary_.keyframes;
    summary_.time_s["keyframe"] += SecondsSince(start);

    const LocalLoopCloser::LoopMeasurer measure_loop = [this, &pyramid](int old_id) {
      return MeasureLoop(old_id, *pyramid);
    };
    const std::optional<LocalLoopCloser::Correction> correction = loop_closer_.AddKeyframe(
        active_.keyframe->id, timestamp_s, working, active_.keyframe->histogram,
        world_from_new.rotation(), parent_id, measure_loop, absolutely_corrected, references);
    if (correction) {
      ApplyCorrection(*correction);
      if (options_.reinitialize) Reinitialize(*pyramid, parent_id, frame_from_keyframe);
    }
    tracker_.SetKeyframe(*active_.keyframe);
  }

  // A keyframe kept for loops back to it: its final depth map compacted to
  // the valid pixels (a fifth of the full map's memory) and its image at 8
  // bits, whose pyramid (four float images over five levels, 20 times the
  // memory) is rebuilt, the same, when a loop is measured.
  struct LoopKeyframe {
    int id = -1;
    int64_t frame_index = -1;
    double timestamp_s = 0.0;
    cv::Mat image;
    CompactDepthMap depth;
  };

  // The finest level's intensity at 8 bits when that is exact (the engine's
  // working images are 8-bit), else as it is.
  static cv::Mat CompactImage(const ImagePyramid& pyramid) {
    const cv::Mat& intensity = pyramid.level(0).intensity;
    cv::Mat image;
    cv::Mat back;
    intensity.convertTo(image, CV_8U);
    image.convertTo(back, CV_32F);
    return cv::norm(back, intensity, cv::NORM_INF) == 0.0 ? image : intensity.clone();
  }

  // Keyframes with their final depth, for loops back to them within the
  // loop window.
  void KeepForLoops(const Keyframe& keyframe) {
    if (!options_.loop.detect_loops || !options_.loop.average_rotations) return;
    loop_keyframes_.push_back({keyframe.id, keyframe.frame_index, keyframe.timestamp_s,
                               CompactImage(*keyframe.pyramid), CompactDepthMap(keyframe.depth)});
    while (!loop_keyframes_.empty() &&
           (loop_keyframes_.front().timestamp_s < keyframe.timestamp_s - options_.loop.window_s ||
            static_cast<int>(loop_keyframes_.size()) > options_.loop_keyframes)) {
      loop_keyframes_.pop_front();
    }
  }

  // The rotation of the new keyframe (`pyramid`, the active keyframe) from
  // the old one by direct tracking against the old keyframe's depth,
  // starting from the odometry's relative pose.
  std::optional<LocalLoopCloser::Measurement> MeasureLoop(int old_id, const ImagePyramid& pyramid) {
    const LoopKeyframe* kept = nullptr;
    for (const LoopKeyframe& k : loop_keyframes_) {
      if (k.id == old_id) kept = &k;
    }
    const auto pose = keyframe_poses_.find(old_id);
    if (kept == nullptr || pose == keyframe_poses_.end()) return std::nullopt;
    Keyframe expanded;
    expanded.id = kept->id;
    expanded.frame_index = kept->frame_index;
    expanded.timestamp_s = kept->timestamp_s;
    expanded.pyramid = MakePyramid(kept->image);
    const Clock::time_point start = Clock::now();
    expanded.depth = kept->depth.Expand();
    const Keyframe* old = &expanded;
    const Sim3d old_from_new = pose->second.inverse() * active_.world_from_keyframe;
    const SE3d guess = SE3d(old_from_new.rotation(), old_from_new.translation()).inverse();
    const TrackingResult result = tracker_.Track(*old, pyramid, guess, brightness_);
    summary_.time_s["loop_track"] += SecondsSince(start);
    EGO_LOG(kDebug) << "loop " << old_id << " -> " << active_.keyframe->id << ": "
                    << result.BriefReport();
    if (!result.ok ||
        (typical_residual_ > 0.0 &&
         result.residual_rms > options_.reacquire_residual_factor * typical_residual_)) {
      return std::nullopt;
    }
    // And back: the old keyframe's image against the new keyframe's depth.
    // A loop whose two directions disagree converged wrongly in one of them
    // (1-5 deg off in a tenth of the loops on sharp_turns, with a residual
    // as low as the good ones'); one that agrees is their mean.
    SO3d new_from_old = result.frame_from_keyframe.rotation();
    if (options_.loop.max_loop_asymmetry_deg > 0.0 && old->pyramid != nullptr) {
      const Clock::time_point back_start = Clock::now();
      const AffineBrightness back_brightness{1.0 / result.brightness_a,
                                             -result.brightness_b / result.brightness_a};
      const TrackingResult back = tracker_.Track(
          *active_.keyframe, *old->pyramid, result.frame_from_keyframe.inverse(), back_brightness);
      summary_.time_s["loop_track"] += SecondsSince(back_start);
      if (!back.ok) return std::nullopt;
      const SO3d back_new_from_old = back.frame_from_keyframe.rotation().inverse();
      const double asymmetry_deg = AngularDistance(new_from_old, back_new_from_old) * 180.0 / M_PI;
      EGO_LOG(kDebug) << "loop " << old_id << " -> " << active_.keyframe->id << ": back "
                      << asymmetry_deg << " deg from forth";
      if (asymmetry_deg > options_.loop.max_loop_asymmetry_deg) return std::nullopt;
      new_from_old =
          new_from_old * SO3d::Exp(0.5 * (new_from_old.inverse() * back_new_from_old).Log());
    }
    const double view_angle_deg = old_from_new.rotation().Log().norm() * 180.0 / M_PI;
    return LocalLoopCloser::Measurement{
        new_from_old, std::hypot(options_.loop.direct_loop_sigma_deg,
                                 options_.loop.direct_loop_sigma_per_deg * view_angle_deg)};
  }

  // The frames after keyframe frame `from` and before the new keyframe at
  // frame `to` turn by a growing part of the new keyframe's correction
  // (world-frame rotation), so that the trajectory does not jump at it.
  void SpreadCorrection(int64_t from, int64_t to, const SO3d& correction) {
    if (to <= from) return;
    const Eigen::Vector3d log = correction.Log();
    for (auto it = estimates_.rbegin(); it != estimates_.rend() && it->index > from; ++it) {
      if (it->index >= to) continue;
      const double alpha = static_cast<double>(it->index - from) / static_cast<double>(to - from);
      it->world_from_cam = SE3d(SO3d::Exp(alpha * log) * it->world_from_cam.rotation(),
                                it->world_from_cam.translation());
    }
  }

  // Starts the fit of keyframe `id`'s edges (TimedEdges) to its working
  // image: on another thread with threaded_mapping, else when FinishFitEdges
  // asks for it. The fit reads only the image and the options.
  std::future<TimedEdges> StartFitEdges(const cv::Mat& working, int id) const {
    const std::launch policy =
        options_.threaded_mapping ? std::launch::async : std::launch::deferred;
    return std::async(policy, [this, working, id] {
      TimedEdges edges;
      if (!options_.manhattan) return edges;
      const Clock::time_point start = Clock::now();
      const std::vector<LineObservation> lines =
          DetectLines(working, working_camera(), options_.manhattan_lines);
      edges.fit = FitManhattanFrame(lines, options_.manhattan_lines,
                                    options_.seed + static_cast<uint64_t>(id));
      edges.seconds = SecondsSince(start);
      return edges;
    });
  }

  std::optional<ManhattanFit> FinishFitEdges(std::future<TimedEdges>* future) {
    TimedEdges edges = future->get();
    if (edges.fit) ++summary_.manhattan_frames;
    summary_.time_s["manhattan"] += edges.seconds;
    return std::move(edges.fit);
  }

  // The rotation correction of a new keyframe from its edges' Manhattan
  // frame `fit` (FitEdges): none without one, while the reference forms, or
  // when it agrees with the estimate. Adds the Manhattan frame's
  // measurement of the keyframe's rotation to `references` (for the loop
  // closer's averaging).
  std::optional<SO3d> CorrectionFromEdges(
      const std::optional<ManhattanFit>& fit, int id, const Sim3d& world_from_new,
      std::vector<LocalLoopCloser::AbsoluteReference>* references) {
    std::optional<SO3d> correction;
    if (fit) {
      const SO3d turn = manhattan_.Update(world_from_new.rotation(), fit->cam_from_manhattan);
      EGO_LOG(kDebug) << "edges of keyframe " << id << ": " << fit->lines_per_axis[0] << "/"
                      << fit->lines_per_axis[1] << "/" << fit->lines_per_axis[2] << " of "
                      << fit->lines << ", sigma " << fit->sigma_deg << " deg, "
                      << manhattan_.last_angle_deg() << " deg off (" << manhattan_.off_run()
                      << " in a row beyond the gate), correction "
                      << turn.Log().norm() * 180.0 / M_PI << " deg";
      if (turn.Log().norm() > 0.0) {
        correction = turn;
        ++summary_.manhattan_updates;
      }
      if (const std::optional<SO3d>& measured = manhattan_.last_measured()) {
        references->push_back({*measured, Eigen::Matrix3d::Identity(),
                               options_.loop.edges_prior_sigma_deg, kEdgeReferences});
      }
    }
    return correction;
  }

  struct FloorCorrection {
    double scale = 1.0;        // For the next keyframe's scale.
    std::optional<SO3d> tilt;  // For its world rotation (left).
  };

  // The corrections of the next keyframe from the floor of the active
  // keyframe, whose depth has seen all its frames (EgomotionOptions::
  // ground_scale and ground_tilt); none when there is no floor or while the
  // references form.
  FloorCorrection CorrectionFromFloor() {
    FloorCorrection correction;
    const Sim3d& world_from_keyframe = active_.world_from_keyframe;
    const Eigen::Vector3d down_in_world =
        world_from_keyframe.rotation().matrix() * Eigen::Vector3d::UnitY();
    down_sum_ += down_in_world;
    if (!options_.ground_scale && !options_.ground_tilt) return correction;
    const Clock::time_point start = Clock::now();
    const Eigen::Vector3d down_in_cam =
        world_from_keyframe.rotation().matrix().transpose() * down_sum_;
    const std::optional<GroundPlane> plane =
        FitGroundPlane(active_.keyframe->depth, working_camera(), down_in_cam, options_.ground,
                       options_.seed + static_cast<uint64_t>(active_.keyframe->id));
    if (plane && options_.ground_tilt) {
      const Eigen::Vector3d floor_down =
          world_from_keyframe.rotation().matrix() * plane->normal_in_cam;
      const SO3d tilt = floor_tilt_.Update(floor_down);
      EGO_LOG(kDebug) << "floor of keyframe " << active_.keyframe->id << ": "
                      << floor_tilt_.last_angle_deg() << " deg off the reference ("
                      << floor_tilt_.off_run() << " in a row beyond the gate), tilt correction "
                      << tilt.Log().norm() * 180.0 / M_PI << " deg";
      if (tilt.Log().norm() > 0.0) {
        correction.tilt = tilt;
        ++summary_.ground_tilt_updates;
      }
      // The floor measures the active keyframe's tilt, for the averaging.
      if (const std::optional<SO3d>& turn = floor_tilt_.last_measured_turn()) {
        const Eigen::Vector3d down = floor_tilt_.reference_down();
        loop_closer_.AddAbsoluteReference(active_.keyframe->id,
                                          {*turn * world_from_keyframe.rotation(),
                                           Eigen::Matrix3d::Identity() - down * down.transpose(),
                                           options_.loop.floor_prior_sigma_deg, kFloorReferences});
      }
    }
    double factor = 1.0;
    if (plane && options_.ground_scale) {
      const double height = plane->height * world_from_keyframe.scale();
      if (static_cast<int>(reference_heights_.size()) < options_.ground_reference_keyframes) {
        reference_heights_.push_back(height);
        if (static_cast<int>(reference_heights_.size()) == options_.ground_reference_keyframes) {
          std::vector<double> sorted = reference_heights_;
          std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
          reference_height_ = sorted[sorted.size() / 2];
        }
      } else {
        // A floor far off is taken (clamped) only when the next ones agree:
        // then the scale, not the floor, is what changed.
        const double log_ratio = std::log(reference_height_ / height);
        const double limit = options_.ground_max_log_ratio;
        // Beyond the limit, consecutive floors agree when each is within
        // ground_scale_agree_log of the one before (as the factors applied
        // since moved it): then the scale, not the floor, jumped, and the
        // whole ratio is corrected, by the same gain.
        const bool whole = options_.ground_scale_agree_log > 0.0;
        const bool agrees = ground_off_run_ > 0 &&
                            (!whole || std::abs(std::log(height / ground_last_off_height_)) <=
                                           options_.ground_scale_agree_log);
        ground_off_run_ = std::abs(log_ratio) <= limit ? 0 : (agrees ? ground_off_run_ + 1 : 1);
        if (ground_off_run_ == 0 || ground_off_run_ >= options_.ground_confirm_keyframes) {
          const double taken =
              ground_off_run_ == 0 || !whole ? std::clamp(log_ratio, -limit, limit) : log_ratio;
          factor = std::exp(options_.ground_scale_gain * taken);
          ++summary_.ground_scale_updates;
        }
        ground_last_off_height_ = height * factor;
        EGO_LOG(kDebug) << "floor of keyframe " << active_.keyframe->id << ": height " << height
                        << " (reference " << reference_height_ << "), " << plane->inliers << " of "
                        << plane->candidates << " points, scale factor " << factor;
      }
    }
    summary_.time_s["ground_scale"] += SecondsSince(start);
    correction.scale = factor;
    return correction;
  }

  // The rotation check of a new keyframe (EgomotionOptions::rotation_check):
  // against the keyframe rotation_check_span keyframes back (the parent by
  // default), or the last one when that pair has no 2D rotation. When
  // CheckRotation says so, the new keyframe's world rotation becomes the old
  // one's composed with the 2D rotation; its position stays.
  void CheckKeyframeRotation(const cv::Mat& working, int id, int64_t frame_index,
                             const std::optional<ManhattanFit>& edges, Sim3d* world_from_new) {
    if (!options_.check_keyframe_rotations) return;
    const Clock::time_point start = Clock::now();
    auto features = std::make_shared<const PairwiseFeatures>(
        ExtractPairwiseFeatures(working, options_.rotation_check.pairwise));
    // The keyframe rotation_check_span back (else the oldest kept), then the
    // parent. The deque keeps one more, the parent's parent, for the triangle.
    const size_t kept = checked_keyframes_.size();
    const size_t span = static_cast<size_t>(options_.rotation_check_span);
    std::vector<const CheckedKeyframe*> candidates;
    if (kept > 0) candidates.push_back(&checked_keyframes_[kept >= span ? kept - span : 0]);
    if (kept > 1 && candidates.front() != &checked_keyframes_.back()) {
      candidates.push_back(&checked_keyframes_.back());
    }
    std::optional<SO3d> two_d_from_parent;
    for (const CheckedKeyframe* old : candidates) {
      const auto pose = keyframe_poses_.find(old->id);
      if (pose == keyframe_poses_.end()) continue;
      const SO3d world_from_old = pose->second.rotation();
      const SO3d tracked = world_from_new->rotation().inverse() * world_from_old;
      const Eigen::Vector3d tracked_translation =
          (world_from_new->inverse() * pose->second).translation();
      RotationCheck check = CheckRotation(*old->features, *features, working_camera(), tracked,
                                          options_.rotation_check, &tracked_translation);
      if (!check.measured) continue;
      // The veto: the depth-free frame-to-frame priors composed over the
      // same frames agree with the tracked rotation (two independent
      // estimates against one), e.g. an essential matrix that traded
      // rotation for translation on a floor-dominated pair.
      // CheckRotation's own veto: the tracked rotation explains the matches
      // as well (it counted the inliers at it only for a replacement).
      const bool not_contradicted = check.checked_inliers >= 0 && !check.replace;
      if (not_contradicted) ++summary_.rotation_checks_vetoed;
      bool vetoed = false;
      if (check.replace && options_.rotation_check_prior_veto_deg > 0.0 &&
          prior_chain_start_ == old->frame_index && prior_chain_last_ == frame_index) {
        const double to_tracked = (prior_chain_ * tracked.inverse()).Log().norm() * 180.0 / M_PI;
        const double to_2d =
            (prior_chain_ * check.rotation.b_from_a.inverse()).Log().norm() * 180.0 / M_PI;
        if (to_tracked <= options_.rotation_check_prior_veto_deg && to_2d > to_tracked) {
          check.replace = false;
          vetoed = true;
          ++summary_.rotation_checks_vetoed;
        }
      }
      // The edges' veto: the new keyframe's Manhattan frame says its tracked
      // world rotation is right, and the 2D one is farther from it.
      bool edges_agree = false;
      std::string edges_angles;
      if (check.replace && edges && options_.rotation_check_edges_veto_deg > 0.0) {
        const SO3d world_from_2d = world_from_old * check.rotation.b_from_a.inverse();
        const std::optional<double> to_tracked =
            manhattan_.AngleOffDeg(world_from_new->rotation(), edges->cam_from_manhattan);
        const std::optional<double> to_2d =
            manhattan_.AngleOffDeg(world_from_2d, edges->cam_from_manhattan);
        if (to_tracked && to_2d) {
          edges_angles = " (the edges " + std::to_string(*to_tracked) +
                         " deg from the tracked one, " + std::to_string(*to_2d) +
                         " from the 2D one)";
        }
        if (to_tracked && to_2d && *to_tracked <= options_.rotation_check_edges_veto_deg &&
            *to_2d > *to_tracked) {
          check.replace = false;
          edges_agree = true;
          ++summary_.rotation_checks_vetoed;
        }
      }
      if (old == &checked_keyframes_.back()) two_d_from_parent = check.rotation.b_from_a;
      // The triangle: a 2D rotation from the parent that is right closes the
      // triangle with the 2D rotations grandparent -> parent and grandparent
      // -> new; a confident but wrong one (an essential matrix that traded
      // rotation for translation) does not.
      bool open_triangle = false;
      if (check.replace && options_.rotation_check_triangle_deg > 0.0 &&
          old == &checked_keyframes_.back() && kept >= 2 &&
          checked_keyframes_[kept - 1].two_d_from_previous) {
        const CheckedKeyframe& grandparent = checked_keyframes_[kept - 2];
        const auto grandparent_pose = keyframe_poses_.find(grandparent.id);
        if (grandparent_pose != keyframe_poses_.end()) {
          const SO3d tracked_from_grandparent =
              world_from_new->rotation().inverse() * grandparent_pose->second.rotation();
          const RotationCheck long_check =
              CheckRotation(*grandparent.features, *features, working_camera(),
                            tracked_from_grandparent, options_.rotation_check);
          if (long_check.measured &&
              long_check.rotation.inliers >= options_.rotation_check_triangle_min_inliers) {
            const SO3d closed =
                check.rotation.b_from_a * *checked_keyframes_[kept - 1].two_d_from_previous;
            const double error_deg =
                (long_check.rotation.b_from_a * closed.inverse()).Log().norm() * 180.0 / M_PI;
            // The tracked rotation from the grandparent, to which the long
            // check compared the long 2D rotation, must close better: on a
            // bent world it is the tracked chain that does not close.
            if (error_deg > options_.rotation_check_triangle_deg &&
                (long_check.disagreement_deg < error_deg ||
                 error_deg > options_.rotation_check_triangle_max_deg)) {
              check.replace = false;
              open_triangle = true;
              ++summary_.rotation_checks_vetoed;
            }
            EGO_LOG(kDebug) << "keyframe " << grandparent.id << " -> " << id
                            << ": the 2D triangle closes to " << error_deg << " deg, the tracked "
                            << "rotation to " << long_check.disagreement_deg << " deg";
          }
        }
      }
      EGO_LOG(kDebug) << "keyframe " << old->id << " -> " << id << ": 2D rotation "
                      << PairwiseModelName(check.rotation.model) << " " << check.rotation.inliers
                      << "/" << check.rotation.matches << " inliers, sigma "
                      << check.rotation.sigma_deg << " deg, " << check.disagreement_deg
                      << " deg from the tracked one; 2D ["
                      << (check.rotation.b_from_a.Log() * (180.0 / M_PI)).transpose()
                      << "] tracked [" << (tracked.Log() * (180.0 / M_PI)).transpose() << "]"
                      << (check.posed_inliers >= 0 ? " (" + std::to_string(check.posed_inliers) +
                                                         " inliers at the tracked pose)"
                                                   : std::string())
                      << (check.checked_inliers >= 0
                              ? " (" + std::to_string(check.checked_inliers) +
                                    " inliers at the tracked rotation)"
                              : std::string())
                      << edges_angles << (check.replace ? ", replaced" : "")
                      << (vetoed ? ", kept: the rotation priors agree with the tracked one" : "")
                      << (edges_agree ? ", kept: the edges agree with the tracked one" : "")
                      << (open_triangle ? ", kept: the 2D triangle does not close" : "")
                      << (not_contradicted ? ", kept: the matches do not contradict it" : "");
      if (check.replace) {
        const SO3d corrected = world_from_old * check.rotation.b_from_a.inverse();
        SpreadCorrection(old->frame_index, frame_index,
                         corrected * world_from_new->rotation().inverse());
        *world_from_new = Sim3d(world_from_new->scale(), corrected, world_from_new->translation());
        ++summary_.rotation_checks_applied;
      }
      break;
    }
    prior_chain_ = SO3d();
    prior_chain_start_ = prior_chain_last_ = frame_index;
    checked_keyframes_.push_back({id, frame_index, std::move(features), two_d_from_parent});
    while (static_cast<int>(checked_keyframes_.size()) > options_.rotation_check_span + 1) {
      checked_keyframes_.pop_front();
    }
    summary_.time_s["rotation_check"] += SecondsSince(start);
  }

  // New rotations of keyframes from rotation averaging; with turn_positions
  // the keyframes after them move with them (TurnKeyframePath), else their
  // positions stay.
  void ApplyCorrection(const LocalLoopCloser::Correction& correction) {
    std::vector<int> changed;
    if (options_.turn_positions) {
      std::map<int, SO3d> rotations;
      for (const auto& [id, rotation] : correction.world_from_keyframe) {
        if (keyframe_poses_.count(id) > 0) rotations[id] = rotation;
      }
      changed = TurnKeyframePath(parent_of_, rotations, &keyframe_poses_);
    } else {
      for (const auto& [id, rotation] : correction.world_from_keyframe) {
        const auto found = keyframe_poses_.find(id);
        if (found == keyframe_poses_.end()) continue;
        found->second.rotation() = rotation;
        changed.push_back(id);
      }
    }
    for (const int id : changed) {
      const Sim3d& pose = keyframe_poses_.at(id);
      corrected_keyframes_.insert(id);
      if (active_.keyframe->id == id) active_.world_from_keyframe = pose;
      for (ActiveKeyframe& old : recent_) {
        if (old.keyframe->id == id) old.world_from_keyframe = pose;
      }
    }
    ++summary_.rotation_corrections;
  }

  // The paper's re-initialisation: the new keyframe's translation from its
  // parent re-estimated by one Gauss-Newton step of the direct alignment at
  // the finest level, from the averaged rotations and the old translation.
  void Reinitialize(const ImagePyramid& pyramid, int parent_id,
                    const SE3d& tracked_frame_from_parent) {
    if (recent_.empty() || recent_.front().keyframe->id != parent_id) return;
    const Clock::time_point start = Clock::now();
    const ActiveKeyframe& parent = recent_.front();
    const SE3d guess(
        active_.world_from_keyframe.rotation().inverse() * parent.world_from_keyframe.rotation(),
        tracked_frame_from_parent.translation());
    const TrackingResult refined = tracker_.RefineTranslation(
        *parent.keyframe, pyramid, guess, brightness_, options_.tracker.finest_level);
    if (refined.ok) {
      const Sim3d from_parent =
          parent.world_from_keyframe * Sim3d(refined.frame_from_keyframe.inverse());
      Sim3d pose(active_.world_from_keyframe.scale(), from_parent.rotation(),
                 from_parent.translation());
      active_.world_from_keyframe = pose;
      keyframe_poses_[active_.keyframe->id] = pose;
      ++summary_.reinitializations;
    }
    summary_.time_s["reinitialize"] += SecondsSince(start);
  }

  // After loop closures: the pose of every frame of a keyframe that rotation
  // averaging corrected from that keyframe's final pose, turned by a growing
  // part of the rotation between where the keyframe's tracking put its child
  // and where the child is now. That rotation holds what changed the child
  // after it was tracked (the rotation check, the floor's tilt, the edges,
  // the averaging's share of the loop's error for that edge): applied at the
  // child alone it would be a step in the trajectory (up to 2 deg between
  // two frames on sharp_turns), spread it is what SpreadCorrection did
  // before the averaging. The frames of the other keyframes keep theirs.
  void RecomposeFromKeyframes() {
    for (FrameEstimate& e : estimates_) {
      if (e.status != FrameStatus::kTracked && e.status != FrameStatus::kLost) continue;
      if (corrected_keyframes_.count(e.keyframe_id) == 0) continue;
      const auto found = keyframe_poses_.find(e.keyframe_id);
      if (found == keyframe_poses_.end()) continue;
      e.world_from_cam = ComposePose(found->second, e.keyframe_from_cam);
      const auto child = children_.find(e.keyframe_id);
      if (child == children_.end()) continue;
      const ChildKeyframe& c = child->second;
      if (e.index <= c.parent_frame_index || e.index >= c.frame_index) continue;
      const auto child_pose = keyframe_poses_.find(c.id);
      if (child_pose == keyframe_poses_.end()) continue;
      const SO3d mismatch =
          child_pose->second.rotation() * c.child_from_parent * found->second.rotation().inverse();
      const double alpha = static_cast<double>(e.index - c.parent_frame_index) /
                           static_cast<double>(c.frame_index - c.parent_frame_index);
      e.world_from_cam = SE3d(SO3d::Exp(alpha * mismatch.Log()) * e.world_from_cam.rotation(),
                              e.world_from_cam.translation());
    }
  }

  // Tracking stayed lost: start a new segment at the current frame, anchored
  // at the last estimate so the trajectory goes on from there.
  void Restart(const cv::Mat& working, double timestamp_s, int64_t index, FrameEstimate& estimate) {
    CompletePendingUpdate();
    ++summary_.breaks;
    ++segment_;
    EGO_LOG(kInfo) << "tracking lost for " << lost_run_ << " frames; restarting at frame " << index
                   << " (break " << summary_.breaks << ")";
    anchor_ = Sim3d(active_.world_from_keyframe.scale(), estimate.world_from_cam.rotation(),
                    estimate.world_from_cam.translation());
    initialized_ = false;
    lost_run_ = 0;
    previous_pyramid_ = nullptr;
    recent_.clear();
    loop_keyframes_.clear();  // The new segment has a map (and a scale) of its own.
    checked_keyframes_.clear();
    buffer_.clear();
    reference_ = 0;
    BufferedFrame frame{index, timestamp_s, working, {}};
    cv::goodFeaturesToTrack(working, frame.corners, options_.init_corners, 0.01, 8.0);
    buffer_.push_back(std::move(frame));
    // This frame is the new reference; its estimate comes when the start succeeds.
    estimate.status = FrameStatus::kInitializing;
    estimate.segment = segment_;
  }

  // Lost frames between tracked frames of one segment get poses on the
  // geodesic between their neighbours.
  void InterpolateLostRuns() {
    size_t k = 0;
    while (k < estimates_.size()) {
      if (estimates_[k].status != FrameStatus::kLost) {
        ++k;
        continue;
      }
      size_t end = k;
      while (end < estimates_.size() && estimates_[end].status == FrameStatus::kLost) ++end;
      if (k > 0 && end < estimates_.size() &&
          estimates_[k - 1].segment == estimates_[end].segment &&
          estimates_[end].status == FrameStatus::kTracked) {
        const FrameEstimate& before = estimates_[k - 1];
        const FrameEstimate& after = estimates_[end];
        for (size_t m = k; m < end; ++m) {
          const double alpha = (estimates_[m].timestamp_s - before.timestamp_s) /
                               std::max(after.timestamp_s - before.timestamp_s, 1e-9);
          estimates_[m].world_from_cam =
              Interpolate(before.world_from_cam, after.world_from_cam, alpha);
          estimates_[m].status = FrameStatus::kInterpolated;
        }
      }
      k = end;
    }
  }

  CameraModel source_;
  Undistorter undistorter_;
  EgomotionOptions options_;
  DirectTracker tracker_;
  DepthMapper mapper_;
  LocalLoopCloser loop_closer_;
  std::map<int, Sim3d> keyframe_poses_;      // world_from_keyframe of every keyframe, by id.
  std::deque<LoopKeyframe> loop_keyframes_;  // Oldest first.

  bool initialized_ = false;
  std::vector<BufferedFrame> buffer_;
  size_t reference_ = 0;
  Sim3d anchor_;  // World pose of the next segment's first keyframe.
  ActiveKeyframe active_;
  int next_keyframe_id_ = 0;
  int frames_since_keyframe_ = 0;
  int lost_run_ = 0;
  int segment_ = 0;
  SE3d last_frame_from_keyframe_;
  SE3d last_motion_;  // cam_k from cam_k-1, in the keyframe's unit.
  // Ground scale: the sum of the keyframes' down axes in the world (gravity),
  // the first floor heights and their median [world units].
  Eigen::Vector3d down_sum_ = Eigen::Vector3d::Zero();
  std::vector<double> reference_heights_;
  double reference_height_ = 0.0;
  FloorTiltTracker floor_tilt_;
  ManhattanTracker manhattan_;
  std::set<int> corrected_keyframes_;  // By rotation averaging (ApplyCorrection).
  // The keyframe made from each keyframe's tracking (the first one, when a
  // relocalisation revived the parent later), for RecomposeFromKeyframes.
  struct ChildKeyframe {
    int64_t parent_frame_index = 0;
    int id = -1;
    int64_t frame_index = 0;
    SO3d child_from_parent;  // As tracked, before any correction.
  };
  std::map<int, ChildKeyframe> children_;  // By the parent's id.
  std::map<int, int> parent_of_;           // The keyframe each keyframe was made from, by id.
  int ground_off_run_ = 0;                 // Floors in a row more than ground_max_log_ratio off.
  double ground_last_off_height_ = 1.0;    // The last one's, times the factor applied then.
  // The last rotation_check_span keyframes with their ORB features, oldest first.
  struct CheckedKeyframe {
    int id;
    int64_t frame_index;
    std::shared_ptr<const PairwiseFeatures> features;
    std::optional<SO3d> two_d_from_previous;  // The 2D rotation from the keyframe before.
  };
  std::deque<CheckedKeyframe> checked_keyframes_;
  // The rotation priors composed from frame prior_chain_start_ (the last
  // checked keyframe's) to prior_chain_last_ (-2: broken).
  SO3d prior_chain_;
  int64_t prior_chain_start_ = -2;
  int64_t prior_chain_last_ = -2;
  int tracked_run_ = 0;  // Frames tracked in a row (last_motion_ measured from 2 of them).
  std::shared_ptr<const ImagePyramid> previous_pyramid_;  // Of the last frame tracked or lost.
  std::deque<ActiveKeyframe> recent_;                     // Newest first, for relocalisation.
  double typical_residual_ = 0.0;  // Running mean of the tracked frames' residuals.
  AffineBrightness brightness_;
  // The depth update in flight (or, without the thread, still to run).
  std::shared_ptr<const ImagePyramid> pending_pyramid_;
  SE3d pending_frame_from_keyframe_;
  std::future<double> pending_future_;
  // The worker's tracker points of the refined depth and their working memory.
  DirectTracker::KeyframePoints worker_points_;
  DirectTracker::PointScratch worker_scratch_;
  std::vector<FrameEstimate> estimates_;
  EgomotionSummary summary_;
};

StatusOr<std::unique_ptr<EgomotionEstimator>> EgomotionEstimator::Create(
    const CameraModel& source_camera, const EgomotionOptions& options) {
  std::string why;
  if (!options.Check(&why)) return InvalidArgumentError(why);
  StatusOr<Undistorter> undistorter = Undistorter::Create(source_camera, options.undistort);
  if (!undistorter.ok()) return undistorter.status();
  return std::unique_ptr<EgomotionEstimator>(new EgomotionEstimator(
      std::make_unique<Impl>(source_camera, std::move(undistorter).value(), options)));
}

EgomotionEstimator::EgomotionEstimator(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
EgomotionEstimator::~EgomotionEstimator() = default;

FrameEstimate EgomotionEstimator::Process(const cv::Mat& gray, double timestamp_s, int64_t index) {
  return impl_->Process(gray, timestamp_s, index);
}

std::vector<FrameEstimate> EgomotionEstimator::Finish() { return impl_->Finish(); }
EgomotionSummary EgomotionEstimator::summary() const { return impl_->summary(); }
const PinholeCamera& EgomotionEstimator::working_camera() const { return impl_->working_camera(); }

}  // namespace ego
