#include "core/vo/ground_plane.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/base/math.h"

namespace ego {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;

PinholeCamera Camera() { return PinholeCamera(kWidth, kHeight, 100.0, 100.0, 79.5, 59.5); }

// Writes the depth of the plane n^T X = h at every pixel whose ray meets it
// in front of the camera, nearer than what the map holds already.
void AddPlane(const PinholeCamera& camera, const Eigen::Vector3d& normal, double height,
              int x_begin, int x_end, int y_begin, int y_end, DepthMap* depth) {
  for (int y = y_begin; y < y_end; ++y) {
    for (int x = x_begin; x < x_end; ++x) {
      const Eigen::Vector3d ray((x - camera.cx()) / camera.fx(), (y - camera.cy()) / camera.fy(),
                                1.0);
      const double along = normal.dot(ray);
      if (along <= 1e-6) continue;
      const double inverse_depth = along / height;  // z = h / n^T ray.
      DepthHypothesis& h = depth->at(x, y);
      if (h.valid && h.inverse_depth_smoothed >= inverse_depth) continue;
      h.valid = true;
      h.inverse_depth = h.inverse_depth_smoothed = static_cast<float>(inverse_depth);
      h.variance = h.variance_smoothed = static_cast<float>(std::pow(0.02 * inverse_depth, 2));
    }
  }
}

Eigen::Vector3d Tilted(double pitch_deg) {
  const double a = DegToRad(pitch_deg);
  // The camera pitched down by a: gravity (world down) seen in the camera.
  return Eigen::Vector3d(0.0, std::cos(a), std::sin(a));
}

TEST(GroundPlane, FindsTheFloorOfAPitchedCamera) {
  const PinholeCamera camera = Camera();
  const Eigen::Vector3d down = Tilted(20.0);
  DepthMap depth(kWidth, kHeight);
  AddPlane(camera, down, 1.6, 0, kWidth, 0, kHeight, &depth);
  const std::optional<GroundPlane> plane =
      FitGroundPlane(depth, camera, down, GroundPlaneOptions(), 1);
  ASSERT_TRUE(plane.has_value());
  EXPECT_NEAR(plane->height, 1.6, 1e-6);
  EXPECT_GT(plane->normal_in_cam.dot(down), std::cos(1e-4));
}

TEST(GroundPlane, PrefersTheFloorToAWallAndATableAboveIt) {
  const PinholeCamera camera = Camera();
  const Eigen::Vector3d down = Tilted(10.0);
  DepthMap depth(kWidth, kHeight);
  AddPlane(camera, down, 1.5, 0, kWidth, 0, kHeight, &depth);
  // A table top 0.7 below the camera over the middle of the lower half, and a
  // wall to the right (its normal across gravity).
  AddPlane(camera, down, 0.7, 50, 110, 80, kHeight, &depth);
  AddPlane(camera, Eigen::Vector3d(1.0, 0.0, 0.0), 0.8, 120, kWidth, 0, kHeight, &depth);
  // Gravity as the estimator knows it: a few degrees off.
  const Eigen::Vector3d down_guess = Tilted(14.0);
  const std::optional<GroundPlane> plane =
      FitGroundPlane(depth, camera, down_guess, GroundPlaneOptions(), 7);
  ASSERT_TRUE(plane.has_value());
  EXPECT_NEAR(plane->height, 1.5, 1e-3);
  EXPECT_GT(plane->normal_in_cam.dot(down), std::cos(DegToRad(0.1)));
}

TEST(GroundPlane, NothingWithoutAFloor) {
  const PinholeCamera camera = Camera();
  DepthMap depth(kWidth, kHeight);
  // Only a wall ahead.
  AddPlane(camera, Eigen::Vector3d(0.0, 0.0, 1.0), 3.0, 0, kWidth, 0, kHeight, &depth);
  EXPECT_FALSE(FitGroundPlane(depth, camera, Tilted(0.0), GroundPlaneOptions(), 1).has_value());
  // A floor too uncertain to use.
  DepthMap noisy(kWidth, kHeight);
  AddPlane(camera, Tilted(0.0), 1.6, 0, kWidth, 0, kHeight, &noisy);
  for (DepthHypothesis& h : noisy.pixels()) h.variance_smoothed *= 400.0f;
  EXPECT_FALSE(FitGroundPlane(noisy, camera, Tilted(0.0), GroundPlaneOptions(), 1).has_value());
}

TEST(GroundPlane, TiltCorrectionTurnsTheFloorTowardsTheReference) {
  const Eigen::Vector3d reference(0.0, 0.0, -2.0);  // Down, not unit.
  // The camera's world rotation is tilted 3 deg about x (and yawed, which
  // the floor cannot see): its floor normal in the world is off by 3 deg.
  const SO3d tilt_error = SO3d::Exp(Eigen::Vector3d(DegToRad(3.0), 0.0, 0.0));
  const SO3d yaw = SO3d::Exp(Eigen::Vector3d(0.0, 0.0, 0.7));
  const Eigen::Vector3d measured =
      (tilt_error * yaw).matrix() * (yaw.inverse().matrix() * reference.normalized());
  const SO3d full = FloorTiltCorrection(measured, reference, 1.0, 0.0, DegToRad(5.0));
  EXPECT_NEAR((full.matrix() * measured).dot(reference.normalized()), 1.0, 1e-12);
  // The correction is about a horizontal axis only, and undoes the error.
  EXPECT_NEAR(full.Log().dot(reference.normalized()), 0.0, 1e-12);
  EXPECT_LT((full * tilt_error).Log().norm(), 1e-9);
  // A gain turns part of the way.
  const SO3d part = FloorTiltCorrection(measured, reference, 0.3, 0.0, DegToRad(5.0));
  EXPECT_NEAR(RadToDeg(part.Log().norm()), 0.9, 1e-9);
  const double left_deg =
      std::acos(std::clamp((part.matrix() * measured).dot(reference.normalized()), -1.0, 1.0)) *
      180.0 / M_PI;
  EXPECT_NEAR(left_deg, 2.1, 1e-6);
  // A deadband (the floor's own noise) is not corrected: 3 deg with 1 deg
  // of deadband and a full gain leaves 1 deg; 3 deg within 4 is left alone.
  const SO3d beyond = FloorTiltCorrection(measured, reference, 1.0, DegToRad(1.0), DegToRad(5.0));
  EXPECT_NEAR(RadToDeg(beyond.Log().norm()), 2.0, 1e-9);
  EXPECT_LT(
      FloorTiltCorrection(measured, reference, 1.0, DegToRad(4.0), DegToRad(5.0)).Log().norm(),
      1e-15);
  // Beyond the limit (a ramp, a wall taken for the floor), and when already
  // aligned: nothing.
  EXPECT_LT(FloorTiltCorrection(measured, reference, 0.3, 0.0, DegToRad(2.0)).Log().norm(), 1e-15);
  EXPECT_LT(FloorTiltCorrection(reference, reference, 0.3, 0.0, DegToRad(5.0)).Log().norm(), 1e-15);
}

// Down tilted by `deg` about the world x axis (z up: down is -z).
Eigen::Vector3d DownTilted(double deg) {
  return SO3d::Exp(Eigen::Vector3d(DegToRad(deg), 0.0, 0.0)).matrix() *
         Eigen::Vector3d(0.0, 0.0, -1.0);
}

double AngleDeg(const SO3d& rotation) { return RadToDeg(rotation.Log().norm()); }

TEST(GroundPlane, FloorTiltTrackerCorrectsAConfirmedLargeTilt) {
  FloorTiltOptions options;  // Reference of 5, gain 0.3, deadband 1.5, gate 5, confirm 3.
  FloorTiltTracker tracker(options);
  // The reference forms from the first floors (+-0.3 deg of noise).
  for (double deg : {0.3, -0.3, 0.2, -0.2, 0.0}) {
    EXPECT_LT(AngleDeg(tracker.Update(DownTilted(deg))), 1e-15);
  }
  // Within the gate: a floor beyond the deadband waits for a second one
  // in a row that agrees (a wrong fit does not repeat: mixed_day seed 5 had
  // one 3.2 deg off among floors within 0.3 deg, and its correction doubled
  // the video's rotation error); then corrected, beyond the deadband only.
  EXPECT_LT(AngleDeg(tracker.Update(DownTilted(3.5))), 1e-15);
  EXPECT_LT(AngleDeg(tracker.Update(DownTilted(1.0))), 1e-15);
  EXPECT_LT(AngleDeg(tracker.Update(DownTilted(3.5))), 1e-15);
  EXPECT_LT(AngleDeg(tracker.Update(DownTilted(-3.5))), 1e-15);  // Disagrees: a new run.
  EXPECT_NEAR(AngleDeg(tracker.Update(DownTilted(-3.0))), 0.3 * (3.0 - 1.5), 1e-6);
  EXPECT_LT(AngleDeg(tracker.Update(DownTilted(1.0))), 1e-15);
  FloorTiltOptions at_once = options;  // confirm_small 1: every floor taken.
  at_once.confirm_small = 1;
  FloorTiltTracker eager(at_once);
  for (int k = 0; k < 5; ++k) eager.Update(DownTilted(0.0));
  EXPECT_NEAR(AngleDeg(eager.Update(DownTilted(3.5))), 0.3 * (3.5 - 1.5), 1e-6);
  // A single floor far off (a ramp, a wall) is ignored, and so are far
  // floors that disagree with each other.
  EXPECT_LT(AngleDeg(tracker.Update(DownTilted(20.0))), 1e-15);
  EXPECT_LT(AngleDeg(tracker.Update(DownTilted(-12.0))), 1e-15);
  EXPECT_LT(AngleDeg(tracker.Update(DownTilted(15.0))), 1e-15);
  EXPECT_LT(AngleDeg(tracker.Update(DownTilted(0.0))), 1e-15);
  EXPECT_EQ(tracker.off_run(), 0);
  // The world tilted by 20 deg: every floor says so. The third in a row is
  // taken, and each correction turns the next floor's world, until the
  // tilt is within the deadband.
  double world_tilt = 20.0;
  EXPECT_LT(AngleDeg(tracker.Update(DownTilted(world_tilt))), 1e-15);
  EXPECT_LT(AngleDeg(tracker.Update(DownTilted(world_tilt + 0.5))), 1e-15);
  int corrections = 0;
  for (int k = 0; k < 30; ++k) {
    const SO3d correction = tracker.Update(DownTilted(world_tilt));
    if (k == 0) {
      EXPECT_NEAR(AngleDeg(correction), 0.3 * (world_tilt - 1.5), 1e-6);
    }
    if (AngleDeg(correction) > 0.0) ++corrections;
    // About the tilt's own axis, back towards the reference.
    EXPECT_LT(std::abs(correction.Log().y()) + std::abs(correction.Log().z()), 1e-12);
    world_tilt += RadToDeg(correction.Log().x());
  }
  EXPECT_GE(corrections, 5);
  EXPECT_LE(std::abs(world_tilt), 1.51);  // Converging geometrically.
  EXPECT_GT(std::abs(world_tilt), 1.0);   // The deadband is left.
  // Beyond confirmed_max_deg nothing is taken, however often it repeats;
  // 0 turns the confirmation off.
  for (double limit : {30.0, 0.0}) {
    FloorTiltOptions strict = options;
    strict.confirmed_max_deg = limit;
    FloorTiltTracker other(strict);
    for (int k = 0; k < 5; ++k) other.Update(DownTilted(0.0));
    const double off = limit > 0.0 ? 35.0 : 8.0;
    for (int k = 0; k < 6; ++k) EXPECT_LT(AngleDeg(other.Update(DownTilted(off))), 1e-15);
    EXPECT_EQ(other.off_run(), 6);
  }
  EXPECT_TRUE(options.Validate().ok()) << options.Validate().message();
  FloorTiltOptions bad = options;
  bad.agree_deg = 0.0;
  EXPECT_EQ(bad.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(bad.Validate().message().find("agree"), std::string::npos);
  bad = options;
  bad.max_deg = 1.0;
  EXPECT_EQ(bad.Validate().code(), StatusCode::kInvalidArgument);
  bad = options;
  bad.confirm_small = 0;
  EXPECT_EQ(bad.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(bad.Validate().message().find("confirm_small"), std::string::npos);
}

TEST(GroundPlane, FloorTiltTrackerReportsEachFloorAsAMeasurement) {
  FloorTiltOptions options;  // Deadband 1.5, gate 5, confirm_small 2, gain 0.3.
  FloorTiltTracker tracker(options);
  // None while the reference forms.
  for (int k = 0; k < options.reference_floors; ++k) {
    tracker.Update(DownTilted(0.0));
    EXPECT_FALSE(tracker.last_measured_turn().has_value());
  }
  // A floor inside the deadband, or one not yet confirmed, corrects nothing
  // but still measures the whole tilt.
  for (double deg : {1.0, 3.5}) {
    EXPECT_LT(AngleDeg(tracker.Update(DownTilted(deg))), 1e-15);
    ASSERT_TRUE(tracker.last_measured_turn().has_value()) << deg;
    EXPECT_NEAR(AngleDeg(*tracker.last_measured_turn()), deg, 1e-9);
    // It turns the floor onto the reference.
    const Eigen::Vector3d turned = tracker.last_measured_turn()->matrix() * DownTilted(deg);
    EXPECT_LT(std::acos(std::clamp(turned.normalized().dot(tracker.reference_down()), -1.0, 1.0)),
              1e-9);
  }
  // A floor beyond the gate, not confirmed, measures nothing.
  tracker.Update(DownTilted(20.0));
  EXPECT_FALSE(tracker.last_measured_turn().has_value());
}

TEST(GroundPlane, OptionsAreChecked) {
  GroundPlaneOptions options;
  EXPECT_TRUE(options.Validate().ok()) << options.Validate().message();
  options.max_normal_angle_deg = 95.0;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(options.Validate().message().find("max_normal_angle_deg"), std::string::npos);
}

}  // namespace
}  // namespace ego
