#include "core/egomotion_estimator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <future>
#include <map>
#include <optional>
#include <sstream>

#include "core/base/logging.h"
#include "core/base/math.h"
#include "core/base/timing.h"
#include "core/engine/keyframe_graph.h"
#include "core/engine/legacy_check.h"
#include "core/engine/mapping_worker.h"
#include "core/geometry/sim3.h"
#include "core/image/histogram.h"
#include "core/image/image_pyramid.h"
#include "core/vo/keyframe.h"

namespace ego {
namespace {

// The loop closer's groups of absolute references, each with a bias of its
// own in the averaging (LocalLoopCloser::AbsoluteReference::group).
constexpr int kFloorReferences = 0;
constexpr int kEdgeReferences = 1;

// A keyframe kept for loops back to it: its final depth map compacted to the
// valid pixels (a fifth of the full map's memory) and its image at 8 bits,
// whose pyramid (four float images over five levels, 20 times the memory)
// is rebuilt, the same, when a loop is measured.
struct LoopKeyframe {
  int id = -1;
  int64_t frame_index = -1;
  double timestamp_s = 0.0;
  cv::Mat image;
  CompactDepthMap depth;
};

// The finest level's intensity at 8 bits when that is exact (the engine's
// working images are 8-bit), else as it is.
cv::Mat CompactImage(const ImagePyramid& pyramid) {
  const cv::Mat& intensity = pyramid.level(0).intensity;
  cv::Mat image;
  cv::Mat back;
  intensity.convertTo(image, CV_8U);
  image.convertTo(back, CV_32F);
  return cv::norm(back, intensity, cv::NORM_INF) == 0.0 ? image : intensity.clone();
}

// The Manhattan frame of a new keyframe's straight edges, if they give one,
// and the seconds it took.
struct TimedEdges {
  std::optional<ManhattanFit> fit;
  double seconds = 0.0;
};

}  // namespace

Status EgomotionOptions::Validate() const {
  EGO_RETURN_IF_ERROR(internal::CheckedField(undistort, "undistort"));
  EGO_RETURN_IF_ERROR(tracking.Validate());
  EGO_RETURN_IF_ERROR(internal::CheckedField(mapper, "mapper"));
  EGO_RETURN_IF_ERROR(loop.Validate());
  if (pyramid_levels < tracking.tracker.coarsest_level + 1) {
    return InvalidArgumentError(
        "pyramid_levels must be at least tracking.tracker.coarsest_level + 1 (" +
        std::to_string(tracking.tracker.coarsest_level + 1) + ", is " +
        std::to_string(pyramid_levels) + ")");
  }
  EGO_RETURN_IF_ERROR(keyframes.Validate());
  EGO_RETURN_IF_ERROR(init.Validate());
  EGO_RETURN_IF_ERROR(relocalise.Validate());
  EGO_RETURN_IF_ERROR(rotation_check.Validate());
  EGO_RETURN_IF_ERROR(floor.Validate());
  return manhattan.Validate();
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
        tracker_(options.tracking.tracker),
        mapper_(options.mapper),
        worker_(&mapper_, &tracker_, options.threaded_mapping),
        loop_closer_(options.loop.closer, undistorter_.working_camera()),
        init_(options.init),
        relocalizer_(options.relocalise),
        rotation_check_(options.rotation_check, undistorter_.working_camera()),
        floor_(options.floor, undistorter_.working_camera(), options.seed),
        manhattan_(options.manhattan.correction) {}

  ~Impl() { CompleteMapping(); }

  FrameEstimate Process(const cv::Mat& gray, double timestamp_s, int64_t index) {
    const SteadyClock::time_point start = SteadyClock::now();
    cv::Mat working;
    undistorter_.Apply(gray, &working);
    summary_.time_s["undistort"] += SecondsSince(start);
    ++summary_.frames;
    const FrameEstimate estimate = initialized_ ? TrackAndMap(working, timestamp_s, index)
                                                : Initialize(working, timestamp_s, index);
    summary_.time_s["total"] += SecondsSince(start);
    return estimate;
  }

  std::vector<FrameEstimate> Finish() {
    CompleteMapping();
    // A video that ended before the two-view start succeeded: use what there is.
    if (!initialized_ && !init_.empty()) StartSegment(std::nullopt);
    if (summary_.rotation_corrections > 0) graph_.Recompose(&estimates_);
    InterpolateLostRuns(&estimates_);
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
  std::shared_ptr<const ImagePyramid> MakePyramid(const cv::Mat& working) {
    const SteadyClock::time_point start = SteadyClock::now();
    ImagePyramidOptions pyramid_options;
    pyramid_options.levels = options_.pyramid_levels;
    auto pyramid = std::make_shared<const ImagePyramid>(working, working_camera(), pyramid_options);
    summary_.time_s["pyramid"] += SecondsSince(start);
    return pyramid;
  }

  // Waits for (or runs) the depth update in flight, which hands the refined
  // depth to the tracker.
  void CompleteMapping() {
    const MappingWorker::Timing timing = worker_.Complete();
    if (timing.map == 0.0 && timing.map_wait == 0.0 && timing.track == 0.0) return;
    summary_.time_s["map"] += timing.map;
    if (options_.threaded_mapping) {
      summary_.time_s["map_wait"] += timing.map_wait;
    } else {
      summary_.time_s["track"] += timing.track;
    }
  }

  // --- Start ---------------------------------------------------------------

  FrameEstimate Initialize(const cv::Mat& working, double timestamp_s, int64_t index) {
    const SteadyClock::time_point start = SteadyClock::now();
    const TwoViewInitializer::Next next = init_.Add(working, timestamp_s, index);
    bool started = false;
    if (next == TwoViewInitializer::Next::kForceRandom) {
      started = StartSegment(std::nullopt);
    } else if (next == TwoViewInitializer::Next::kTry) {
      if (std::optional<TwoViewStart> two_view = init_.TryTwoView(working_camera())) {
        started = StartSegment(std::move(two_view));
      }
    }
    summary_.time_s["initialize"] += SecondsSince(start);
    if (!started) return Pending(index, timestamp_s);
    return estimates_.back();
  }

  FrameEstimate Pending(int64_t index, double timestamp_s) const {
    FrameEstimate e;
    e.index = index;
    e.timestamp_s = timestamp_s;
    e.status = FrameStatus::kInitializing;
    e.segment = segment_;
    return e;
  }

  // Starts the segment at the buffer's reference frame, from the two views
  // or, without them, the paper's random depth; then tracks the buffered
  // frames after it. Returns true (the buffered frames have poses).
  bool StartSegment(std::optional<TwoViewStart> two_view) {
    const BufferedFrame& reference = init_.reference();
    auto keyframe = std::make_unique<Keyframe>();
    keyframe->id = next_keyframe_id_++;
    keyframe->frame_index = reference.index;
    keyframe->timestamp_s = reference.timestamp_s;
    keyframe->pyramid = MakePyramid(reference.working);
    keyframe->histogram = ComputeHistogram(reference.working);
    keyframe->depth = DepthMap(working_camera().width(), working_camera().height());
    if (two_view) {
      mapper_.InitializeFromPoints(keyframe.get(), two_view->points);
    } else {
      mapper_.InitializeRandom(keyframe.get(), options_.seed + static_cast<uint64_t>(segment_));
    }
    if (summary_.initialization.empty()) summary_.initialization = two_view ? "two-view" : "random";
    EGO_LOG(kDebug) << "start (" << (two_view ? "two-view" : "random") << ") at frame "
                    << reference.index << " after " << init_.size() << " frames, "
                    << keyframe->depth.CountValid() << " depth pixels";
    active_.keyframe = std::move(keyframe);
    active_.world_from_keyframe = anchor_;
    graph_.SetPose(active_.keyframe->id, anchor_);
    loop_closer_.AddKeyframe(active_.keyframe->id, reference.timestamp_s, reference.working,
                             active_.keyframe->histogram, anchor_.rotation(), std::nullopt);
    ++summary_.keyframes;
    tracker_.SetKeyframe(*active_.keyframe);
    initialized_ = true;
    frames_since_keyframe_ = 0;

    // Frames before the reference (kept for a random start) get its pose.
    for (size_t k = 0; k < init_.reference_index(); ++k) {
      FrameEstimate e = Pending(init_.frame(k).index, init_.frame(k).timestamp_s);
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
    motion_.last_frame_from_keyframe = SE3d();
    motion_.last_motion = SE3d();

    // With two views, refine the depth with the far frame first, so that the
    // frames in between track against a better map.
    std::vector<BufferedFrame> rest = init_.TakeFramesAfterReference();
    if (two_view && !rest.empty()) {
      const auto pyramid = MakePyramid(rest.back().working);
      TrackingResult result =
          tracker_.Track(*active_.keyframe, *pyramid, two_view->current_from_reference);
      if (result.ok) {
        mapper_.Update(active_.keyframe.get(), *pyramid, result.frame_from_keyframe);
        tracker_.SetKeyframe(*active_.keyframe);
      }
      const double steps = static_cast<double>(rest.size());
      motion_.last_motion = SE3d::Exp(two_view->current_from_reference.Log() / steps);
    }
    for (BufferedFrame& b : rest) {
      estimates_.push_back(TrackAndMap(b.working, b.timestamp_s, b.index, /*record=*/false));
    }
    return true;
  }

  // --- Tracking --------------------------------------------------------------

  // The depth-free rotation from the previous frame to this one, with the
  // constant-velocity translation; none when it cannot be measured.
  std::optional<SE3d> RotationPrior(const ImagePyramid& pyramid) {
    if (!options_.tracking.use_rotation_prior || previous_pyramid_ == nullptr) return std::nullopt;
    const SteadyClock::time_point start = SteadyClock::now();
    const RotationAlignment alignment =
        AlignRotation(*previous_pyramid_, pyramid, motion_.last_motion.rotation(),
                      options_.tracking.rotation_prior);
    summary_.time_s["rotation_prior"] += SecondsSince(start);
    if (!alignment.ok) return std::nullopt;
    return SE3d(alignment.current_from_previous, motion_.last_motion.translation());
  }

  // Tracks the frame from the guesses in turn; false in `*tracked` when none
  // gives a plausible result.
  TrackingResult TrackGuesses(const ImagePyramid& pyramid,
                              const std::vector<TrackingHypothesis>& guesses,
                              const CenterPrior& centre_prior, int64_t index, size_t* used) {
    TrackingResult result;
    for (size_t hypothesis = 0; hypothesis < guesses.size(); ++hypothesis) {
      const TrackingHypothesis& guess = guesses[hypothesis];
      *used = hypothesis;
      result = tracker_.Track(*active_.keyframe, pyramid, guess.frame_from_keyframe, brightness_,
                              guess.skip_sparse_levels, centre_prior);
      if (result.ok && !PlausibleAfterLoss(result)) {
        result.ok = false;
        result.message = "residual " + std::to_string(result.residual_rms) +
                         " too high to take up tracking again";
      }
      if (result.ok) return result;
      EGO_LOG(kDebug) << "frame " << index << ": guess " << hypothesis
                      << (guess.from_prior ? " (prior)" : "") << ": " << result.BriefReport();
      // While lost, only the predictions: that keeps the cost bounded.
      if (lost_run_ > 0 && !guesses[std::min(hypothesis + 1, guesses.size() - 1)].from_prior) {
        break;
      }
    }
    *used = guesses.size();
    return result;
  }

  // A tracked result that turned otherwise than the measured rotation prior
  // is suspect: the prior's guesses are tracked too, and the result that
  // agrees better with that independent measurement is kept (residuals do
  // not decide: a wrong pose with fewer points in view can have the lower
  // one). False when the kept result is still beyond prior_reject_deg.
  bool ArbitrateWithPrior(const ImagePyramid& pyramid,
                          const std::vector<TrackingHypothesis>& guesses,
                          const CenterPrior& centre_prior, const SE3d& prior_motion, int64_t index,
                          TrackingResult* result) {
    const double disagreement_deg =
        StepAngleToPriorDeg(result->frame_from_keyframe, motion_, prior_motion);
    if (disagreement_deg <= options_.tracking.prior_check_deg) return true;
    for (const TrackingHypothesis& guess : guesses) {
      if (!guess.from_prior) continue;
      const TrackingResult second =
          tracker_.Track(*active_.keyframe, pyramid, guess.frame_from_keyframe, brightness_,
                         guess.skip_sparse_levels, centre_prior);
      EGO_LOG(kDebug) << "frame " << index << ": tracked rotation " << disagreement_deg
                      << " deg off the prior; residual " << result->residual_rms << " vs "
                      << second.residual_rms << " from the prior"
                      << (guess.skip_sparse_levels ? " (finer levels)" : "");
      if (second.ok) {
        if (StepAngleToPriorDeg(second.frame_from_keyframe, motion_, prior_motion) <
            disagreement_deg) {
          *result = second;
        }
        break;
      }
    }
    const double kept_deg = StepAngleToPriorDeg(result->frame_from_keyframe, motion_, prior_motion);
    if (options_.tracking.prior_reject_deg > 0.0 && kept_deg > options_.tracking.prior_reject_deg) {
      EGO_LOG(kDebug) << "frame " << index << ": tracked " << kept_deg
                      << " deg off the prior, not taken";
      result->ok = false;
      return false;
    }
    return true;
  }

  // Tracks the frame against the active keyframe (or, failing that, a
  // recent one); false in `*tracked` when it is lost.
  TrackingResult TrackFrame(const ImagePyramid& pyramid, const std::optional<SE3d>& prior_motion,
                            int64_t index, bool* tracked) {
    const SteadyClock::time_point track_start = SteadyClock::now();
    const std::vector<TrackingHypothesis> guesses =
        TrackingHypotheses(motion_, prior_motion, options_.tracking.max_rotation_hypothesis_deg);
    const CenterPrior centre_prior = MotionCenterPrior(motion_, options_.tracking.motion_prior);
    size_t used = 0;
    TrackingResult result = TrackGuesses(pyramid, guesses, centre_prior, index, &used);
    *tracked = used < guesses.size();
    if (*tracked && !guesses[used].from_prior && prior_motion) {
      *tracked = ArbitrateWithPrior(pyramid, guesses, centre_prior, *prior_motion, index, &result);
    }
    if (!*tracked) {
      CompleteMapping();
      const SE3d predicted =
          prior_motion.value_or(motion_.last_motion) * motion_.last_frame_from_keyframe;
      *tracked = Relocalise(pyramid, predicted, &result);
    }
    summary_.time_s["track"] += SecondsSince(track_start);
    CompleteMapping();
    return result;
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
    const std::optional<SE3d> prior_motion = RotationPrior(*pyramid);
    prior_chain_.Add(index,
                     prior_motion ? std::optional<SO3d>(prior_motion->rotation()) : std::nullopt);
    previous_pyramid_ = pyramid;
    if (prior_motion) {
      EGO_LOG(kDebug) << "frame " << index << ": rotation prior ["
                      << (prior_motion->rotation().Log() * (180.0 / M_PI)).transpose() << "] deg";
    }
    bool tracked = false;
    const TrackingResult result = TrackFrame(*pyramid, prior_motion, index, &tracked);
    if (!tracked) return OnLost(working, prior_motion, result, record, &estimate);

    lost_run_ = 0;
    ++motion_.tracked_run;
    typical_residual_ = typical_residual_ > 0.0
                            ? 0.9 * typical_residual_ + 0.1 * result.residual_rms
                            : result.residual_rms;
    const SE3d frame_from_keyframe = result.frame_from_keyframe;
    motion_.last_motion = frame_from_keyframe * motion_.last_frame_from_keyframe.inverse();
    motion_.last_frame_from_keyframe = frame_from_keyframe;
    brightness_ = {result.brightness_a, result.brightness_b};
    estimate.world_from_cam =
        ComposePose(active_.world_from_keyframe, frame_from_keyframe.inverse());
    estimate.keyframe_id = active_.keyframe->id;  // Relocalisation may have changed it.
    estimate.keyframe_from_cam = frame_from_keyframe.inverse();
    estimate.status = FrameStatus::kTracked;
    estimate.residual_rms = result.residual_rms;
    estimate.good_fraction = result.good_fraction;

    CompleteMapping();
    worker_.Schedule(active_.keyframe.get(), pyramid, frame_from_keyframe);
    ++frames_since_keyframe_;
    if (NeedsNewKeyframe(options_.keyframes, frames_since_keyframe_,
                         frame_from_keyframe.translation().norm(), result.point_usage)) {
      // The new keyframe's edges are fitted beside the depth update the
      // switch waits for.
      std::future<TimedEdges> edges = StartFitEdges(working, next_keyframe_id_);
      CompleteMapping();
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

  // The frame is lost: dead reckoning (the next frame is predicted from this
  // one, with the measured rotation when there is one), or a restart after
  // max_lost_frames.
  FrameEstimate OnLost(const cv::Mat& working, const std::optional<SE3d>& prior_motion,
                       const TrackingResult& result, bool record, FrameEstimate* estimate) {
    ++lost_run_;
    motion_.tracked_run = 0;
    const SE3d predicted =
        prior_motion.value_or(motion_.last_motion) * motion_.last_frame_from_keyframe;
    if (prior_motion) {
      motion_.last_motion = *prior_motion;
      motion_.last_frame_from_keyframe = predicted;
    }
    estimate->world_from_cam = ComposePose(active_.world_from_keyframe, predicted.inverse());
    estimate->keyframe_id = active_.keyframe->id;
    estimate->keyframe_from_cam = predicted.inverse();
    estimate->status = FrameStatus::kLost;
    estimate->residual_rms = result.residual_rms;
    estimate->good_fraction = result.good_fraction;
    EGO_LOG(kDebug) << "frame " << estimate->index << " lost: " << result.message;
    if (lost_run_ > options_.tracking.max_lost_frames) {
      // The frame becomes the reference of the new segment, whose start records it.
      Restart(working, *estimate);
      return *estimate;
    }
    if (record) estimates_.push_back(*estimate);
    return *estimate;
  }

  // --- Relocalisation -------------------------------------------------------

  // After lost frames the prediction may be far off and the tracker can
  // settle on a wrong pose that still passes its own tests; taking up
  // tracking again needs a residual near the usual one.
  bool PlausibleAfterLoss(const TrackingResult& result) const {
    if (lost_run_ == 0 || typical_residual_ <= 0.0) return true;
    return result.residual_rms <= options_.tracking.reacquire_residual_factor * typical_residual_;
  }

  // Tracking against the active keyframe failed: tries the recent keyframes
  // (Relocalizer). On success that keyframe becomes the active one again and
  // `result` is relative to it.
  bool Relocalise(const ImagePyramid& pyramid, const SE3d& predicted_frame_from_keyframe,
                  TrackingResult* result) {
    if (relocalizer_.empty()) return false;
    const SteadyClock::time_point start = SteadyClock::now();
    const SE3d world_from_cam =
        ComposePose(active_.world_from_keyframe, predicted_frame_from_keyframe.inverse());
    std::optional<Relocalisation> found = relocalizer_.Relocalise(
        &tracker_, pyramid, world_from_cam, lost_run_, brightness_,
        [this](const TrackingResult& attempt) { return PlausibleAfterLoss(attempt); });
    if (found) {
      *result = found->result;
      // The old keyframe is active again; the current one goes to the archive.
      const double unit_change =
          active_.world_from_keyframe.scale() / found->keyframe.world_from_keyframe.scale();
      motion_.last_motion =
          SE3d(motion_.last_motion.rotation(), motion_.last_motion.translation() * unit_change);
      // Velocity: kept from the prediction; none after a jump to a histogram match.
      motion_.last_frame_from_keyframe = found->from_prediction ? found->keyframe_from_cam.inverse()
                                                                : found->result.frame_from_keyframe;
      relocalizer_.Archive(std::move(active_));
      active_ = std::move(found->keyframe);
      frames_since_keyframe_ = 0;
      ++summary_.relocalisations;
    } else {
      tracker_.SetKeyframe(*active_.keyframe);
    }
    summary_.time_s["relocalise"] += SecondsSince(start);
    return found.has_value();
  }

  // --- Keyframes -------------------------------------------------------------

  // The new keyframe from the tracked frame, with the propagated depth.
  std::unique_ptr<Keyframe> MakeKeyframe(const std::shared_ptr<const ImagePyramid>& pyramid,
                                         const cv::Mat& working, double timestamp_s, int64_t index,
                                         const SE3d& frame_from_keyframe) {
    auto keyframe = std::make_unique<Keyframe>();
    keyframe->id = next_keyframe_id_++;
    keyframe->frame_index = index;
    keyframe->timestamp_s = timestamp_s;
    keyframe->pyramid = pyramid;
    keyframe->histogram = ComputeHistogram(working);
    keyframe->depth = DepthMap(working_camera().width(), working_camera().height());
    mapper_.Propagate(*active_.keyframe, frame_from_keyframe, keyframe.get());
    return keyframe;
  }

  // The absolute corrections of the new keyframe's pose: the rotation check,
  // the floor's scale and tilt, the edges' rotation. Returns whether the
  // floor or the edges corrected it; adds their measurements to `references`.
  bool CorrectNewKeyframe(const cv::Mat& working, int id, int64_t index,
                          std::future<TimedEdges>* edges_future, Sim3d* world_from_new,
                          std::vector<LocalLoopCloser::AbsoluteReference>* references) {
    const std::optional<ManhattanFit> edges = FinishFitEdges(edges_future);
    CheckKeyframeRotation(working, id, index, edges, world_from_new);
    const FloorCorrection floor = CorrectionFromFloor();
    world_from_new->set_scale(world_from_new->scale() * floor.scale);
    bool absolutely_corrected = false;
    const int64_t from = active_.keyframe->frame_index;
    if (floor.tilt) {
      absolutely_corrected = true;
      SpreadCorrection(from, index, *floor.tilt, &estimates_);
      *world_from_new = Sim3d(world_from_new->scale(), *floor.tilt * world_from_new->rotation(),
                              world_from_new->translation());
    }
    if (const std::optional<SO3d> turn =
            CorrectionFromEdges(edges, id, *world_from_new, references)) {
      absolutely_corrected = true;
      SpreadCorrection(from, index, *turn, &estimates_);
      *world_from_new = Sim3d(world_from_new->scale(), *turn * world_from_new->rotation(),
                              world_from_new->translation());
    }
    return absolutely_corrected;
  }

  // Mean inverse depth back to 1 (depths scale by the mean, so the
  // keyframe's unit is 1/mean of the old one in world terms), and the
  // unknown depth filled when too little was propagated.
  void NormaliseDepth(Keyframe* keyframe, Sim3d* world_from_new) {
    const double mean = keyframe->depth.MeanInverseDepth();
    if (mean > 0.0 && keyframe->depth.CountValid() > 500) {
      keyframe->depth.Rescale(static_cast<float>(1.0 / mean));
      world_from_new->set_scale(world_from_new->scale() / mean);
      motion_.last_motion =
          SE3d(motion_.last_motion.rotation(), motion_.last_motion.translation() * mean);
    }
    const int gradient_pixels = mapper_.CountGradientPixels(*keyframe);
    const int propagated = keyframe->depth.CountValid();
    const double coverage = gradient_pixels > 0 ? double(propagated) / gradient_pixels : 0.0;
    int filled = 0;
    if (coverage < options_.keyframes.fill_below_coverage) {
      const double prior = keyframe->depth.MeanInverseDepth();
      filled = mapper_.FillUnknown(keyframe, prior > 0.0 ? static_cast<float>(prior) : 1.0f);
    }
    EGO_LOG(kDebug) << "keyframe " << keyframe->id << " from keyframe " << active_.keyframe->id
                    << ": " << propagated << " of " << gradient_pixels
                    << " gradient pixels propagated" << (filled > 0 ? ", the rest filled" : "");
  }

  void SwitchKeyframe(const std::shared_ptr<const ImagePyramid>& pyramid, const cv::Mat& working,
                      double timestamp_s, int64_t index, const SE3d& frame_from_keyframe,
                      std::future<TimedEdges>* edges_future) {
    const SteadyClock::time_point start = SteadyClock::now();
    std::unique_ptr<Keyframe> keyframe =
        MakeKeyframe(pyramid, working, timestamp_s, index, frame_from_keyframe);
    Sim3d world_from_new = active_.world_from_keyframe * Sim3d(frame_from_keyframe.inverse());
    graph_.AddChild(active_.keyframe->id, active_.keyframe->frame_index, keyframe->id, index,
                    frame_from_keyframe.rotation());
    std::vector<LocalLoopCloser::AbsoluteReference> references;
    const bool absolutely_corrected = CorrectNewKeyframe(working, keyframe->id, index, edges_future,
                                                         &world_from_new, &references);
    NormaliseDepth(keyframe.get(), &world_from_new);
    const int parent_id = active_.keyframe->id;
    KeepForLoops(*active_.keyframe);
    relocalizer_.Archive(std::move(active_));
    active_.keyframe = std::move(keyframe);
    active_.world_from_keyframe = world_from_new;
    graph_.SetPose(active_.keyframe->id, world_from_new);
    motion_.last_frame_from_keyframe = SE3d();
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
      if (options_.loop.reinitialize) Reinitialize(*pyramid, parent_id, frame_from_keyframe);
    }
    tracker_.SetKeyframe(*active_.keyframe);
  }

  // --- Loops -----------------------------------------------------------------

  // Keyframes with their final depth, for loops back to them within the
  // loop window.
  void KeepForLoops(const Keyframe& keyframe) {
    if (!options_.loop.closer.detect_loops || !options_.loop.closer.average_rotations) return;
    loop_keyframes_.push_back({keyframe.id, keyframe.frame_index, keyframe.timestamp_s,
                               CompactImage(*keyframe.pyramid), CompactDepthMap(keyframe.depth)});
    while (!loop_keyframes_.empty() &&
           (loop_keyframes_.front().timestamp_s <
                keyframe.timestamp_s - options_.loop.closer.window_s ||
            static_cast<int>(loop_keyframes_.size()) > options_.loop.kept_keyframes)) {
      loop_keyframes_.pop_front();
    }
  }

  // The rotation of the new keyframe (`pyramid`, the active keyframe) from
  // the old one by direct tracking against the old keyframe's depth,
  // starting from the odometry's relative pose, and back: the old keyframe's
  // image against the new keyframe's depth. A loop whose two directions
  // disagree converged wrongly in one of them; one that agrees is their mean.
  std::optional<LocalLoopCloser::Measurement> MeasureLoop(int old_id, const ImagePyramid& pyramid) {
    const LoopKeyframe* kept = nullptr;
    for (const LoopKeyframe& k : loop_keyframes_) {
      if (k.id == old_id) kept = &k;
    }
    const auto pose = graph_.poses().find(old_id);
    if (kept == nullptr || pose == graph_.poses().end()) return std::nullopt;
    Keyframe old;
    old.id = kept->id;
    old.frame_index = kept->frame_index;
    old.timestamp_s = kept->timestamp_s;
    old.pyramid = MakePyramid(kept->image);
    const SteadyClock::time_point start = SteadyClock::now();
    old.depth = kept->depth.Expand();
    const Sim3d old_from_new = pose->second.inverse() * active_.world_from_keyframe;
    const SE3d guess = SE3d(old_from_new.rotation(), old_from_new.translation()).inverse();
    const TrackingResult result = tracker_.Track(old, pyramid, guess, brightness_);
    summary_.time_s["loop_track"] += SecondsSince(start);
    EGO_LOG(kDebug) << "loop " << old_id << " -> " << active_.keyframe->id << ": "
                    << result.BriefReport();
    const double factor = options_.tracking.reacquire_residual_factor;
    if (!result.ok ||
        (typical_residual_ > 0.0 && result.residual_rms > factor * typical_residual_)) {
      return std::nullopt;
    }
    const LoopClosureOptions& loop = options_.loop.closer;
    SO3d new_from_old = result.frame_from_keyframe.rotation();
    if (loop.max_loop_asymmetry_deg > 0.0 && old.pyramid != nullptr) {
      const SteadyClock::time_point back_start = SteadyClock::now();
      const AffineBrightness back_brightness{1.0 / result.brightness_a,
                                             -result.brightness_b / result.brightness_a};
      const TrackingResult back = tracker_.Track(
          *active_.keyframe, *old.pyramid, result.frame_from_keyframe.inverse(), back_brightness);
      summary_.time_s["loop_track"] += SecondsSince(back_start);
      if (!back.ok) return std::nullopt;
      const SO3d back_new_from_old = back.frame_from_keyframe.rotation().inverse();
      const double asymmetry_deg = RadToDeg(AngularDistance(new_from_old, back_new_from_old));
      EGO_LOG(kDebug) << "loop " << old_id << " -> " << active_.keyframe->id << ": back "
                      << asymmetry_deg << " deg from forth";
      if (asymmetry_deg > loop.max_loop_asymmetry_deg) return std::nullopt;
      new_from_old =
          new_from_old * SO3d::Exp(0.5 * (new_from_old.inverse() * back_new_from_old).Log());
    }
    const double view_angle_deg = RadToDeg(old_from_new.rotation().Log().norm());
    return LocalLoopCloser::Measurement{
        new_from_old,
        std::hypot(loop.direct_loop_sigma_deg, loop.direct_loop_sigma_per_deg * view_angle_deg)};
  }

  // New rotations of keyframes from rotation averaging (KeyframeGraph).
  void ApplyCorrection(const LocalLoopCloser::Correction& correction) {
    for (const int id :
         graph_.ApplyRotations(correction.world_from_keyframe, options_.loop.turn_positions)) {
      const Sim3d& pose = graph_.poses().at(id);
      if (active_.keyframe->id == id) active_.world_from_keyframe = pose;
      relocalizer_.UpdatePose(id, pose);
    }
    ++summary_.rotation_corrections;
  }

  // The paper's re-initialisation: the new keyframe's translation from its
  // parent re-estimated by one Gauss-Newton step of the direct alignment at
  // the finest level, from the averaged rotations and the old translation.
  void Reinitialize(const ImagePyramid& pyramid, int parent_id,
                    const SE3d& tracked_frame_from_parent) {
    if (relocalizer_.empty() || relocalizer_.newest().keyframe->id != parent_id) return;
    const SteadyClock::time_point start = SteadyClock::now();
    const ActiveKeyframe& parent = relocalizer_.newest();
    const SE3d guess(
        active_.world_from_keyframe.rotation().inverse() * parent.world_from_keyframe.rotation(),
        tracked_frame_from_parent.translation());
    const TrackingResult refined = tracker_.RefineTranslation(
        *parent.keyframe, pyramid, guess, brightness_, options_.tracking.tracker.finest_level);
    if (refined.ok) {
      const Sim3d from_parent =
          parent.world_from_keyframe * Sim3d(refined.frame_from_keyframe.inverse());
      Sim3d pose(active_.world_from_keyframe.scale(), from_parent.rotation(),
                 from_parent.translation());
      active_.world_from_keyframe = pose;
      graph_.SetPose(active_.keyframe->id, pose);
      ++summary_.reinitializations;
    }
    summary_.time_s["reinitialize"] += SecondsSince(start);
  }

  // --- Absolute corrections --------------------------------------------------

  // Starts the fit of keyframe `id`'s edges (TimedEdges) to its working
  // image: on another thread with threaded_mapping, else when FinishFitEdges
  // asks for it. The fit reads only the image and the options.
  std::future<TimedEdges> StartFitEdges(const cv::Mat& working, int id) const {
    const std::launch policy =
        options_.threaded_mapping ? std::launch::async : std::launch::deferred;
    return std::async(policy, [this, working, id] {
      TimedEdges edges;
      if (!options_.manhattan.enabled) return edges;
      const SteadyClock::time_point start = SteadyClock::now();
      const std::vector<LineObservation> lines =
          DetectLines(working, working_camera(), options_.manhattan.lines);
      edges.fit = FitManhattanFrame(lines, options_.manhattan.lines,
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
  // frame `fit`: none without one, while the reference forms, or when it
  // agrees with the estimate. Adds the Manhattan frame's measurement of the
  // keyframe's rotation to `references` (for the loop closer's averaging).
  std::optional<SO3d> CorrectionFromEdges(
      const std::optional<ManhattanFit>& fit, int id, const Sim3d& world_from_new,
      std::vector<LocalLoopCloser::AbsoluteReference>* references) {
    if (!fit) return std::nullopt;
    std::optional<SO3d> correction;
    const SO3d turn = manhattan_.Update(world_from_new.rotation(), fit->cam_from_manhattan);
    EGO_LOG(kDebug) << "edges of keyframe " << id << ": " << fit->lines_per_axis[0] << "/"
                    << fit->lines_per_axis[1] << "/" << fit->lines_per_axis[2] << " of "
                    << fit->lines << ", sigma " << fit->sigma_deg << " deg, "
                    << manhattan_.last_angle_deg() << " deg off (" << manhattan_.off_run()
                    << " in a row beyond the gate), correction " << RadToDeg(turn.Log().norm())
                    << " deg";
    if (turn.Log().norm() > 0.0) {
      correction = turn;
      ++summary_.manhattan_updates;
    }
    if (const std::optional<SO3d>& measured = manhattan_.last_measured()) {
      references->push_back({*measured, Eigen::Matrix3d::Identity(),
                             options_.loop.closer.edges_prior_sigma_deg, kEdgeReferences});
    }
    return correction;
  }

  // The corrections of the next keyframe from the floor of the active
  // keyframe, whose depth has seen all its frames (FloorCorrector); the
  // floor's measurement of the active keyframe's tilt goes to the averaging.
  FloorCorrection CorrectionFromFloor() {
    const SteadyClock::time_point start = SteadyClock::now();
    const FloorCorrection correction =
        floor_.Update(*active_.keyframe, active_.world_from_keyframe);
    if (correction.tilt) ++summary_.ground_tilt_updates;
    if (correction.scale_corrected) ++summary_.ground_scale_updates;
    if (correction.measured_world_from_keyframe) {
      loop_closer_.AddAbsoluteReference(
          active_.keyframe->id, {*correction.measured_world_from_keyframe, correction.measured_axes,
                                 options_.loop.closer.floor_prior_sigma_deg, kFloorReferences});
    }
    if (options_.floor.hold_scale || options_.floor.hold_tilt) {
      summary_.time_s["ground_scale"] += SecondsSince(start);
    }
    return correction;
  }

  // The rotation check of a new keyframe (KeyframeRotationCheck): with a
  // replacement, the new keyframe's world rotation becomes the 2D one and the
  // frames since the keyframe checked against turn with it; its position
  // stays.
  void CheckKeyframeRotation(const cv::Mat& working, int id, int64_t frame_index,
                             const std::optional<ManhattanFit>& edges, Sim3d* world_from_new) {
    if (!options_.rotation_check.enabled) return;
    const SteadyClock::time_point start = SteadyClock::now();
    KeyframeRotationCheck::Input input;
    input.id = id;
    input.frame_index = frame_index;
    input.working = working;
    input.world_from_new = *world_from_new;
    input.world_from_keyframe = &graph_.poses();
    input.edges = &edges;
    input.manhattan = &manhattan_;
    const KeyframeRotationCheck::Outcome outcome = rotation_check_.Check(input, prior_chain_);
    if (outcome.vetoed) ++summary_.rotation_checks_vetoed;
    if (outcome.world_from_new) {
      const SO3d& corrected = *outcome.world_from_new;
      SpreadCorrection(outcome.old_frame_index, frame_index,
                       corrected * world_from_new->rotation().inverse(), &estimates_);
      *world_from_new = Sim3d(world_from_new->scale(), corrected, world_from_new->translation());
      ++summary_.rotation_checks_applied;
    }
    prior_chain_.Restart(frame_index);
    summary_.time_s["rotation_check"] += SecondsSince(start);
  }

  // Tracking stayed lost: start a new segment at the current frame, anchored
  // at the last estimate so the trajectory goes on from there. The frame is
  // the new reference; its estimate comes when the start succeeds.
  void Restart(const cv::Mat& working, FrameEstimate& estimate) {
    CompleteMapping();
    ++summary_.breaks;
    ++segment_;
    EGO_LOG(kInfo) << "tracking lost for " << lost_run_ << " frames; restarting at frame "
                   << estimate.index << " (break " << summary_.breaks << ")";
    anchor_ = Sim3d(active_.world_from_keyframe.scale(), estimate.world_from_cam.rotation(),
                    estimate.world_from_cam.translation());
    initialized_ = false;
    lost_run_ = 0;
    previous_pyramid_ = nullptr;
    relocalizer_.Clear();
    loop_keyframes_.clear();  // The new segment has a map (and a scale) of its own.
    rotation_check_.Clear();
    init_.Clear();
    init_.Add(working, estimate.timestamp_s, estimate.index);
    estimate.status = FrameStatus::kInitializing;
    estimate.segment = segment_;
  }

  CameraModel source_;
  Undistorter undistorter_;
  EgomotionOptions options_;
  DirectTracker tracker_;
  DepthMapper mapper_;
  MappingWorker worker_;  // After the tracker and the mapper it uses.
  LocalLoopCloser loop_closer_;
  TwoViewInitializer init_;
  Relocalizer relocalizer_;
  KeyframeRotationCheck rotation_check_;
  RotationPriorChain prior_chain_;  // Since the last checked keyframe.
  FloorCorrector floor_;
  ManhattanTracker manhattan_;
  KeyframeGraph graph_;
  std::deque<LoopKeyframe> loop_keyframes_;  // Oldest first.

  bool initialized_ = false;
  Sim3d anchor_;  // World pose of the next segment's first keyframe.
  ActiveKeyframe active_;
  int next_keyframe_id_ = 0;
  int frames_since_keyframe_ = 0;
  int lost_run_ = 0;
  int segment_ = 0;
  MotionState motion_;
  std::shared_ptr<const ImagePyramid> previous_pyramid_;  // Of the last frame tracked or lost.
  double typical_residual_ = 0.0;  // Running mean of the tracked frames' residuals.
  AffineBrightness brightness_;
  std::vector<FrameEstimate> estimates_;
  EgomotionSummary summary_;
};

StatusOr<std::unique_ptr<EgomotionEstimator>> EgomotionEstimator::Create(
    const CameraModel& source_camera, const EgomotionOptions& options) {
  EGO_RETURN_IF_ERROR(options.Validate());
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
