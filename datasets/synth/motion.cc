#include "datasets/synth/motion.h"

#include <algorithm>
#include <cmath>

#include "core/base/logging.h"
#include "datasets/synth/random.h"

namespace ego::synth {
namespace {

constexpr double kDeg = M_PI / 180.0;
// The camera sits in front of and above the neck pivot the head turns about
// (camera frame: y down, z forward), so head rotations also translate it.
const Eigen::Vector3d kNeckToCamInCam(0.0, -0.08, 0.06);
// Fraction of a glance's duration spent accelerating (and decelerating).
constexpr double kGlanceRamp = 0.35;

double SmoothStep01(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}
double Lerp(double a, double b, double t) { return a + (b - a) * t; }

// Slow random wander as a sum of three sinusoids: smooth at every scale and
// cheap to evaluate at any time.
struct Wander {
  double amplitude[3] = {0, 0, 0};
  double frequency[3] = {0, 0, 0};
  double phase[3] = {0, 0, 0};
  double Eval(double t) const {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
      sum += amplitude[i] * std::sin(2.0 * M_PI * frequency[i] * t + phase[i]);
    return sum;
  }
};
Wander MakeWander(Rng* rng, double amplitude, double f_min, double f_max) {
  Wander w;
  const double share[3] = {0.5, 0.3, 0.2};
  for (int i = 0; i < 3; ++i) {
    w.amplitude[i] = amplitude * share[i];
    w.frequency[i] = rng->Uniform(f_min, f_max);
    w.phase[i] = rng->Uniform(0.0, 2.0 * M_PI);
  }
  return w;
}

// Normalised displacement of a turn whose speed rises as sin^2 over the first
// kGlanceRamp of its duration, stays flat, and falls symmetrically. The peak
// speed is amplitude / (duration * (1 - kGlanceRamp)).
double TurnProfile(double tau) {
  const double r = kGlanceRamp;
  auto ramp = [r](double x) { return 0.5 * x - r / (2.0 * M_PI) * std::sin(M_PI * x / r); };
  const double total = 1.0 - r;
  tau = std::clamp(tau, 0.0, 1.0);
  if (tau <= r) return ramp(tau) / total;
  if (tau <= 1.0 - r) return (0.5 * r + (tau - r)) / total;
  return (total - ramp(1.0 - tau)) / total;
}

double GlanceYaw(const Glance& g, double t) {
  const double tau = t - g.start_s;
  if (tau <= 0.0 || tau >= g.rise_s + g.hold_s + g.return_s) return 0.0;
  const double a = g.amplitude_deg * kDeg;
  if (tau < g.rise_s) return a * TurnProfile(tau / g.rise_s);
  if (tau < g.rise_s + g.hold_s) return a;
  return a * (1.0 - TurnProfile((tau - g.rise_s - g.hold_s) / g.return_s));
}

// 1 around a glance (with 0.3 s soft margins), 0 away from it.
double GlanceEnvelope(const Glance& g, double t) {
  const double end = g.start_s + g.rise_s + g.hold_s + g.return_s;
  if (t < g.start_s) return SmoothStep01(1.0 - (g.start_s - t) / 0.3);
  if (t > end) return SmoothStep01(1.0 - (t - end) / 0.3);
  return 1.0;
}

// Camera rotation for a head with yaw (about world z, 0 = looking along +x),
// pitch (positive looks down) and roll (about the optical axis).
Eigen::Matrix3d HeadRotation(double yaw, double pitch_down, double roll) {
  Eigen::Matrix3d level;  // columns: camera x (right), y (down), z (forward) at yaw 0
  level.col(0) = Eigen::Vector3d(0.0, -1.0, 0.0);
  level.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);
  level.col(2) = Eigen::Vector3d(1.0, 0.0, 0.0);
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * level *
         Eigen::AngleAxisd(-pitch_down, Eigen::Vector3d::UnitX()).toRotationMatrix() *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// Camera rotation looking along `direction` with a level horizon.
Eigen::Matrix3d LookAt(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d z = direction.normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

// 1 on a stair flight, falling to 0 within 1.2 m of it.
double StairsProximity(const WalkRoute& route, double s) {
  double h = 0.0;
  for (const StairFlight& f : route.flights) {
    const double d = std::max({f.s_begin - s, s - f.s_end, 0.0});
    h = std::max(h, 1.0 - SmoothStep01(d / 1.2));
  }
  return h;
}

struct FixationWindow {
  double start_s, end_s;
};

double FixationWeight(const Fixation& f, double t) {
  if (t < f.start_s) return SmoothStep01(1.0 - (f.start_s - t) / 0.35);
  if (t > f.end_s) return SmoothStep01(1.0 - (t - f.end_s) / 0.45);
  return 1.0;
}

}  // namespace

const char* ActivityName(Activity activity) {
  switch (activity) {
    case Activity::kTransit:
      return "transit";
    case Activity::kStationary:
      return "stationary";
    case Activity::kStairs:
      return "stairs";
  }
  return "unknown";
}

bool HeadMotionOptions::Check(std::string* why) const {
  auto fail = [&](const char* message) {
    if (why) *why = message;
    return false;
  };
  if (!(fps >= 1.0 && fps <= 1000.0)) return fail("fps must be in [1, 1000]");
  if (num_frames < 1 || num_frames > 10000000) return fail("num_frames must be in [1, 1e7]");
  if (!(sample_rate_hz >= 4.0 * fps)) return fail("sample_rate_hz must be at least 4 x fps");
  if (!(eye_height_m > 0.5 && eye_height_m < 3.0))
    return fail("eye_height_m must be in (0.5, 3) m");
  if (!(walk_speed_min > 0.1 && walk_speed_min <= walk_speed_max))
    return fail("bad walking speed range");
  if (!(step_frequency_min > 0.5 && step_frequency_min <= step_frequency_max)) {
    return fail("bad step frequency range");
  }
  if (!(stairs_step_frequency > 0.5)) return fail("stairs_step_frequency must exceed 0.5 Hz");
  if (!(bob_min_m >= 0.0 && bob_min_m <= bob_max_m)) return fail("bad bob range");
  if (!(sway_min_m >= 0.0 && sway_min_m <= sway_max_m)) return fail("bad sway range");
  if (!(sweep_span_min_deg >= 0.0 && sweep_span_min_deg <= sweep_span_max_deg))
    return fail("bad sweep span range");
  if (!(sweep_frequency_min > 0.0 && sweep_frequency_min <= sweep_frequency_max)) {
    return fail("bad sweep frequency range");
  }
  if (glance_rate_hz < 0.0) return fail("glance_rate_hz must be non-negative");
  if (!(glance_min_deg > 0.0 && glance_min_deg <= glance_max_deg))
    return fail("bad glance amplitude range");
  if (!(glance_peak_min_deg_s > 0.0 && glance_peak_min_deg_s <= glance_peak_max_deg_s)) {
    return fail("bad glance peak speed range");
  }
  if (!(glance_max_rise_s > 0.05)) return fail("glance_max_rise_s must exceed 0.05 s");
  if (glance_min_deg / ((1.0 - kGlanceRamp) * glance_max_rise_s) > glance_peak_max_deg_s) {
    return fail(
        "the smallest glance cannot turn within glance_max_rise_s below the peak speed limit");
  }
  if (!(standing_speed_m_s >= 0.0 && standing_speed_m_s < walk_speed_min))
    return fail("standing_speed_m_s must be in [0, walk_speed_min)");
  if (!(fixation_min_s > 0.0 && fixation_min_s <= fixation_max_s))
    return fail("bad fixation duration range");
  if (fixation_tremor_deg < 0.0) return fail("fixation_tremor_deg must be non-negative");
  return true;
}

HeadTrajectory::Sample HeadTrajectory::Interpolate(double time_s) const {
  const double f = std::clamp(time_s * rate_, 0.0, static_cast<double>(samples_.size() - 1));
  const size_t i0 = std::min(static_cast<size_t>(f), samples_.size() - 2);
  const double w = f - static_cast<double>(i0);
  const Sample& a = samples_[i0];
  const Sample& b = samples_[i0 + 1];
  Sample out;
  out.s = Lerp(a.s, b.s, w);
  out.speed = Lerp(a.speed, b.speed, w);
  out.heading = Lerp(a.heading, b.heading, w);
  out.neck_in_world = a.neck_in_world + w * (b.neck_in_world - a.neck_in_world);
  out.yaw = Lerp(a.yaw, b.yaw, w);
  out.pitch_down = Lerp(a.pitch_down, b.pitch_down, w);
  out.roll = Lerp(a.roll, b.roll, w);
  out.activity = w < 0.5 ? a.activity : b.activity;
  return out;
}

SE3d HeadTrajectory::FreeHeadPose(const Sample& sample) const {
  const Eigen::Matrix3d rotation = HeadRotation(sample.yaw, sample.pitch_down, sample.roll);
  return SE3d(Eigen::Quaterniond(rotation), sample.neck_in_world + rotation * kNeckToCamInCam);
}

SE3d HeadTrajectory::PoseWithFixations(const Sample& sample, double time_s) const {
  SE3d pose = FreeHeadPose(sample);
  for (const Fixation& f : fixations_) {
    const double w = FixationWeight(f, time_s);
    if (w <= 0.0) continue;
    // The camera position depends on the head rotation through the neck
    // offset; a few fixed-point steps put the optical axis on the target.
    Eigen::Vector3d cam = pose.translation();
    Eigen::Matrix3d look = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 4; ++i) {
      look = LookAt(f.target_in_world - cam);
      cam = sample.neck_in_world + look * kNeckToCamInCam;
    }
    const double phase = 2.0 * M_PI * HashToUnit(HashCombine(seed_, static_cast<uint64_t>(f.id)));
    const double ax = tremor_rad_ * std::sin(2.0 * M_PI * 3.1 * time_s + phase);
    const double ay = tremor_rad_ * std::sin(2.0 * M_PI * 2.3 * time_s + 2.0 * phase);
    look = look * Eigen::AngleAxisd(ax, Eigen::Vector3d::UnitX()).toRotationMatrix() *
           Eigen::AngleAxisd(ay, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const SO3d rotation(pose.rotation().quaternion().slerp(w, Eigen::Quaterniond(look)));
    pose = SE3d(rotation, sample.neck_in_world + rotation * kNeckToCamInCam);
    break;  // fixations are at least 1.5 s apart, so at most one is active
  }
  return pose;
}

SE3d HeadTrajectory::WorldFromCamAt(double time_s) const {
  return PoseWithFixations(Interpolate(time_s), time_s);
}

Activity HeadTrajectory::ActivityAt(double time_s) const {
  return static_cast<Activity>(Interpolate(time_s).activity);
}
double HeadTrajectory::BodyHeadingAt(double time_s) const { return Interpolate(time_s).heading; }
double HeadTrajectory::BodySpeedAt(double time_s) const { return Interpolate(time_s).speed; }

StatusOr<HeadTrajectory> GenerateHeadMotion(const World& world, const std::vector<Episode>& plan,
                                            const HeadMotionOptions& options) {
  std::string why;
  if (!options.Check(&why)) return InvalidArgumentError("head motion: " + why);
  for (size_t i = 0; i + 1 < plan.size(); ++i) {
    if (plan[i].activity == Activity::kStairs && plan[i + 1].activity == Activity::kStationary) {
      return InvalidArgumentError(
          "head motion: a stationary episode cannot directly follow stairs");
    }
  }
  for (const Episode& e : plan) {
    if (e.activity != Activity::kStairs && !(e.duration_s > 0.0)) {
      return InvalidArgumentError("head motion: episode durations must be positive");
    }
    if (e.fixations < 0) return InvalidArgumentError("head motion: negative fixation count");
  }
  const WalkRoute& route = world.route;
  const double path_length = route.path.length();
  if (!(path_length > 1.0)) return InvalidArgumentError("head motion: the world has no route");

  HeadTrajectory traj;
  traj.fps_ = options.fps;
  traj.num_frames_ = options.num_frames;
  traj.rate_ = options.sample_rate_hz;
  traj.seed_ = options.seed;
  traj.tremor_rad_ = options.fixation_tremor_deg * kDeg;
  Rng root(options.seed);
  Rng body_rng(root.Fork()), sweep_rng(root.Fork()), glance_rng(root.Fork()),
      fixation_rng(root.Fork()), noise_rng(root.Fork());

  const double dt = 1.0 / options.sample_rate_hz;
  const double duration = options.num_frames / options.fps + 1.0;  // margin for the shutter
  const size_t n = static_cast<size_t>(std::ceil(duration * options.sample_rate_hz)) + 2;
  traj.samples_.resize(n);
  std::vector<double> step_phase(n), bob_weight(n), stairs_near(n);

  // ---- Pass A: the body along the route, episode by episode. ----
  struct Gait {
    double speed, step_frequency, bob, sway;
  };
  auto draw_gait = [&]() {
    return Gait{body_rng.Uniform(options.walk_speed_min, options.walk_speed_max),
                body_rng.Uniform(options.step_frequency_min, options.step_frequency_max),
                body_rng.Uniform(options.bob_min_m, options.bob_max_m),
                body_rng.Uniform(options.sway_min_m, options.sway_max_m)};
  };
  auto plan_at = [&](size_t index) {
    if (plan.empty()) return Episode{Activity::kTransit, 1e9, 0};
    return plan[index % plan.size()];
  };
  const double stairs_speed = 0.28 * options.stairs_step_frequency;
  const Wander sway_x = MakeWander(&body_rng, 0.008, 0.1, 0.3);
  const Wander sway_y = MakeWander(&body_rng, 0.008, 0.1, 0.3);
  size_t episode_index = 0;
  Episode episode = plan_at(0);
  Episode previous{Activity::kTransit, 0.0, 0};
  double episode_start = 0.0;
  Gait gait = draw_gait(), previous_gait = gait;
  int stairs_target = -1;  // flight an ongoing stairs episode walks to
  auto start_stairs = [&](double s) {
    stairs_target = -1;
    for (size_t f = 0; f < route.flights.size(); ++f) {
      if (route.flights[f].s_end > s + 0.5) {
        stairs_target = static_cast<int>(f);
        break;
      }
    }
    if (stairs_target < 0) {
      EGO_LOG(kWarning) << "synth: no stair flight ahead; the stairs episode walks on";
    }
  };
  if (episode.activity == Activity::kStairs) start_stairs(0.0);
  double s = 0.0, phase = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const double t = k * dt;
    const double elapsed = t - episode_start;
    bool done = false;
    if (episode.activity == Activity::kStairs) {
      done = stairs_target >= 0 ? s > route.flights[static_cast<size_t>(stairs_target)].s_end + 0.5
                                : elapsed >= 10.0;
    } else {
      done = elapsed >= episode.duration_s;
    }
    if (done) {
      Episode executed = episode;
      executed.duration_s = elapsed;
      traj.executed_.push_back(executed);
      previous = episode;
      previous_gait = gait;
      episode = plan_at(++episode_index);
      episode_start = t;
      gait = draw_gait();
      if (episode.activity == Activity::kStairs) start_stairs(s);
    }
    const double e = t - episode_start;
    const Episode next = plan_at(episode_index + 1);
    double go = 1.0;  // 0 standing, 1 walking
    if (episode.activity == Activity::kStationary) {
      go = 0.0;
    } else {
      if (previous.activity == Activity::kStationary) go *= SmoothStep01(e / 1.5);
      if (episode.activity == Activity::kTransit && next.activity == Activity::kStationary) {
        go *= SmoothStep01((episode.duration_s - e) / 1.5);
      }
    }
    const double blend = SmoothStep01(e / 2.0);
    const double nominal = Lerp(previous_gait.speed, gait.speed, blend);
    const double step_frequency = Lerp(previous_gait.step_frequency, gait.step_frequency, blend);
    const double h = StairsProximity(route, s);
    const double end_factor = SmoothStep01((path_length - s) / 4.0);
    const double speed = go * Lerp(nominal, stairs_speed, h) * end_factor;
    const double step_length = Lerp(nominal / step_frequency, 0.28, h);

    HeadTrajectory::Sample& out = traj.samples_[k];
    out.s = s;
    out.speed = speed;
    out.heading = route.path.HeadingAt(s);
    const bool standing = episode.activity == Activity::kStationary;
    out.activity = static_cast<int>(standing            ? Activity::kStationary
                                    : route.FlightAt(s) ? Activity::kStairs
                                                        : Activity::kTransit);
    step_phase[k] = phase;
    bob_weight[k] = SmoothStep01(speed / 0.6);
    stairs_near[k] = h;
    const double bob = Lerp(previous_gait.bob, gait.bob, blend);
    const double sway = Lerp(previous_gait.sway, gait.sway, blend);
    const Eigen::Vector2d xy = route.path.PositionAt(s);
    const Eigen::Vector2d left(-std::sin(out.heading), std::cos(out.heading));
    const Eigen::Vector2d lateral = left * (0.5 * sway * std::sin(M_PI * phase) * bob_weight[k]) +
                                    Eigen::Vector2d(sway_x.Eval(t), sway_y.Eval(t));
    const double z = route.GroundHeightAt(s) + options.eye_height_m + kNeckToCamInCam.y() -
                     0.5 * bob * std::cos(2.0 * M_PI * phase) * bob_weight[k];
    out.neck_in_world = Eigen::Vector3d(xy.x() + lateral.x(), xy.y() + lateral.y(), z);
    s = std::min(s + speed * dt, path_length);
    phase += speed / step_length * dt;
  }
  if (s >= path_length - 0.5) {
    EGO_LOG(kWarning) << "synth: the walker reached the end of the route";
  }
  {
    Episode executed = episode;
    executed.duration_s = duration - episode_start;
    traj.executed_.push_back(executed);
  }

