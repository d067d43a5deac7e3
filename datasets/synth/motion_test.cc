#include "datasets/synth/motion.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "datasets/synth/scenario.h"

namespace ego::synth {
namespace {

constexpr double kRad = 180.0 / M_PI;

Scenario Build(const std::string& name, int frames, uint64_t seed = 1) {
  ScenarioOptions options;
  options.name = name;
  options.num_frames = frames;
  options.seed = seed;
  options.texture_size = 64;  // geometry only matters here
  StatusOr<Scenario> scenario = BuildScenario(options);
  EXPECT_TRUE(scenario.ok()) << scenario.status().ToString();
  return std::move(scenario).value();
}

// Azimuth of the optical axis relative to the walking direction (radians).
double RelativeYaw(const HeadTrajectory& traj, double t) {
  const Eigen::Vector3d axis = traj.WorldFromCamAt(t).rotation() * Eigen::Vector3d::UnitZ();
  return std::remainder(std::atan2(axis.y(), axis.x()) - traj.BodyHeadingAt(t), 2.0 * M_PI);
}

bool NearGlanceOrFixation(const HeadTrajectory& traj, double t, double margin) {
  for (const Glance& g : traj.glances()) {
    if (t > g.start_s - margin && t < g.start_s + g.rise_s + g.hold_s + g.return_s + margin)
      return true;
  }
  for (const Fixation& f : traj.fixations()) {
    if (t > f.start_s - margin && t < f.end_s + margin) return true;
  }
  return false;
}

// Time windows of steady walking: transit, full speed, no glance or fixation.
std::vector<double> SteadyWalkTimes(const HeadTrajectory& traj, double step) {
  std::vector<double> times;
  for (double t = 0.0; t < traj.num_frames() / traj.fps(); t += step) {
    if (traj.ActivityAt(t) == Activity::kTransit && traj.BodySpeedAt(t) > 1.15 &&
        !NearGlanceOrFixation(traj, t, 1.0)) {
      times.push_back(t);
    }
  }
  return times;
}

TEST(MotionTest, WalkingHasBobAtStepFrequencyAndSpeedInRange) {
  const Scenario scenario = Build("street_walk", 1800);
  const HeadTrajectory& traj = scenario.trajectory;
  // Camera height, high-passed by a 1 s moving average, on steady stretches.
  const double dt = 0.005;
  std::vector<double> p2p, frequencies, speeds;
  for (double t0 = 1.0; t0 + 3.0 < traj.num_frames() / traj.fps(); t0 += 3.0) {
    bool steady = true;
    for (double t = t0 - 0.5; t < t0 + 3.5 && steady; t += 0.1) {
      steady = traj.ActivityAt(t) == Activity::kTransit && traj.BodySpeedAt(t) > 1.15 &&
               !NearGlanceOrFixation(traj, t, 0.5);
    }
    if (!steady) continue;
    std::vector<double> z;
    for (double t = t0; t < t0 + 3.0; t += dt) {
      double mean = 0.0;
      int n = 0;
      for (double u = t - 0.5; u < t + 0.5; u += 0.02, ++n)
        mean += traj.WorldFromCamAt(u).translation().z();
      z.push_back(traj.WorldFromCamAt(t).translation().z() - mean / n);
    }
    int crossings = 0;
    for (size_t i = 1; i < z.size(); ++i) crossings += (z[i - 1] < 0.0) != (z[i] < 0.0);
    frequencies.push_back(crossings / 2.0 / 3.0);
    // Peak to peak within each half-second (about one step).
    for (size_t i = 0; i + 100 <= z.size(); i += 100) {
      const auto [lo, hi] = std::minmax_element(z.begin() + i, z.begin() + i + 100);
      p2p.push_back(*hi - *lo);
    }
    const Eigen::Vector3d a = traj.WorldFromCamAt(t0).translation(),
                          b = traj.WorldFromCamAt(t0 + 3.0).translation();
    speeds.push_back((b - a).head<2>().norm() / 3.0);
  }
  ASSERT_GE(frequencies.size(), 3u) << "too few steady stretches";
  std::sort(p2p.begin(), p2p.end());
  const double median_p2p = p2p[p2p.size() / 2];
  EXPECT_GE(median_p2p, 0.018);
  EXPECT_LE(median_p2p, 0.042);
  for (const double f : frequencies) {
    EXPECT_GE(f, 1.6);
    EXPECT_LE(f, 2.3);
  }
  for (const double v : speeds) {
    EXPECT_GE(v, 1.15);  // chord over 3 s, slightly shorter on corners
    EXPECT_LE(v, 1.6);
  }
}

TEST(MotionTest, HeadSweepsToAndFroWithinTheRange) {
  const Scenario scenario = Build("street_walk", 900, 3);
  const HeadTrajectory& traj = scenario.trajectory;
  const std::vector<double> times = SteadyWalkTimes(traj, 0.01);
  ASSERT_GT(times.size(), 500u);
  // Extremes of the relative yaw between zero crossings, on contiguous stretches.
  std::vector<double> extremes;
  double current = 0.0;
  int sign = 0;
  for (size_t i = 0; i < times.size(); ++i) {
    if (i > 0 && times[i] - times[i - 1] > 0.02) {
      sign = 0;
      current = 0.0;
    }
    const double yaw = RelativeYaw(traj, times[i]) * kRad;
    const int s = yaw > 0.0 ? 1 : -1;
    if (s != sign) {
      if (sign != 0 && std::abs(current) > 1.0) extremes.push_back(current);
      sign = s;
      current = yaw;
    } else if (std::abs(yaw) > std::abs(current)) {
      current = yaw;
    }
  }
  ASSERT_GE(extremes.size(), 6u);
  std::vector<double> spans;
  for (size_t i = 1; i < extremes.size(); ++i) {
    if (extremes[i] * extremes[i - 1] < 0.0)
      spans.push_back(std::abs(extremes[i] - extremes[i - 1]));
  }
  ASSERT_GE(spans.size(), 4u);
  std::sort(spans.begin(), spans.end());
  // Pitch and roll wander tilt the measured azimuth a little: 3 degrees of slack.
  EXPECT_GE(spans[spans.size() / 2], 15.0 - 3.0);
  EXPECT_LE(spans.back(), 50.0 + 3.0);
  EXPECT_GE(spans.front(), 8.0);
}

TEST(MotionTest, GlancesAreQuickAndComeBack) {
  const Scenario scenario = Build("sharp_turns", 600, 2);
  const HeadTrajectory& traj = scenario.trajectory;
  ASSERT_GE(traj.glances().size(), 3u);
  for (const Glance& g : traj.glances()) {
    double peak = 0.0;
    const double dt = 0.002;
    for (double t = g.start_s; t < g.start_s + g.rise_s; t += dt) {
      const Eigen::Quaterniond a = traj.WorldFromCamAt(t).rotation().quaternion(),
                               b = traj.WorldFromCamAt(t + dt).rotation().quaternion();
      peak = std::max(peak, a.angularDistance(b) / dt * kRad);
    }
    EXPECT_GE(peak, 150.0) << g.start_s;
    EXPECT_LE(peak, 300.0) << g.start_s;
    EXPECT_LT(g.rise_s, 0.5);
    const double turned =
        std::abs(std::remainder(
            RelativeYaw(traj, g.start_s + g.rise_s) - RelativeYaw(traj, g.start_s), 2 * M_PI)) *
        kRad;
    EXPECT_GE(turned, 35.0) << g.start_s;
    EXPECT_LE(turned, 85.0) << g.start_s;
    const double total = g.rise_s + g.hold_s + g.return_s;
    EXPECT_GE(total, 1.0);
    EXPECT_LE(total, 2.0);
    const double back =
        std::abs(std::remainder(RelativeYaw(traj, g.start_s + total) - RelativeYaw(traj, g.start_s),
                                2 * M_PI)) *
        kRad;
    EXPECT_LT(back, 15.0) << g.start_s;
  }
}

TEST(MotionTest, MixedDayHasEveryActivityStillStopsStairsAndFixations) {
  const Scenario scenario = Build("mixed_day", 1200);
  const HeadTrajectory& traj = scenario.trajectory;
  int counts[3] = {0, 0, 0};
  for (const FrameLabel& label : traj.labels()) ++counts[static_cast<int>(label.activity)];
  EXPECT_GT(counts[0], 100);
  EXPECT_GT(counts[1], 100);
  EXPECT_GT(counts[2], 60);

  // Stationary: the camera moves less than 0.1 m/s (over 0.5 s windows).
  for (int i = 0; i + 15 < traj.num_frames(); ++i) {
    if (traj.labels()[static_cast<size_t>(i)].activity != Activity::kStationary ||
        traj.labels()[static_cast<size_t>(i + 15)].activity != Activity::kStationary) {
      continue;
    }
    const double moved =
        (traj.WorldFromCam(i + 15).translation() - traj.WorldFromCam(i).translation()).norm();
    EXPECT_LT(moved / 0.5, 0.1) << "frame " << i;
  }

  // Stairs: over the first flight the eye rises by its steps times the rise.
  const StairFlight& up = scenario.world->route.flights.at(0);
  ASSERT_GT(up.rise_m, 0.0);
  int first = -1, last = -1;
  for (int i = 0; i < traj.num_frames(); ++i) {
    if (traj.labels()[static_cast<size_t>(i)].activity == Activity::kStairs) {
      if (first < 0) first = i;
      last = i;
      if (i + 1 < traj.num_frames() &&
          traj.labels()[static_cast<size_t>(i + 1)].activity != Activity::kStairs)
        break;
    }
  }
  ASSERT_GT(last - first, 30);
  const double rise =
      traj.WorldFromCam(last).translation().z() - traj.WorldFromCam(first).translation().z();
  EXPECT_NEAR(rise, up.steps * up.rise_m, 0.12);
  // Each tread takes one step: the rise per step period is the step rise.
  const double seconds = (last - first) / traj.fps();
  EXPECT_NEAR(rise / (seconds * 1.75), up.rise_m, 0.04);

  // Fixations: 1.5-4 s, the optical axis on the target within a degree.
  ASSERT_GE(traj.fixations().size(), 2u);
  for (const Fixation& f : traj.fixations()) {
    EXPECT_GE(f.end_s - f.start_s, 1.5);
    EXPECT_LE(f.end_s - f.start_s, 4.0);
    for (int i = f.start_frame; i <= f.end_frame; ++i) {
      const SE3d pose = traj.WorldFromCam(i);
      const Eigen::Vector3d axis = pose.rotation() * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d to_target = (f.target_in_world - pose.translation()).normalized();
      EXPECT_LT(std::acos(std::min(1.0, axis.dot(to_target))) * kRad, 1.0) << "fixation " << f.id;
      EXPECT_EQ(traj.labels()[static_cast<size_t>(i)].fixation_id, f.id);
    }
  }
}

// A walk that starts or ends standing is labelled stationary while the body is
// slower than standing_speed_m_s (the labels say what the motion shows); the
// motion's own activity elsewhere.
TEST(MotionTest, LabelsAreStationaryWhileTheBodyIsStill) {
  const Scenario scenario = Build("mixed_day", 1200);
  const HeadTrajectory& traj = scenario.trajectory;
  const double standing_speed = HeadMotionOptions().standing_speed_m_s;
  int relabelled = 0;
  for (int i = 0; i < traj.num_frames(); ++i) {
    const double t = traj.FrameTime(i);
    const Activity label = traj.labels()[static_cast<size_t>(i)].activity;
    if (traj.BodySpeedAt(t) < standing_speed) {
      EXPECT_EQ(label, Activity::kStationary) << "frame " << i;
      if (traj.ActivityAt(t) != Activity::kStationary) ++relabelled;
    } else {
      EXPECT_EQ(label, traj.ActivityAt(t)) << "frame " << i;
    }
  }
  // Every stop of mixed_day has a few such frames on either side.
  EXPECT_GE(relabelled, 6);
  EXPECT_LE(relabelled, 60);
}

TEST(MotionTest, PoseIsSmoothAndDeterministic) {
  const Scenario a = Build("corridor_walk", 300, 5), b = Build("corridor_walk", 300, 5),
                 c = Build("corridor_walk", 300, 6);
  double max_step = 0.0, different = 0.0;
  for (int i = 0; i < 300; ++i) {
    const SE3d pa = a.trajectory.WorldFromCam(i), pb = b.trajectory.WorldFromCam(i);
    EXPECT_EQ((pa.translation() - pb.translation()).norm(), 0.0);
    EXPECT_EQ(pa.rotation().quaternion().angularDistance(pb.rotation().quaternion()), 0.0);
    different =
        std::max(different, (pa.translation() - c.trajectory.WorldFromCam(i).translation()).norm());
    if (i > 0)
      max_step = std::max(
          max_step, (pa.translation() - a.trajectory.WorldFromCam(i - 1).translation()).norm());
    EXPECT_NEAR(pa.rotation().quaternion().norm(), 1.0, 1e-12);
    // Eye height above the floor.
    EXPECT_NEAR(pa.translation().z(), 1.6, 0.1);
  }
  EXPECT_LT(max_step, 0.1);  // no jumps: under 3 m/s between frames
  EXPECT_GT(different, 0.01);
}

TEST(MotionTest, RejectsInvalidPlansAndOptions) {
  const Scenario scenario = Build("stair_climb", 100);
  HeadMotionOptions options;
  options.fps = 0.0;
  EXPECT_FALSE(GenerateHeadMotion(*scenario.world, {}, options).ok());
  const std::vector<Episode> plan = {{Activity::kStairs, 0.0, 0}, {Activity::kStationary, 5.0, 0}};
  EXPECT_FALSE(GenerateHeadMotion(*scenario.world, plan, HeadMotionOptions{}).ok());
}

}  // namespace
}  // namespace ego::synth
