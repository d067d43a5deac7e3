#include "core/egomotion_estimator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <future>
#include <map>
#include <optional>

#include "core/base/logging.h"
#include "core/base/math.h"
#include "core/base/timing.h"
#include "core/engine/keyframe_corrector.h"
#include "core/engine/keyframe_graph.h"
#include "core/engine/loop_measurer.h"
#include "core/engine/mapping_worker.h"
#include "core/geometry/sim3.h"
#include "core/image/histogram.h"
#include "core/image/image_pyramid.h"
#include "core/vo/keyframe.h"

namespace ego {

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
        corrector_(options.rotation_check, options.floor, options.manhattan, options.loop.closer,
                   undistorter_.working_camera(), options.seed, options.threaded_mapping),
        loop_keyframes_(options.loop) {}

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
    const KeyframeCorrectionCounts& corrections = corrector_.counts();
    summary.rotation_checks_applied = corrections.rotation_checks_applied;
    summary.rotation_checks_vetoed = corrections.rotation_checks_vetoed;
    summary.ground_scale_updates = corrections.floor_scale;
    summary.ground_tilt_updates = corrections.floor_tilt;
    summary.manhattan_frames = corrections.manhattan_frames;
    summary.manhattan_updates = corrections.manhattan_rotation;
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
    std::unique_ptr<Keyframe> keyframe = NewKeyframe(
        MakePyramid(reference.working), reference.working, reference.timestamp_s, reference.index);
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

  // Tracks the frame against the active keyframe (or, failing that, a
  // recent one); false in `*tracked` when it is lost.
  TrackingResult TrackFrame(const ImagePyramid& pyramid, const std::optional<SE3d>& prior_motion,
                            int64_t index, bool* tracked) {
    const SteadyClock::time_point track_start = SteadyClock::now();
    GuessContext context{&tracker_, active_.keyframe.get(), &pyramid, &motion_, brightness_,
                         lost_run_, typical_residual_,      index};
    TrackingResult result = TrackFromGuesses(context, prior_motion, options_.tracking, tracked);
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
    corrector_.AddPrior(
        index, prior_motion ? std::optional<SO3d>(prior_motion->rotation()) : std::nullopt);
    previous_pyramid_ = pyramid;
    if (prior_motion) {
      EGO_LOG(kDebug) << "frame " << index << ": rotation prior ["
                      << (prior_motion->rotation().Log() * RadToDeg(1.0)).transpose() << "] deg";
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
      std::future<TimedEdges> edges = corrector_.StartFitEdges(working, next_keyframe_id_);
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
    return ego::PlausibleAfterLoss(result, lost_run_, typical_residual_,
                                   options_.tracking.reacquire_residual_factor);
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

  // A new keyframe made from frame `index`, its depth map empty.
  std::unique_ptr<Keyframe> NewKeyframe(std::shared_ptr<const ImagePyramid> pyramid,
                                        const cv::Mat& working, double timestamp_s, int64_t index) {
    auto keyframe = std::make_unique<Keyframe>();
    keyframe->id = next_keyframe_id_++;
    keyframe->frame_index = index;
    keyframe->timestamp_s = timestamp_s;
    keyframe->pyramid = std::move(pyramid);
    keyframe->histogram = ComputeHistogram(working);
    keyframe->depth = DepthMap(working_camera().width(), working_camera().height());
    return keyframe;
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
    std::unique_ptr<Keyframe> keyframe = NewKeyframe(pyramid, working, timestamp_s, index);
    mapper_.Propagate(*active_.keyframe, frame_from_keyframe, keyframe.get());
    Sim3d world_from_new = active_.world_from_keyframe * Sim3d(frame_from_keyframe.inverse());
    graph_.AddChild(active_.keyframe->id, active_.keyframe->frame_index, keyframe->id, index,
                    frame_from_keyframe.rotation());
    KeyframeCorrector::Input input{keyframe->id, index,    working,
                                   edges_future, &active_, &graph_.poses()};
    const KeyframeCorrector::Output corrected =
        corrector_.Correct(input, &world_from_new, &estimates_, &summary_.time_s);
    if (corrected.parent_floor) {
      loop_closer_.AddAbsoluteReference(active_.keyframe->id, *corrected.parent_floor);
    }
    NormaliseDepth(keyframe.get(), &world_from_new);
    const int parent_id = active_.keyframe->id;
    loop_keyframes_.Keep(*active_.keyframe);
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
        world_from_new.rotation(), parent_id, measure_loop, corrected.absolutely_corrected,
        corrected.references);
    if (correction) {
      ApplyCorrection(*correction);
      if (options_.loop.reinitialize) Reinitialize(*pyramid, parent_id, frame_from_keyframe);
    }
    tracker_.SetKeyframe(*active_.keyframe);
  }

  // --- Loops -----------------------------------------------------------------

  // The loop from keyframe `old_id` to the new, active keyframe
  // (`pyramid`): MeasureDirectLoop against the old keyframe kept with its
  // depth.
  std::optional<LocalLoopCloser::Measurement> MeasureLoop(int old_id, const ImagePyramid& pyramid) {
    const LoopKeyframe* kept = loop_keyframes_.Find(old_id);
    const auto pose = graph_.poses().find(old_id);
    if (kept == nullptr || pose == graph_.poses().end()) return std::nullopt;
    Keyframe old;
    old.id = kept->id;
    old.frame_index = kept->frame_index;
    old.timestamp_s = kept->timestamp_s;
    old.pyramid = MakePyramid(kept->image);
    const SteadyClock::time_point start = SteadyClock::now();
    old.depth = kept->depth.Expand();
    double track_seconds = SecondsSince(start);
    const DirectLoop loop{&tracker_,
                          &old,
                          active_.keyframe.get(),
                          &pyramid,
                          pose->second.inverse() * active_.world_from_keyframe,
                          brightness_,
                          typical_residual_,
                          options_.tracking.reacquire_residual_factor};
    std::optional<LocalLoopCloser::Measurement> measurement =
        MeasureDirectLoop(loop, options_.loop.closer, &track_seconds);
    summary_.time_s["loop_track"] += track_seconds;
    return measurement;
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
    loop_keyframes_.Clear();  // The new segment has a map (and a scale) of its own.
    corrector_.Clear();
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
  KeyframeCorrector corrector_;
  KeyframeGraph graph_;
  LoopKeyframes loop_keyframes_;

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
