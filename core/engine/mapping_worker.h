#pragma once

#include <future>
#include <memory>

#include "core/geometry/se3.h"
#include "core/image/image_pyramid.h"
#include "core/vo/depth_mapper.h"
#include "core/vo/keyframe.h"
#include "core/vo/tracker.h"

namespace ego {

// Refines a keyframe's depth with a tracked frame while the next frame is
// tracked: in a worker thread when `threaded`, else when Complete runs it.
// Between Schedule and Complete the keyframe's depth belongs to the worker:
// Schedule takes the keyframe, Complete gives it back refined and installs
// its points in the tracker; nothing else of the keyframe may be written
// meanwhile (EGO_CHECKed at Schedule: one update in flight at most).
class MappingWorker {
 public:
  // The mapper and tracker must outlive the worker.
  MappingWorker(const DepthMapper* mapper, DirectTracker* tracker, bool threaded)
      : mapper_(mapper), tracker_(tracker), threaded_(threaded) {}
  ~MappingWorker() { Complete(); }
  MappingWorker(const MappingWorker&) = delete;
  MappingWorker& operator=(const MappingWorker&) = delete;

  // Starts refining `keyframe` with `frame` at `frame_from_keyframe`. No
  // update may be in flight (Complete first).
  void Schedule(Keyframe* keyframe, std::shared_ptr<const ImagePyramid> frame,
                const SE3d& frame_from_keyframe);

  // Seconds spent by the last Complete.
  struct Timing {
    double map = 0.0;       // Refining the depth (in the worker or here).
    double map_wait = 0.0;  // Waiting for the worker.
    double track = 0.0;     // Building the tracker's points here.
  };
  // Waits for the update in flight (or runs it) and gives the tracker the
  // refined keyframe. Nothing to do without one.
  Timing Complete();

  bool pending() const { return keyframe_ != nullptr; }

 private:
  const DepthMapper* mapper_;
  DirectTracker* tracker_;
  bool threaded_;
  Keyframe* keyframe_ = nullptr;  // The one in flight.
  std::shared_ptr<const ImagePyramid> frame_;
  SE3d frame_from_keyframe_;
  std::future<double> future_;
  // The worker's tracker points of the refined depth and their working memory.
  DirectTracker::KeyframePoints points_;
  DirectTracker::PointScratch scratch_;
};

}  // namespace ego