  // ---- Fixation times inside their episodes, at least 1.5 s apart. ----
  std::vector<FixationWindow> windows;
  double episode_begin = 0.0;
  const double video_end = options.num_frames / options.fps;
  for (const Episode& e : traj.executed_) {
    const double episode_end = std::min(episode_begin + e.duration_s, video_end);
    for (int j = 0; j < e.fixations; ++j) {
      for (int attempt = 0; attempt < 20; ++attempt) {
        const double length = fixation_rng.Uniform(options.fixation_min_s, options.fixation_max_s);
        const double lo = episode_begin + 0.8, hi = episode_end - length - 0.8;
        if (hi <= lo) break;
        const double start = fixation_rng.Uniform(lo, hi);
        bool clear = true;
        for (const FixationWindow& w : windows) {
          if (start < w.end_s + 1.5 && start + length > w.start_s - 1.5) clear = false;
        }
        if (clear) {
          windows.push_back({start, start + length});
          break;
        }
      }
    }
    episode_begin += e.duration_s;
  }
  std::sort(windows.begin(), windows.end(),
            [](const FixationWindow& a, const FixationWindow& b) { return a.start_s < b.start_s; });

  // ---- Glances during transit, away from fixations, flights and stops. ----
  auto free_of_fixations = [&](double a, double b) {
    for (const FixationWindow& w : windows) {
      if (a < w.end_s + 1.5 && b > w.start_s - 1.5) return false;
    }
    return true;
  };
  auto transit_between = [&](double a, double b) {
    for (double t = std::max(a, 0.0); t <= b; t += 0.1) {
      const size_t k = std::min(static_cast<size_t>(t * options.sample_rate_hz), n - 1);
      if (traj.samples_[k].activity != static_cast<int>(Activity::kTransit) ||
          stairs_near[k] > 0.0 || traj.samples_[k].speed < 0.9) {
        return false;
      }
    }
    return true;
  };
  if (options.glance_rate_hz > 0.0) {
    double t = 1.0 - std::log(1.0 - glance_rng.Uniform()) / options.glance_rate_hz;
    while (t < video_end - 2.0) {
      Glance g;
      g.amplitude_deg = glance_rng.Uniform(options.glance_min_deg, options.glance_max_deg);
      const double min_rate = (1.0 - kGlanceRamp) * options.glance_max_rise_s;
      g.amplitude_deg = std::min(g.amplitude_deg, options.glance_peak_max_deg_s * min_rate - 0.5);
      const double peak_lo =
          std::max(options.glance_peak_min_deg_s, g.amplitude_deg / min_rate + 0.5);
      g.peak_speed_deg_s =
          glance_rng.Uniform(peak_lo, std::max(peak_lo, options.glance_peak_max_deg_s));
      g.rise_s = g.amplitude_deg / ((1.0 - kGlanceRamp) * g.peak_speed_deg_s);
      g.hold_s = glance_rng.Uniform(0.15, 0.45);
      g.return_s = glance_rng.Uniform(0.6, 1.0);
      g.amplitude_deg *= glance_rng.Sign();
      g.start_s = t;
      const double end = t + g.rise_s + g.hold_s + g.return_s;
      if (free_of_fixations(t, end) && transit_between(t - 0.5, end + 0.5))
        traj.glances_.push_back(g);
      t = end + 1.0 - std::log(1.0 - glance_rng.Uniform()) / options.glance_rate_hz;
    }
  }

