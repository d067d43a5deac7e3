#include "core/engine/loop_measurer.h"

#include <cmath>

#include "core/base/logging.h"
#include "core/base/math.h"
#include "core/base/timing.h"

namespace ego {
namespace {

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

}  // namespace

void LoopKeyframes::Keep(const Keyframe& keyframe) {
  if (!options_.closer.detect_loops || !options_.closer.average_rotations) return;
  kept_.push_back({keyframe.id, keyframe.frame_index, keyframe.timestamp_s,
                   CompactImage(*keyframe.pyramid), CompactDepthMap(keyframe.depth)});
  while (!kept_.empty() &&
         (kept_.front().timestamp_s < keyframe.timestamp_s - options_.closer.window_s ||
          static_cast<int>(kept_.size()) > options_.kept_keyframes)) {
    kept_.pop_front();
  }
}

const LoopKeyframe* LoopKeyframes::Find(int id) const {
  const LoopKeyframe* found = nullptr;
  for (const LoopKeyframe& k : kept_) {
    if (k.id == id) found = &k;
  }
  return found;
}

std::optional<LocalLoopCloser::Measurement> MeasureDirectLoop(const DirectLoop& loop,
                                                              const LoopClosureOptions& options,
                                                              double* track_seconds) {
  const SteadyClock::time_point start = SteadyClock::now();
  const SE3d guess = SE3d(loop.old_from_new.rotation(), loop.old_from_new.translation()).inverse();
  const TrackingResult result =
      loop.tracker->Track(*loop.old, *loop.current_frame, guess, loop.brightness);
  *track_seconds += SecondsSince(start);
  EGO_LOG(kDebug) << "loop " << loop.old->id << " -> " << loop.current->id << ": "
                  << result.BriefReport();
  if (!result.ok || (loop.typical_residual > 0.0 &&
                     result.residual_rms > loop.residual_factor * loop.typical_residual)) {
    return std::nullopt;
  }
  SO3d new_from_old = result.frame_from_keyframe.rotation();
  if (options.max_loop_asymmetry_deg > 0.0 && loop.old->pyramid != nullptr) {
    const SteadyClock::time_point back_start = SteadyClock::now();
    const AffineBrightness back_brightness{1.0 / result.brightness_a,
                                           -result.brightness_b / result.brightness_a};
    const TrackingResult back = loop.tracker->Track(
        *loop.current, *loop.old->pyramid, result.frame_from_keyframe.inverse(), back_brightness);
    *track_seconds += SecondsSince(back_start);
    if (!back.ok) return std::nullopt;
    const SO3d back_new_from_old = back.frame_from_keyframe.rotation().inverse();
    const double asymmetry_deg = RadToDeg(AngularDistance(new_from_old, back_new_from_old));
    EGO_LOG(kDebug) << "loop " << loop.old->id << " -> " << loop.current->id << ": back "
                    << asymmetry_deg << " deg from forth";
    if (asymmetry_deg > options.max_loop_asymmetry_deg) return std::nullopt;
    new_from_old =
        new_from_old * SO3d::Exp(0.5 * (new_from_old.inverse() * back_new_from_old).Log());
  }
  const double view_angle_deg = RadToDeg(loop.old_from_new.rotation().Log().norm());
  return LocalLoopCloser::Measurement{
      new_from_old, std::hypot(options.direct_loop_sigma_deg,
                               options.direct_loop_sigma_per_deg * view_angle_deg)};
}

}  // namespace ego
