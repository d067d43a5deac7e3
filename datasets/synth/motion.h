#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/status.h"
#include "core/geometry/se3.h"
#include "datasets/synth/scene.h"

namespace ego::synth {

enum class Activity { kTransit = 0, kStationary = 1, kStairs = 2 };
const char* ActivityName(Activity activity);  // "transit", "stationary", "stairs"

// One step of the wearer's plan. Transit walks along the route; stationary
// stands still (small sway, looking around); stairs walks on to the next
// stair flight of the route and over it. Flights met during a transit are
// climbed too; frames on a flight are labelled stairs either way.
struct Episode {
  Activity activity = Activity::kTransit;
  double duration_s = 10.0;  // transit and stationary; ignored for stairs
  int fixations = 0;         // gaze fixations to place inside this episode
};

struct HeadMotionOptions {
  double fps = 30.0;     // frames per second
  int num_frames = 600;  // the trajectory covers frames [0, num_frames)
  uint64_t seed = 1;
  double sample_rate_hz = 500.0;  // internal table rate (sub-frame poses interpolate it)

  double eye_height_m = 1.6;            // camera height above the ground when level
  double walk_speed_min = 1.25;         // m/s, drawn per transit episode
  double walk_speed_max = 1.55;         // m/s
  double step_frequency_min = 1.8;      // Hz, drawn per transit episode
  double step_frequency_max = 2.1;      // Hz
  double stairs_step_frequency = 1.75;  // Hz, one tread per step
  double bob_min_m = 0.022;             // vertical bob, peak to peak (m)
  double bob_max_m = 0.038;
  double sway_min_m = 0.02;  // lateral sway at half the step frequency, peak to peak (m)
  double sway_max_m = 0.035;

  double sweep_span_min_deg = 15.0;  // head yaw sweep, peak to peak of one cycle (degrees)
  double sweep_span_max_deg = 50.0;
  double sweep_frequency_min = 0.15;  // Hz
  double sweep_frequency_max = 0.6;   // Hz

  double glance_rate_hz = 0.12;  // mean quick glances per second of transit
  double glance_min_deg = 40.0;  // glance amplitude (degrees)
  double glance_max_deg = 80.0;
  double glance_peak_min_deg_s = 170.0;  // peak yaw speed of the outward turn (deg/s)
  double glance_peak_max_deg_s = 275.0;
  double glance_max_rise_s = 0.48;  // the outward turn takes less than this (seconds)

  double pitch_noise_deg = 2.0;  // amplitude of slow pitch wander (degrees)
  double roll_noise_deg = 1.2;   // amplitude of slow roll wander (degrees)
  double fixation_min_s = 1.5;   // gaze fixation duration (seconds)
  double fixation_max_s = 4.0;
  double fixation_tremor_deg = 0.15;  // head tremor around the fixated point (degrees)
  // Labels only (the motion is not changed): a frame of a walking or climbing
  // episode whose body moves slower than this is labelled stationary, as at
  // the first and last frames of a walk that starts or ends standing. A
  // standing head sways at up to about this speed, so slower walking cannot
  // be told from standing by anything on the head. Raise it with a
  // generator whose standing sway is larger.
  double standing_speed_m_s = 0.05;

  // InvalidArgument naming the first option or range out of bounds.
  Status Validate() const;
};

struct FrameLabel {
  Activity activity = Activity::kTransit;
  int fixation_id = -1;  // -1: no fixation
};

// The head keeps the optical axis on `target_in_world` over [start_s, end_s]
// (frames start_frame..end_frame inclusive).
struct Fixation {
  int id = 0;
  double start_s = 0.0;
  double end_s = 0.0;
  int start_frame = 0;
  int end_frame = 0;
  Eigen::Vector3d target_in_world = Eigen::Vector3d::Zero();
};

// A quick head turn and return: relative yaw rises by amplitude_deg within
// rise_s, holds, and comes back within return_s.
struct Glance {
  double start_s = 0.0;
  double rise_s = 0.0;
  double hold_s = 0.0;
  double return_s = 0.0;
  double amplitude_deg = 0.0;  // signed: positive turns left
  double peak_speed_deg_s = 0.0;
};

// A generated head path: world_from_cam at any time in [0, duration], plus
// the labels. The world frame is the scene's (z up); the camera frame is
// OpenCV's (x right, y down, z forward).
class HeadTrajectory {
 public:
  SE3d WorldFromCamAt(double time_s) const;
  SE3d WorldFromCam(int frame) const { return WorldFromCamAt(FrameTime(frame)); }
  double FrameTime(int frame) const { return frame / fps_; }

  int num_frames() const { return num_frames_; }
  double fps() const { return fps_; }
  const std::vector<FrameLabel>& labels() const { return labels_; }
  const std::vector<Fixation>& fixations() const { return fixations_; }
  const std::vector<Glance>& glances() const { return glances_; }
  // Episodes as executed: stairs episodes with their actual durations.
  const std::vector<Episode>& executed_episodes() const { return executed_; }

  Activity ActivityAt(double time_s) const;
  // The walking direction of the body (radians from +x towards +y, unwrapped)
  // and its speed along the route (m/s): ground truth for the head sweeps.
  double BodyHeadingAt(double time_s) const;
  double BodySpeedAt(double time_s) const;

 private:
  friend class HeadMotionBuilder;  // GenerateHeadMotion's steps (motion.cc)
  struct Sample {
    double s = 0.0, speed = 0.0, heading = 0.0;
    Eigen::Vector3d neck_in_world = Eigen::Vector3d::Zero();
    double yaw = 0.0, pitch_down = 0.0, roll = 0.0;  // radians
    int activity = 0;
  };
  Sample Interpolate(double time_s) const;
  SE3d FreeHeadPose(const Sample& sample) const;
  SE3d PoseWithFixations(const Sample& sample, double time_s) const;

  double fps_ = 30.0;
  int num_frames_ = 0;
  double rate_ = 500.0;
  double tremor_rad_ = 0.0;
  uint64_t seed_ = 0;
  std::vector<Sample> samples_;
  std::vector<FrameLabel> labels_;
  std::vector<Fixation> fixations_;
  std::vector<Glance> glances_;
  std::vector<Episode> executed_;
};

// Deterministic from options.seed. The plan is repeated from its start when
// it ends before options.num_frames (an empty plan means walking). Fails
// when the options are invalid or a stationary episode directly follows a
// stairs episode (the stop could not be planned ahead).
StatusOr<HeadTrajectory> GenerateHeadMotion(const World& world, const std::vector<Episode>& plan,
                                            const HeadMotionOptions& options);

}  // namespace ego::synth
