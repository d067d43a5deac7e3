#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/base/status.h"
#include "core/geometry/se3.h"
#include "datasets/synth/camera_model.h"
#include "datasets/synth/scene.h"

namespace ego::synth {

struct RenderOptions {
  int num_threads = 2;    // threads rendering rows, the caller's included (1 = caller only)
  int supersampling = 1;  // rays per pixel side (1: one ray through the pixel centre)
  double max_distance_m = 2000.0;  // rays travelling farther see the sky

  bool motion_blur = false;
  int blur_samples = 5;           // sub-frame renders averaged over the shutter
  double shutter_s = 1.0 / 60.0;  // exposure time, centred on the frame time (seconds)

  bool sensor_noise = false;
  double read_noise = 1.5;   // standard deviation, grey levels
  double shot_noise = 0.15;  // variance per grey level of signal (grey levels)

  bool exposure_drift = false;
  double drift_amplitude = 0.1;  // relative gain excursion (0.1 = +-10 %)
  double drift_period_s = 40.0;  // main period of the drift (seconds)

  double vignetting = 0.15;  // relative fall-off at the image corners (0 = none)
  double exposure = 1.0;     // grey level = 255 * exposure * gain * radiance
  uint64_t seed = 1;         // noise and drift phases

  // InvalidArgument naming the first option out of range.
  Status Validate() const;
};

// One rendered frame. `depth` is z in the camera frame (metres) of the
// surface seen through each pixel centre at the frame's own pose (never
// blurred); 0 where the ray sees the sky.
struct RenderedFrame {
  cv::Mat1b image;
  cv::Mat1f depth;
};

// world_from_cam at a time (seconds): how motion blur asks for sub-frame poses.
using PoseAtTime = std::function<SE3d(double time_s)>;

namespace internal {
class RowPool;
}

// Ray-casts a Scene for a camera. Owns its worker threads; the output does
// not depend on their number (pixels are independent and all randomness is a
// hash of seed, frame index and pixel).
class Renderer {
 public:
  Renderer(const Scene& scene, const SynthCamera& camera, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Linear radiance in [0, 1] (no imaging effects) and depth (may be null)
  // for one pose.
  void RenderRadiance(const SE3d& world_from_cam, cv::Mat1f* radiance, cv::Mat1f* depth);

  // A camera frame at `time_s`: blur over the shutter (sub-frame poses from
  // `world_from_cam_at`), vignetting, exposure drift, sensor noise (seeded by
  // `frame_index`), quantised to 8 bits.
  RenderedFrame RenderFrame(const PoseAtTime& world_from_cam_at, double time_s,
                            int64_t frame_index);

  // The same for a fixed pose (no blur).
  RenderedFrame RenderFrame(const SE3d& world_from_cam, double time_s, int64_t frame_index);

  // Gain of the exposure drift at a time (1 when the drift is off).
  double ExposureGain(double time_s) const;

  const SynthCamera& camera() const { return camera_; }
  const RenderOptions& options() const { return options_; }

 private:
  void RenderPass(const SE3d& world_from_cam, float weight, cv::Mat1f* radiance_sum,
                  cv::Mat1f* depth);
  void Finish(const cv::Mat1f& radiance, double time_s, int64_t frame_index, cv::Mat1b* image);

  const Scene& scene_;
  SynthCamera camera_;
  RenderOptions options_;
  std::unique_ptr<internal::RowPool> pool_;
  // Unit rays in the camera frame, `samples_per_pixel_` per pixel, row-major.
  std::vector<Eigen::Vector3f> rays_in_cam_;
  std::vector<Eigen::Vector3f> centre_rays_in_cam_;
  std::vector<float> pixel_angle_;  // angular size of a sample (radians)
  std::vector<float> vignette_;     // gain per pixel
  std::vector<uint8_t> valid_;      // the pixel maps to a ray
  int samples_per_pixel_ = 1;
  double drift_phase_[2] = {0.0, 0.0};
};

}  // namespace ego::synth
