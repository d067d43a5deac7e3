#include "core/engine/manhattan_edges.h"

#include <vector>

#include "core/base/logging.h"
#include "core/base/math.h"
#include "core/base/timing.h"

namespace ego {

std::future<TimedEdges> EdgeRotation::StartFit(const cv::Mat& working, int id) const {
  const std::launch policy = threaded_ ? std::launch::async : std::launch::deferred;
  return std::async(policy, [this, working, id] {
    TimedEdges edges;
    if (!options_.enabled) return edges;
    const SteadyClock::time_point start = SteadyClock::now();
    const std::vector<LineObservation> lines = DetectLines(working, camera_, options_.lines);
    edges.fit = FitManhattanFrame(lines, options_.lines, seed_ + static_cast<uint64_t>(id));
    edges.seconds = SecondsSince(start);
    return edges;
  });
}

SO3d EdgeRotation::Correct(const ManhattanFit& fit, int id, const SO3d& world_from_cam) {
  const SO3d turn = tracker_.Update(world_from_cam, fit.cam_from_manhattan);
  EGO_LOG(kDebug) << "edges of keyframe " << id << ": " << fit.lines_per_axis[0] << "/"
                  << fit.lines_per_axis[1] << "/" << fit.lines_per_axis[2] << " of " << fit.lines
                  << ", sigma " << fit.sigma_deg << " deg, " << tracker_.last_angle_deg()
                  << " deg off (" << tracker_.off_run() << " in a row beyond the gate), correction "
                  << RadToDeg(turn.Log().norm()) << " deg";
  return turn;
}

}  // namespace ego
