#include "core/engine/mapping_worker.h"

#include "core/base/check.h"
#include "core/base/timing.h"

namespace ego {

void MappingWorker::Schedule(Keyframe* keyframe, std::shared_ptr<const ImagePyramid> frame,
                             const SE3d& frame_from_keyframe) {
  EGO_CHECK(!pending());
  EGO_CHECK(keyframe != nullptr && frame != nullptr);
  keyframe_ = keyframe;
  frame_ = std::move(frame);
  frame_from_keyframe_ = frame_from_keyframe;
  if (!threaded_) return;
  future_ = std::async(std::launch::async, [this] {
    const SteadyClock::time_point start = SteadyClock::now();
    mapper_->Update(keyframe_, *frame_, frame_from_keyframe_);
    // The tracker's points of the refined depth, built here too: the main
    // thread then only swaps them in.
    tracker_->BuildPoints(*keyframe_, &scratch_, &points_);
    return SecondsSince(start);
  });
}

MappingWorker::Timing MappingWorker::Complete() {
  Timing timing;
  if (!pending()) return timing;
  const SteadyClock::time_point start = SteadyClock::now();
  if (future_.valid()) {
    timing.map = future_.get();
    timing.map_wait = SecondsSince(start);
    tracker_->SwapKeyframePoints(&points_);
  } else {
    mapper_->Update(keyframe_, *frame_, frame_from_keyframe_);
    timing.map = SecondsSince(start);
    const SteadyClock::time_point set_start = SteadyClock::now();
    tracker_->SetKeyframe(*keyframe_);
    timing.track = SecondsSince(set_start);
  }
  keyframe_ = nullptr;
  frame_.reset();
  return timing;
}

}  // namespace ego
