#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "core/base/status.h"
#include "core/camera/camera_model.h"
#include "core/camera/pinhole_camera.h"

namespace ego {

struct UndistortOptions {
  // Width of the working (undistorted) image in pixels, at most: a narrower
  // source is worked on at its own width (resampling it larger adds no
  // detail and costs time: 4.6 times the engine's time for 160x120 video).
  // The height follows from the source's aspect ratio.
  int working_width = 640;
  // Upper bound on the working camera's horizontal field of view, degrees.
  // A pinhole image of a wide fisheye stretches its rim without bound
  // (r = f tan(theta)), so beyond ~100 degrees most pixels would be spent on
  // the blurry, magnified edge; the centre keeps its resolution instead.
  double max_horizontal_fov_deg = 100.0;

  Status Validate() const;
};

// Resamples images of a source camera into a pinhole "working" camera with
// the same optical centre and orientation, through maps computed once.
//
// The working camera has square pixels and its principal point at the image
// centre. Its focal length is the smallest that keeps the working image
// inside the source's field of view, horizontally and vertically, and within
// max_horizontal_fov_deg: so a pinhole source of the same width is copied at
// its own resolution and a fisheye is cropped to its sharp centre.
class Undistorter {
 public:
  static StatusOr<Undistorter> Create(const CameraModel& source, const UndistortOptions& options);

  const CameraModel& source_camera() const { return source_; }
  const PinholeCamera& working_camera() const { return working_; }

  // dst = src resampled into the working camera (bilinear, fixed-point maps
  // as cv::remap uses them); working pixels whose ray the source does not see
  // are 0. src must have the source camera's size; any depth/channels.
  void Apply(const cv::Mat& src, cv::Mat* dst) const;

  // The source pixel that the working pixel (u, v) is read from, as stored
  // in the float maps before conversion (for tests and for mapping
  // coordinates without resampling an image). (-1, -1) where there is none.
  cv::Point2f SourcePixel(int u, int v) const;

 private:
  Undistorter(const CameraModel& source, const PinholeCamera& working)
      : source_(source), working_(working) {}

  CameraModel source_;
  PinholeCamera working_;
  cv::Mat map_x_, map_y_;   // CV_32FC1, exact source coordinates
  cv::Mat map_xy_, map_a_;  // CV_16SC2 + CV_16UC1, what cv::remap reads fast
};

}  // namespace ego
