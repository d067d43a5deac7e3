#pragma once

// The pictures of `egotask report`: the trajectory seen from above and from
// the side, coloured by activity, and a timeline of the activities and
// fixations. Drawn with OpenCV into BGR images.

#include <opencv2/core.hpp>

#include <string>
#include <utility>
#include <vector>

#include "core/types/trajectory.h"

namespace ego {

// The activity a pose is coloured by in the trajectory views.
enum class PoseActivity { kUnknown = -1, kStationary = 0, kTransit = 1, kStairs = 2 };

const char* PoseActivityName(PoseActivity activity);   // "stationary", "transit", "stairs"
cv::Scalar PoseActivityColour(PoseActivity activity);  // BGR

enum class TrajectoryView {
  kTop,   // From above: the camera centres on the horizontal plane of the first camera (x, z).
  kSide,  // From the side: height (-y of the first camera) over the main horizontal direction.
};

// The camera centres of `trajectory` (world_from_cam of the first frame's
// camera, OpenCV axes: y down), each stretch coloured by `activity` (one a
// pose; lost poses grey), axes equal, with a legend. `width` x `height` px.
cv::Mat PlotTrajectoryView(const Trajectory& trajectory, const std::vector<PoseActivity>& activity,
                           TrajectoryView view, const std::string& title, int width = 640,
                           int height = 480);

// One row of the timeline: a class a timestamp (-1 unknown), drawn in the
// colour of its class.
struct TimelineRow {
  std::string name;
  std::vector<int> classes;
  std::vector<std::string> class_names;
  std::vector<cv::Scalar> colours;  // BGR, one a class.
};

// The rows over time, one strip each, and a strip of the `fixations`
// (start_s, end_s) under them, with a time axis in seconds.
cv::Mat PlotTimeline(const std::vector<double>& timestamps_s, const std::vector<TimelineRow>& rows,
                     const std::vector<std::pair<double, double>>& fixations,
                     const std::string& title, int width = 900);

}  // namespace ego