  // ---- Pass B: head angles. ----
  const Wander pitch_wander = MakeWander(&noise_rng, options.pitch_noise_deg * kDeg, 0.08, 0.7);
  const Wander roll_wander = MakeWander(&noise_rng, options.roll_noise_deg * kDeg, 0.08, 0.7);
  auto draw_sweep = [&](int activity, double* span, double* frequency) {
    if (activity == static_cast<int>(Activity::kStationary)) {
      *span =
          sweep_rng.Uniform(std::max(options.sweep_span_min_deg, 0.6 * options.sweep_span_max_deg),
                            options.sweep_span_max_deg);
      *frequency = sweep_rng.Uniform(
          options.sweep_frequency_min,
          std::max(options.sweep_frequency_min, 0.5 * options.sweep_frequency_max));
    } else if (activity == static_cast<int>(Activity::kStairs)) {
      *span = sweep_rng.Uniform(options.sweep_span_min_deg,
                                Lerp(options.sweep_span_min_deg, options.sweep_span_max_deg, 0.3));
      *frequency = sweep_rng.Uniform(options.sweep_frequency_min, options.sweep_frequency_max);
    } else {
      *span = sweep_rng.Uniform(options.sweep_span_min_deg, options.sweep_span_max_deg);
      *frequency = sweep_rng.Uniform(std::min(0.2, options.sweep_frequency_max),
                                     options.sweep_frequency_max);
    }
  };
  double span_a, freq_a, span_b, freq_b;
  draw_sweep(traj.samples_[0].activity, &span_a, &freq_a);
  draw_sweep(traj.samples_[0].activity, &span_b, &freq_b);
  double cycle = 0.0;
  size_t next_glance = 0;
  for (size_t k = 0; k < n; ++k) {
    const double t = k * dt;
    HeadTrajectory::Sample& out = traj.samples_[k];
    const double c = SmoothStep01(cycle);
    const double span = Lerp(span_a, span_b, c) * kDeg;
    double glance_yaw = 0.0, envelope = 0.0;
    while (next_glance < traj.glances_.size() &&
           traj.glances_[next_glance].start_s + traj.glances_[next_glance].rise_s +
                   traj.glances_[next_glance].hold_s + traj.glances_[next_glance].return_s + 0.3 <
               t) {
      ++next_glance;
    }
    for (size_t g = next_glance; g < traj.glances_.size() && traj.glances_[g].start_s - 0.3 <= t;
         ++g) {
      glance_yaw += GlanceYaw(traj.glances_[g], t);
      envelope = std::max(envelope, GlanceEnvelope(traj.glances_[g], t));
    }
    const double sweep = 0.5 * span * std::sin(2.0 * M_PI * cycle) * (1.0 - 0.85 * envelope);
    out.yaw = out.heading + sweep + glance_yaw;
    const double moving = std::clamp(out.speed / 1.0, 0.0, 1.0);
    out.pitch_down = (3.0 + 5.0 * moving + 14.0 * stairs_near[k]) * kDeg + pitch_wander.Eval(t) +
                     0.6 * kDeg * std::cos(2.0 * M_PI * step_phase[k]) * bob_weight[k];
    out.roll = roll_wander.Eval(t) + 0.8 * kDeg * std::sin(M_PI * step_phase[k]) * bob_weight[k];
    cycle += Lerp(freq_a, freq_b, c) * dt;
    if (cycle >= 1.0) {
      cycle -= 1.0;
      span_a = span_b;
      freq_a = freq_b;
      draw_sweep(out.activity, &span_b, &freq_b);
    }
  }

