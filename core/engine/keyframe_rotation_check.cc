#include "core/engine/keyframe_rotation_check.h"

#include <vector>

#include "core/base/logging.h"
#include "core/base/math.h"

namespace ego {

std::optional<std::string> NotContradictedVeto(const RotationCheck& check) {
  if (check.checked_inliers >= 0 && !check.replace) return "the matches do not contradict it";
  return std::nullopt;
}

std::optional<std::string> PriorVeto(const SO3d& prior_chain, const SO3d& tracked,
                                     const SO3d& two_d, double veto_deg) {
  if (!(veto_deg > 0.0)) return std::nullopt;
  const double to_tracked = RadToDeg((prior_chain * tracked.inverse()).Log().norm());
  const double to_2d = RadToDeg((prior_chain * two_d.inverse()).Log().norm());
  if (to_tracked <= veto_deg && to_2d > to_tracked) {
    return "the rotation priors agree with the tracked one";
  }
  return std::nullopt;
}

std::optional<std::string> EdgesVeto(std::optional<double> to_tracked_deg,
                                     std::optional<double> to_2d_deg, double veto_deg) {
  if (!(veto_deg > 0.0) || !to_tracked_deg || !to_2d_deg) return std::nullopt;
  if (*to_tracked_deg <= veto_deg && *to_2d_deg > *to_tracked_deg) {
    return "the edges agree with the tracked one";
  }
  return std::nullopt;
}

std::optional<std::string> TriangleVeto(const SO3d& new_from_parent,
                                        const SO3d& parent_from_grandparent,
                                        const SO3d& new_from_grandparent,
                                        double tracked_disagreement_deg,
                                        const KeyframeRotationCheckOptions& options,
                                        double* closure_deg) {
  if (!(options.triangle_deg > 0.0)) return std::nullopt;
  const SO3d closed = new_from_parent * parent_from_grandparent;
  const double error_deg = RadToDeg((new_from_grandparent * closed.inverse()).Log().norm());
  if (closure_deg != nullptr) *closure_deg = error_deg;
  // The tracked rotation from the grandparent must close better: on a bent
  // world it is the tracked chain that does not close.
  if (error_deg > options.triangle_deg &&
      (tracked_disagreement_deg < error_deg || error_deg > options.triangle_max_deg)) {
    return "the 2D triangle does not close";
  }
  return std::nullopt;
}

void RotationPriorChain::Add(int64_t index, const std::optional<SO3d>& prior) {
  if (prior && index == last_ + 1) {
    chain_ = *prior * chain_;
    last_ = index;
  } else {
    last_ = -2;
  }
}

void RotationPriorChain::Restart(int64_t index) {
  chain_ = SO3d();
  start_ = last_ = index;
}

KeyframeRotationCheck::KeyframeRotationCheck(const KeyframeRotationCheckOptions& options,
                                             const PinholeCamera& camera)
    : options_(options), camera_(camera) {}

std::optional<std::string> KeyframeRotationCheck::Triangle(const Input& input,
                                                           const PairwiseFeatures& features,
                                                           const RotationCheck& check) const {
  const size_t kept = checked_.size();
  if (!(options_.triangle_deg > 0.0) || kept < 2 || !checked_[kept - 1].two_d_from_previous) {
    return std::nullopt;
  }
  const CheckedKeyframe& grandparent = checked_[kept - 2];
  const auto grandparent_pose = input.world_from_keyframe->find(grandparent.id);
  if (grandparent_pose == input.world_from_keyframe->end()) return std::nullopt;
  const SO3d tracked_from_grandparent =
      input.world_from_new.rotation().inverse() * grandparent_pose->second.rotation();
  const RotationCheck long_check = CheckRotation(*grandparent.features, features, camera_,
                                                 tracked_from_grandparent, options_.two_d);
  if (!long_check.measured || long_check.rotation.inliers < options_.triangle_min_inliers) {
    return std::nullopt;
  }
  double closure_deg = 0.0;
  std::optional<std::string> veto = TriangleVeto(
      check.rotation.b_from_a, *checked_[kept - 1].two_d_from_previous,
      long_check.rotation.b_from_a, long_check.disagreement_deg, options_, &closure_deg);
  EGO_LOG(kDebug) << "keyframe " << grandparent.id << " -> " << input.id
                  << ": the 2D triangle closes to " << closure_deg << " deg, the tracked "
                  << "rotation to " << long_check.disagreement_deg << " deg";
  return veto;
}

KeyframeRotationCheck::Outcome KeyframeRotationCheck::Check(const Input& input,
                                                            const RotationPriorChain& priors) {
  Outcome outcome;
  auto features = std::make_shared<const PairwiseFeatures>(
      ExtractPairwiseFeatures(input.working, options_.two_d.pairwise));
  // The keyframe span back (else the oldest kept), then the parent. The
  // deque keeps one more, the parent's parent, for the triangle.
  const size_t kept = checked_.size();
  const size_t span = static_cast<size_t>(options_.span);
  std::vector<const CheckedKeyframe*> candidates;
  if (kept > 0) candidates.push_back(&checked_[kept >= span ? kept - span : 0]);
  if (kept > 1 && candidates.front() != &checked_.back()) candidates.push_back(&checked_.back());
  std::optional<SO3d> two_d_from_parent;
  const SO3d world_from_new = input.world_from_new.rotation();
  for (const CheckedKeyframe* old : candidates) {
    const auto pose = input.world_from_keyframe->find(old->id);
    if (pose == input.world_from_keyframe->end()) continue;
    const SO3d world_from_old = pose->second.rotation();
    const SO3d tracked = world_from_new.inverse() * world_from_old;
    const Eigen::Vector3d tracked_translation =
        (input.world_from_new.inverse() * pose->second).translation();
    RotationCheck check = CheckRotation(*old->features, *features, camera_, tracked, options_.two_d,
                                        &tracked_translation);
    if (!check.measured) continue;
    std::optional<std::string> veto = NotContradictedVeto(check);
    if (check.replace && priors.Covers(old->frame_index, input.frame_index)) {
      veto = PriorVeto(priors.to_from_start(), tracked, check.rotation.b_from_a,
                       options_.prior_veto_deg);
    }
    std::string edges_angles;
    if (!veto && check.replace && *input.edges && options_.edges_veto_deg > 0.0) {
      const SO3d& cam_from_manhattan = (*input.edges)->cam_from_manhattan;
      const std::optional<double> to_tracked =
          input.manhattan->AngleOffDeg(world_from_new, cam_from_manhattan);
      const std::optional<double> to_2d = input.manhattan->AngleOffDeg(
          world_from_old * check.rotation.b_from_a.inverse(), cam_from_manhattan);
      if (to_tracked && to_2d) {
        edges_angles = " (the edges " + std::to_string(*to_tracked) +
                       " deg from the tracked one, " + std::to_string(*to_2d) + " from the 2D one)";
      }
      veto = EdgesVeto(to_tracked, to_2d, options_.edges_veto_deg);
    }
    if (old == &checked_.back()) two_d_from_parent = check.rotation.b_from_a;
    if (!veto && check.replace && old == &checked_.back()) veto = Triangle(input, *features, check);
    if (veto && check.replace) check.replace = false;
    outcome.vetoed = veto.has_value();
    EGO_LOG(kDebug) << "keyframe " << old->id << " -> " << input.id << ": 2D rotation "
                    << PairwiseModelName(check.rotation.model) << " " << check.rotation.inliers
                    << "/" << check.rotation.matches << " inliers, sigma "
                    << check.rotation.sigma_deg << " deg, " << check.disagreement_deg
                    << " deg from the tracked one; 2D ["
                    << (check.rotation.b_from_a.Log() * RadToDeg(1.0)).transpose() << "] tracked ["
                    << (tracked.Log() * RadToDeg(1.0)).transpose() << "]" << edges_angles
                    << (check.replace ? ", replaced" : "")
                    << (veto ? ", kept: " + *veto : std::string());
    if (check.replace) {
      outcome.world_from_new = world_from_old * check.rotation.b_from_a.inverse();
      outcome.old_frame_index = old->frame_index;
    }
    break;
  }
  checked_.push_back({input.id, input.frame_index, std::move(features), two_d_from_parent});
  while (static_cast<int>(checked_.size()) > options_.span + 1) checked_.pop_front();
  return outcome;
}

}  // namespace ego
