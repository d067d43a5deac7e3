#include "core/engine/relocalizer.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/logging.h"
#include "core/base/math.h"
#include "core/image/histogram.h"

namespace ego {

void Relocalizer::Archive(ActiveKeyframe keyframe) {
  if (options_.recent_keyframes <= 0 || keyframe.keyframe == nullptr) return;
  recent_.push_front(std::move(keyframe));
  while (static_cast<int>(recent_.size()) > options_.recent_keyframes) recent_.pop_back();
}

void Relocalizer::UpdatePose(int id, const Sim3d& world_from_keyframe) {
  for (ActiveKeyframe& old : recent_) {
    if (old.keyframe->id == id) old.world_from_keyframe = world_from_keyframe;
  }
}

std::vector<RelocalisationCandidate> Relocalizer::Candidates(const SE3d& world_from_cam,
                                                             const ImagePyramid& pyramid,
                                                             int lost_run) const {
  const Eigen::Vector3d view = world_from_cam.rotation() * Eigen::Vector3d::UnitZ();
  std::vector<RelocalisationCandidate> candidates;
  const bool trust_prediction = lost_run < 2;
  const IntensityHistogram histogram =
      trust_prediction ? IntensityHistogram() : ComputeHistogram(pyramid.level(1).intensity);
  for (size_t k = 0; k < recent_.size(); ++k) {
    if (trust_prediction) {
      const Eigen::Vector3d keyframe_view =
          recent_[k].world_from_keyframe.rotation() * Eigen::Vector3d::UnitZ();
      const double angle_deg = RadToDeg(std::acos(std::clamp(view.dot(keyframe_view), -1.0, 1.0)));
      if (angle_deg <= options_.max_angle_deg) candidates.push_back({angle_deg, k, true});
    } else {
      candidates.push_back(
          {SymmetricKlDivergence(histogram, recent_[k].keyframe->histogram), k, false});
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const RelocalisationCandidate& a, const RelocalisationCandidate& b) {
              return a.rank < b.rank;
            });
  const int tries = options_.max_tries;
  if (static_cast<int>(candidates.size()) > tries) {
    const int first = (lost_run * tries) % static_cast<int>(candidates.size());
    std::rotate(candidates.begin(), candidates.begin() + first, candidates.end());
    candidates.resize(static_cast<size_t>(tries));
  }
  return candidates;
}

SE3d Relocalizer::KeyframeFromCam(const RelocalisationCandidate& c,
                                  const SE3d& world_from_cam) const {
  const Sim3d keyframe_from_world = recent_[c.k].world_from_keyframe.inverse();
  const Eigen::Vector3d position = keyframe_from_world * world_from_cam.translation();
  return c.from_prediction
             ? SE3d(keyframe_from_world.rotation() * world_from_cam.rotation(), position)
             : SE3d(SO3d(), position);
}

void Relocalizer::LogAttempt(const RelocalisationCandidate& c,
                             const TrackingResult& attempt) const {
  EGO_LOG(kDebug) << "relocalising against keyframe " << recent_[c.k].keyframe->id << " ("
                  << (c.from_prediction ? "view " : "histogram ") << c.rank << "): "
                  << (attempt.ok ? "tracked, residual " + std::to_string(attempt.residual_rms)
                                 : attempt.message);
}

}  // namespace ego