  // ---- Fixation targets: a visible surface point ahead, seen throughout. ----
  for (const FixationWindow& w : windows) {
    const double t0 = w.start_s;
    const HeadTrajectory::Sample at_start = traj.Interpolate(t0);
    const Eigen::Vector3d eye = traj.FreeHeadPose(at_start).translation();
    bool placed = false;
    for (int attempt = 0; attempt < 40 && !placed; ++attempt) {
      const double yaw = at_start.heading + fixation_rng.Uniform(-40.0, 40.0) * kDeg;
      const double pitch = fixation_rng.Uniform(3.0, 20.0) * kDeg;
      const Eigen::Vector3d dir(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch),
                                -std::sin(pitch));
      Hit hit;
      if (!world.scene.Intersect({eye, dir}, 30.0, &hit) || hit.distance < 2.5 ||
          hit.distance > 15.0) {
        continue;
      }
      const Eigen::Vector3d target = eye + hit.distance * dir;
      bool visible = true;
      for (int j = 0; j <= 10 && visible; ++j) {
        const double t = Lerp(t0 - 0.35, w.end_s, j / 10.0);
        const HeadTrajectory::Sample sample = traj.Interpolate(t);
        const Eigen::Vector3d cam = traj.FreeHeadPose(sample).translation();
        const Eigen::Vector3d to_target = target - cam;
        const double distance = to_target.norm();
        const double bearing = std::atan2(to_target.y(), to_target.x()) - sample.heading;
        const double off_axis = std::abs(std::remainder(bearing, 2.0 * M_PI));
        Hit blocker;
        const bool blocked =
            world.scene.Intersect({cam, to_target / distance}, distance - 0.05, &blocker);
        visible = distance > 1.2 && off_axis < 75.0 * kDeg && !blocked;
      }
      if (!visible) continue;
      Fixation f;
      f.id = static_cast<int>(traj.fixations_.size());
      f.start_s = w.start_s;
      f.end_s = w.end_s;
      f.start_frame = static_cast<int>(std::ceil(w.start_s * options.fps - 1e-9));
      f.end_frame = std::min(options.num_frames - 1,
                             static_cast<int>(std::floor(w.end_s * options.fps + 1e-9)));
      f.target_in_world = target;
      traj.fixations_.push_back(f);
      placed = true;
    }
    if (!placed) {
      EGO_LOG(kDebug) << "synth: no visible fixation target at t=" << t0 << " s; skipped";
    }
  }

  traj.labels_.resize(static_cast<size_t>(options.num_frames));
  for (int i = 0; i < options.num_frames; ++i) {
    FrameLabel& label = traj.labels_[static_cast<size_t>(i)];
    const HeadTrajectory::Sample body = traj.Interpolate(traj.FrameTime(i));
    label.activity = body.speed < options.standing_speed_m_s ? Activity::kStationary
                                                             : static_cast<Activity>(body.activity);
    for (const Fixation& f : traj.fixations_) {
      if (i >= f.start_frame && i <= f.end_frame) label.fixation_id = f.id;
    }
  }
  return traj;
}

}  // namespace ego::synth
