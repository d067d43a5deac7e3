#pragma once

// Test helpers: a head-camera trajectory built to walk, stand and climb,
// with its true activity a frame. World z up, metres; camera OpenCV.

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

#include "core/types/labels.h"
#include "core/types/trajectory.h"

namespace ego::testing {

struct ActivityEpisode {
  Activity activity = Activity::kTransit;
  double seconds = 1.0;
};

struct ActivityTrajectory {
  Trajectory trajectory;
  std::vector<Activity> activities;  // One a pose.
};

// Walking at ~1.4 m/s with a 2 Hz head bob and sway; standing with the head
// sweeping (the camera 10 cm in front of the neck, so rotation moves it a
// little); stairs at 0.5 m/s forward and 0.33 m/s up. The heading turns
// slowly; positions get `noise_m` of Gaussian noise a frame. `scale`
// multiplies every position, as a monocular estimate's unknown unit would.
inline ActivityTrajectory MakeActivityTrajectory(const std::vector<ActivityEpisode>& plan,
                                                 unsigned seed, double scale = 1.0,
                                                 double fps = 30.0, double noise_m = 0.002) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  ActivityTrajectory out;
  Eigen::Vector3d neck(0.0, 0.0, 1.6);
  double heading = uniform(rng) * 6.28;
  const double phase = uniform(rng) * 6.28;
  int frame = 0;
  for (const ActivityEpisode& episode : plan) {
    const int frames = static_cast<int>(std::lround(episode.seconds * fps));
    for (int k = 0; k < frames; ++k, ++frame) {
      const double t = frame / fps;
      const Eigen::Vector3d forward(std::cos(heading), std::sin(heading), 0.0);
      double speed = 0.0, climb = 0.0, sweep_deg = 8.0, sweep_hz = 0.3;
      switch (episode.activity) {
        case Activity::kTransit:
          speed = 1.35 + 0.1 * std::sin(0.2 * t + phase);
          heading += 0.004 * std::sin(0.05 * t + phase);
          break;
        case Activity::kStationary:
          sweep_deg = 30.0;
          sweep_hz = 0.15;
          break;
        case Activity::kStairs:
          speed = 0.5;
          climb = 0.33;
          break;
      }
      neck += (speed * forward + Eigen::Vector3d(0.0, 0.0, climb)) / fps;
      const bool moving = episode.activity != Activity::kStationary;
      const double bob = moving ? 0.02 * std::sin(2.0 * M_PI * 2.0 * t) : 0.0;
      const double sway = moving ? 0.015 * std::sin(2.0 * M_PI * 1.0 * t) : 0.0;
      const double yaw =
          heading + sweep_deg * M_PI / 180.0 * std::sin(2.0 * M_PI * sweep_hz * t + phase);
      const double pitch = (-8.0 + 4.0 * std::sin(0.7 * t + phase)) * M_PI / 180.0;
      const Eigen::Vector3d look(std::cos(yaw), std::sin(yaw), 0.0);
      const Eigen::Vector3d right(std::sin(yaw), -std::cos(yaw), 0.0);
      const Eigen::Vector3d down(0.0, 0.0, -1.0);
      Eigen::Matrix3d world_from_level;
      world_from_level << right, down, look;
      const Eigen::Matrix3d world_from_cam_rotation =
          world_from_level * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()).toRotationMatrix();
      const Eigen::Vector3d camera = neck + Eigen::Vector3d(0.0, 0.0, bob) + sway * right +
                                     world_from_cam_rotation * Eigen::Vector3d(0.0, 0.0, 0.1) +
                                     Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      TrajectoryPose pose;
      pose.timestamp_s = t;
      pose.world_from_cam = SE3d(Eigen::Quaterniond(world_from_cam_rotation), scale * camera);
      out.trajectory.poses.push_back(pose);
      out.activities.push_back(episode.activity);
    }
  }
  return out;
}

// Walk, stand, climb, walk, stand, walk: every transition of the tasks.
inline std::vector<ActivityEpisode> WalkStopClimbPlan() {
  return {{Activity::kTransit, 8.0}, {Activity::kStationary, 7.0}, {Activity::kStairs, 6.0},
          {Activity::kTransit, 9.0}, {Activity::kStationary, 6.0}, {Activity::kTransit, 5.0},
          {Activity::kStairs, 5.0},  {Activity::kStationary, 6.0}};
}

}  // namespace ego::testing
