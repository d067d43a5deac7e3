// The engine on rendered head-camera video whose path is known exactly.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/egomotion_estimator.h"
#include "datasets/synth/renderer.h"
#include "datasets/synth/scenario.h"
#include "tasks/eval/trajectory_metrics.h"
#include "tests/test_input.h"

namespace ego {
namespace {

CameraModel ToCameraModel(const synth::SynthCamera& synth_camera) {
  CameraCalibration calibration;
  calibration.model = "equidistant";
  calibration.width = synth_camera.width;
  calibration.height = synth_camera.height;
  calibration.fx = synth_camera.fx;
  calibration.fy = synth_camera.fy;
  calibration.cx = synth_camera.cx;
  calibration.cy = synth_camera.cy;
  calibration.distortion.assign(synth_camera.k.begin(), synth_camera.k.end());
  StatusOr<CameraModel> model = MakeCameraModel(calibration);
  EXPECT_TRUE(model.ok()) << model.status().message();
  return *model;
}

struct RunResult {
  TrajectoryEvalResult eval;
  EgomotionSummary summary;
};

// A yaw (time -> radians about the camera's y axis) added to a scenario's
// head motion; the name stands for it in the test input's recipe.
struct ExtraYaw {
  std::string name;
  std::function<double(double)> radians;
};

// Frames in [blank_begin, blank_end) are replaced by a black image (a hand
// over the lens). The frames are rendered into a file first, once per tree
// with a test cache (tests/test_input.h).
RunResult RunScenario(const std::string& name, int frames, uint64_t seed, bool blur,
                      int blank_begin = 0, int blank_end = 0, const ExtraYaw& extra_yaw = {},
                      const EgomotionOptions& options = {},
                      const TrajectoryEvalOptions& eval_options = {}) {
  synth::ScenarioOptions scenario_options;
  scenario_options.name = name;
  scenario_options.num_frames = frames;
  scenario_options.seed = seed;
  scenario_options.texture_size = 512;
  StatusOr<synth::Scenario> scenario = synth::BuildScenario(scenario_options);
  EXPECT_TRUE(scenario.ok()) << scenario.status().message();
  const synth::SynthCamera camera = synth::DefaultHeadCamera(640, 480, /*distortion=*/true);
  synth::RenderOptions render_options;
  render_options.sensor_noise = true;
  render_options.exposure_drift = true;
  render_options.motion_blur = blur;
  render_options.blur_samples = 3;
  render_options.seed = seed;
  const synth::HeadTrajectory& path = scenario->trajectory;
  const auto world_from_cam_at = [&](double time_s) {
    SE3d pose = path.WorldFromCamAt(time_s);
    if (extra_yaw.radians) {
      const Eigen::Matrix3d yaw =
          Eigen::AngleAxisd(extra_yaw.radians(time_s), Eigen::Vector3d::UnitY()).toRotationMatrix();
      pose = SE3d(Eigen::Quaterniond(pose.rotation().matrix() * yaw), pose.translation());
    }
    return pose;
  };

  const std::string recipe = "egomotion_test frames: " + name + " seed " + std::to_string(seed) +
                             ", " + std::to_string(frames) + " frames, 640x480 fisheye, " +
                             (blur ? "blur 3" : "no blur") + ", noise, drift, textures 512, yaw " +
                             (extra_yaw.radians ? extra_yaw.name : "none");
  const size_t frame_bytes = static_cast<size_t>(camera.width) * static_cast<size_t>(camera.height);
  const testing::TestInput input(recipe, [&](const std::filesystem::path& folder) {
    synth::Renderer renderer(scenario->world->scene, camera, render_options);
    std::ofstream out(folder / "frames.raw", std::ios::binary);
    for (int i = 0; i < path.num_frames(); ++i) {
      const synth::RenderedFrame frame =
          renderer.RenderFrame(world_from_cam_at, path.FrameTime(i), i);
      out.write(reinterpret_cast<const char*>(frame.image.data),
                static_cast<std::streamsize>(frame_bytes));
    }
    return out.good() ? std::string() : std::string("cannot write the rendered frames");
  });
  EXPECT_TRUE(input.ok()) << input.error();

  StatusOr<std::unique_ptr<EgomotionEstimator>> estimator =
      EgomotionEstimator::Create(ToCameraModel(camera), options);
  EXPECT_TRUE(estimator.ok()) << estimator.status().message();
  std::vector<TimedPose> truth;
  std::ifstream in(input.folder() / "frames.raw", std::ios::binary);
  cv::Mat image(camera.height, camera.width, CV_8UC1);
  for (int i = 0; i < path.num_frames(); ++i) {
    const double t = path.FrameTime(i);
    in.read(reinterpret_cast<char*>(image.data), static_cast<std::streamsize>(frame_bytes));
    EXPECT_TRUE(in.good()) << "frame " << i << " of " << recipe << " is missing";
    const bool blank = i >= blank_begin && i < blank_end;
    (*estimator)->Process(blank ? cv::Mat::zeros(image.size(), CV_8UC1) : image.clone(), t, i);
    truth.push_back({t, world_from_cam_at(t)});
  }
  std::vector<TimedPose> estimate;
  for (const FrameEstimate& e : (*estimator)->Finish()) {
    if (e.status == FrameStatus::kTracked || e.status == FrameStatus::kInterpolated) {
      estimate.push_back({e.timestamp_s, e.world_from_cam});
    }
  }
  StatusOr<TrajectoryEvalResult> eval = EvaluateTrajectory(truth, estimate, eval_options);
  EXPECT_TRUE(eval.ok()) << eval.status().message();
  return {*eval, (*estimator)->summary()};
}

// Every frame has a pose, no breaks, ATE within 2% of the path and rotation
// within 2 degrees after alignment: the bounds of issue 4.
void ExpectAccurate(const RunResult& run) {
  SCOPED_TRACE(run.summary.BriefReport() + "; " + run.eval.BriefReport());
  EXPECT_EQ(run.summary.breaks, 0);
  EXPECT_GE(run.eval.completeness, 0.99);
  EXPECT_EQ(run.eval.breaks, 0);
  EXPECT_LT(run.eval.ate_percent, 2.0);
  EXPECT_LT(run.eval.rotation_rmse_deg, 2.0);
}

TEST(EgomotionTest, StreetWalkIsTrackedWithoutBreaks) {
  const RunResult run = RunScenario("street_walk", 240, 1, /*blur=*/false);
  ExpectAccurate(run);
  // The floor is found and holds the scale (EgomotionOptions::floor):
  // after the five reference keyframes, most of the others.
  EXPECT_GE(run.summary.ground_scale_updates, (run.summary.keyframes - 5) / 2)
      << run.summary.BriefReport();
  // Its normal agrees with the tracked tilt to within the deadband on a
  // walk without blur (EgomotionOptions::floor): the floor's noise
  // does not turn the camera.
  EXPECT_LE(run.summary.ground_tilt_updates, run.summary.keyframes / 4)
      << run.summary.BriefReport();
}

TEST(EgomotionTest, StreetWalkWithBlurIsTrackedWithoutBreaks) {
  ExpectAccurate(RunScenario("street_walk", 180, 3, /*blur=*/true));
}

TEST(EgomotionTest, CorridorWalkIsTrackedWithoutBreaks) {
  const RunResult run = RunScenario("corridor_walk", 180, 2, /*blur=*/false);
  ExpectAccurate(run);
  EXPECT_GE(run.summary.ground_scale_updates, (run.summary.keyframes - 5) / 2)
      << run.summary.BriefReport();
  // The corridor's edges give a Manhattan frame at most keyframes
  // (EgomotionOptions::manhattan); on a walk without blur the odometry
  // agrees with it to within the deadband nearly everywhere.
  EXPECT_GE(run.summary.manhattan_frames, run.summary.keyframes * 3 / 4)
      << run.summary.BriefReport();
  EXPECT_LE(run.summary.manhattan_updates, run.summary.keyframes / 4) << run.summary.BriefReport();
}

// A few frames with nothing in them in mid-walk are lost, then found again
// against the keyframes from before: poses for them by interpolation, no
// restart.
TEST(EgomotionTest, ABlankStretchIsBridgedWithoutABreak) {
  const RunResult run = RunScenario("street_walk", 150, 2, /*blur=*/false, 90, 96);
  SCOPED_TRACE(run.summary.BriefReport() + "; " + run.eval.BriefReport());
  EXPECT_EQ(run.summary.breaks, 0);
  EXPECT_GE(run.summary.lost + run.summary.interpolated, 6);
  EXPECT_EQ(run.eval.breaks, 0);
  EXPECT_GE(run.eval.completeness, 0.99);
  EXPECT_LT(run.eval.ate_percent, 2.0);
  EXPECT_LT(run.eval.rotation_rmse_deg, 2.0);
}

// A quick glance of 60 degrees to the side, and on the way back the lens is
// covered: when the frames come back, the active keyframe (from the glance)
// no longer overlaps and the prediction is stale; the engine finds its place
// against a keyframe from before the glance instead of restarting.
TEST(EgomotionTest, AGlanceBackUnderCoverIsRelocalised) {
  const auto glance = [](double t) {
    const double up = std::clamp((t - 2.0) / 0.25, 0.0, 1.0);
    const double down = std::clamp((t - 2.5) / 0.25, 0.0, 1.0);
    const auto smooth = [](double x) { return x * x * (3.0 - 2.0 * x); };
    return (smooth(up) - smooth(down)) * 60.0 * M_PI / 180.0;
  };
  const RunResult run =
      RunScenario("street_walk", 120, 2, /*blur=*/false, 77, 83, {"glance 60 deg at 2 s", glance});
  SCOPED_TRACE(run.summary.BriefReport() + "; " + run.eval.BriefReport());
  EXPECT_EQ(run.summary.breaks, 0);
  EXPECT_GE(run.summary.relocalisations, 1);
  EXPECT_EQ(run.eval.breaks, 0);
  EXPECT_GE(run.eval.completeness, 0.99);
  EXPECT_LT(run.eval.ate_percent, 2.0);
  EXPECT_LT(run.eval.rotation_rmse_deg, 2.0);
}

// Rotation averaging corrects keyframes long after their frames were
// tracked. The frames between a keyframe and the next one turn by a growing
// part of what changed between the two, so a correction leaves no step in
// the trajectory: frame to frame, the rotation is as accurate as without
// loop closure (before, a step of up to 2 deg between two frames).
TEST(EgomotionTest, LoopCorrectionsLeaveNoStepBetweenFrames) {
  TrajectoryEvalOptions eval_options;
  eval_options.rpe_windows_s = {1.0 / 30.0};
  EgomotionOptions ablated;
  ablated.loop.closer.detect_loops = false;
  ablated.loop.closer.average_rotations = false;
  const RunResult without =
      RunScenario("sharp_turns", 360, 4, /*blur=*/false, 0, 0, {}, ablated, eval_options);
  const RunResult with =
      RunScenario("sharp_turns", 360, 4, /*blur=*/false, 0, 0, {}, {}, eval_options);
  SCOPED_TRACE(with.summary.BriefReport() + "; " + with.eval.BriefReport());
  ASSERT_GE(with.summary.rotation_corrections, 3);
  ASSERT_EQ(with.eval.rpe.size(), 1u);
  ASSERT_EQ(without.eval.rpe.size(), 1u);
  // Seed 4: 0.031 deg RMS with, 0.030 without; 0.041 when the corrections
  // were steps.
  EXPECT_LT(with.eval.rpe[0].rotation_rmse_deg, 1.2 * without.eval.rpe[0].rotation_rmse_deg)
      << "without loop closure: " << without.eval.rpe[0].rotation_rmse_deg << " deg";
}

// A rotation check told to trust every 2D rotation 0.3 deg from the tracked
// one: the edges of a keyframe that agree with its tracked rotation keep it
// (rotation_check.edges_veto_deg), and the trajectory is better for it, the
// depth-free rotations being the worse ones here (corridor_walk seed 2: 8
// replacements, 0.49 deg RMS; with the veto none, 0.32 deg).
TEST(EgomotionTest, EdgesThatAgreeWithTheTrackedRotationKeepItAgainstThe2DOne) {
  EgomotionOptions options;
  options.loop.closer.detect_loops = false;
  options.loop.closer.average_rotations = false;
  options.rotation_check.two_d.max_disagreement_deg = 0.3;
  options.rotation_check.two_d.min_disagreement_sigmas = 0.0;
  options.rotation_check.two_d.max_checked_inlier_ratio = 0.0;
  options.rotation_check.two_d.max_posed_inlier_ratio = 0.0;
  options.rotation_check.prior_veto_deg = 0.0;
  options.rotation_check.triangle_deg = 0.0;
  EgomotionOptions without_veto = options;
  without_veto.rotation_check.edges_veto_deg = 0.0;
  const RunResult kept = RunScenario("corridor_walk", 180, 2, /*blur=*/false, 0, 0, {}, options);
  const RunResult replaced =
      RunScenario("corridor_walk", 180, 2, /*blur=*/false, 0, 0, {}, without_veto);
  SCOPED_TRACE("veto: " + kept.summary.BriefReport() + "; " + kept.eval.BriefReport() +
               "\nwithout: " + replaced.summary.BriefReport() + "; " + replaced.eval.BriefReport());
  EXPECT_GE(replaced.summary.rotation_checks_applied, 5);
  EXPECT_LE(kept.summary.rotation_checks_applied, replaced.summary.rotation_checks_applied / 2);
  EXPECT_GT(kept.summary.rotation_checks_vetoed, replaced.summary.rotation_checks_vetoed);
  EXPECT_LT(kept.eval.rotation_rmse_deg, 0.8 * replaced.eval.rotation_rmse_deg);
}

}  // namespace
}  // namespace ego
