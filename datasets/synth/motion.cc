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

Status HeadMotionOptions::Validate() const {
  if (!(fps >= 1.0 && fps <= 1000.0)) return InvalidArgumentError("fps must be in [1, 1000]");
  if (num_frames < 1 || num_frames > 10000000)
    return InvalidArgumentError("num_frames must be in [1, 1e7]");
  if (!(sample_rate_hz >= 4.0 * fps))
    return InvalidArgumentError("sample_rate_hz must be at least 4 x fps");
  if (!(eye_height_m > 0.5 && eye_height_m < 3.0))
    return InvalidArgumentError("eye_height_m must be in (0.5, 3) m");
  if (!(walk_speed_min > 0.1 && walk_speed_min <= walk_speed_max))
    return InvalidArgumentError("bad walking speed range");
  if (!(step_frequency_min > 0.5 && step_frequency_min <= step_frequency_max)) {
    return InvalidArgumentError("bad step frequency range");
  }
  if (!(stairs_step_frequency > 0.5))
    return InvalidArgumentError("stairs_step_frequency must exceed 0.5 Hz");
  if (!(bob_min_m >= 0.0 && bob_min_m <= bob_max_m)) return InvalidArgumentError("bad bob range");
  if (!(sway_min_m >= 0.0 && sway_min_m <= sway_max_m))
    return InvalidArgumentError("bad sway range");
  if (!(sweep_span_min_deg >= 0.0 && sweep_span_min_deg <= sweep_span_max_deg))
    return InvalidArgumentError("bad sweep span range");
  if (!(sweep_frequency_min > 0.0 && sweep_frequency_min <= sweep_frequency_max)) {
    return InvalidArgumentError("bad sweep frequency range");
  }
  if (glance_rate_hz < 0.0) return InvalidArgumentError("glance_rate_hz must be non-negative");
  if (!(glance_min_deg > 0.0 && glance_min_deg <= glance_max_deg))
    return InvalidArgumentError("bad glance amplitude range");
  if (!(glance_peak_min_deg_s > 0.0 && glance_peak_min_deg_s <= glance_peak_max_deg_s)) {
    return InvalidArgumentError("bad glance peak speed range");
  }
  if (!(glance_max_rise_s > 0.05))
    return InvalidArgumentError("glance_max_rise_s must exceed 0.05 s");
  if (glance_min_deg / ((1.0 - kGlanceRamp) * glance_max_rise_s) > glance_peak_max_deg_s) {
    return InvalidArgumentError(
        "the smallest glance cannot turn within glance_max_rise_s below the peak speed limit");
  }
  if (!(standing_speed_m_s >= 0.0 && standing_speed_m_s < walk_speed_min))
    return InvalidArgumentError("standing_speed_m_s must be in [0, walk_speed_min)");
  if (!(fixation_min_s > 0.0 && fixation_min_s <= fixation_max_s))
    return InvalidArgumentError("bad fixation duration range");
  if (fixation_tremor_deg < 0.0)
    return InvalidArgumentError("fixation_tremor_deg must be non-negative");
  return Status::Ok();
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

namespace {

Status ValidatePlan(const std::vector<Episode>& plan) {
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
  return Status::Ok();
}

}  // namespace

// The steps of GenerateHeadMotion in the order they run: the body along the
// route (pass A), fixation windows, glances, head angles (pass B), fixation
// targets, labels. Each step draws from its own random stream, forked from
// the seed in a fixed order, so that adding draws to one step does not
// shift the numbers of another.
class HeadMotionBuilder {
 public:
  HeadMotionBuilder(const World& world, const std::vector<Episode>& plan,
                    const HeadMotionOptions& options);

  HeadTrajectory Build();

 private:
  struct Gait {
    double speed, step_frequency, bob, sway;
  };
  // Pass A's per-sample rates: how far the body moves and how fast it steps.
  struct BodyStep {
    double speed, step_length;
  };

  Gait DrawGait();
  Episode PlanAt(size_t index) const;
  void StartStairs(double s);
  // Ends the current episode when it is over at time t and route position s.
  void AdvanceEpisode(double t, double s);
  // 0 standing, 1 walking, ramping at the ends of walks that stop or start.
  double Go(double e) const;
  BodyStep BodyAt(size_t k, double t, double s, double phase, const Wander& sway_x,
                  const Wander& sway_y);
  void WalkBody();

  void PlaceFixationWindows();
  bool FreeOfFixations(double a, double b) const;
  bool TransitBetween(double a, double b) const;
  Glance DrawGlance(double t);
  void PlaceGlances();

  void DrawSweep(int activity, double* span, double* frequency);
  // Sum of the glances' yaw at time t and their largest envelope; skips
  // past glances with *next_glance.
  void GlancesAt(double t, size_t* next_glance, double* glance_yaw, double* envelope) const;
  void TurnHead();

  bool VisibleThroughout(const Eigen::Vector3d& target, double t0, double end_s) const;
  void PlaceFixationTarget(const FixationWindow& window);
  void LabelFrames();

  const World& world_;
  const WalkRoute& route_;
  const std::vector<Episode>& plan_;
  const HeadMotionOptions& options_;
  const double path_length_;
  const double dt_;
  const double duration_;  // the frames' span and a margin for the shutter
  const double video_end_;
  const size_t n_;
  HeadTrajectory traj_;
  Rng root_;
  Rng body_rng_, sweep_rng_, glance_rng_, fixation_rng_, noise_rng_;
  // Per sample, from pass A for pass B.
  std::vector<double> step_phase_, bob_weight_, stairs_near_;
  std::vector<FixationWindow> windows_;

  // Pass A's episode state.
  size_t episode_index_ = 0;
  Episode episode_;
  Episode previous_{Activity::kTransit, 0.0, 0};
  double episode_start_ = 0.0;
  Gait gait_{}, previous_gait_{};
  int stairs_target_ = -1;  // flight an ongoing stairs episode walks to
};

HeadMotionBuilder::HeadMotionBuilder(const World& world, const std::vector<Episode>& plan,
                                     const HeadMotionOptions& options)
    : world_(world),
      route_(world.route),
      plan_(plan),
      options_(options),
      path_length_(world.route.path.length()),
      dt_(1.0 / options.sample_rate_hz),
      duration_(options.num_frames / options.fps + 1.0),
      video_end_(options.num_frames / options.fps),
      n_(static_cast<size_t>(std::ceil(duration_ * options.sample_rate_hz)) + 2),
      root_(options.seed),
      body_rng_(root_.Fork()),
      sweep_rng_(root_.Fork()),
      glance_rng_(root_.Fork()),
      fixation_rng_(root_.Fork()),
      noise_rng_(root_.Fork()),
      step_phase_(n_),
      bob_weight_(n_),
      stairs_near_(n_) {
  traj_.fps_ = options.fps;
  traj_.num_frames_ = options.num_frames;
  traj_.rate_ = options.sample_rate_hz;
  traj_.seed_ = options.seed;
  traj_.tremor_rad_ = options.fixation_tremor_deg * kDeg;
  traj_.samples_.resize(n_);
}

HeadTrajectory HeadMotionBuilder::Build() {
  WalkBody();
  PlaceFixationWindows();
  PlaceGlances();
  TurnHead();
  for (const FixationWindow& w : windows_) PlaceFixationTarget(w);
  LabelFrames();
  return std::move(traj_);
}

// ---- Pass A: the body along the route, episode by episode. ----

HeadMotionBuilder::Gait HeadMotionBuilder::DrawGait() {
  return Gait{body_rng_.Uniform(options_.walk_speed_min, options_.walk_speed_max),
              body_rng_.Uniform(options_.step_frequency_min, options_.step_frequency_max),
              body_rng_.Uniform(options_.bob_min_m, options_.bob_max_m),
              body_rng_.Uniform(options_.sway_min_m, options_.sway_max_m)};
}

Episode HeadMotionBuilder::PlanAt(size_t index) const {
  if (plan_.empty()) return Episode{Activity::kTransit, 1e9, 0};
  return plan_[index % plan_.size()];
}

void HeadMotionBuilder::StartStairs(double s) {
  stairs_target_ = -1;
  for (size_t f = 0; f < route_.flights.size(); ++f) {
    if (route_.flights[f].s_end > s + 0.5) {
      stairs_target_ = static_cast<int>(f);
      break;
    }
  }
  if (stairs_target_ < 0) {
    EGO_LOG(kWarning) << "synth: no stair flight ahead; the stairs episode walks on";
  }
}

void HeadMotionBuilder::AdvanceEpisode(double t, double s) {
  const double elapsed = t - episode_start_;
  bool done = false;
  if (episode_.activity == Activity::kStairs) {
    done = stairs_target_ >= 0 ? s > route_.flights[static_cast<size_t>(stairs_target_)].s_end + 0.5
                               : elapsed >= 10.0;
  } else {
    done = elapsed >= episode_.duration_s;
  }
  if (!done) return;
  Episode executed = episode_;
  executed.duration_s = elapsed;
  traj_.executed_.push_back(executed);
  previous_ = episode_;
  previous_gait_ = gait_;
  episode_ = PlanAt(++episode_index_);
  episode_start_ = t;
  gait_ = DrawGait();
  if (episode_.activity == Activity::kStairs) StartStairs(s);
}

double HeadMotionBuilder::Go(double e) const {
  const Episode next = PlanAt(episode_index_ + 1);
  double go = 1.0;
  if (episode_.activity == Activity::kStationary) {
    go = 0.0;
  } else {
    if (previous_.activity == Activity::kStationary) go *= SmoothStep01(e / 1.5);
    if (episode_.activity == Activity::kTransit && next.activity == Activity::kStationary) {
      go *= SmoothStep01((episode_.duration_s - e) / 1.5);
    }
  }
  return go;
}

HeadMotionBuilder::BodyStep HeadMotionBuilder::BodyAt(size_t k, double t, double s, double phase,
                                                      const Wander& sway_x, const Wander& sway_y) {
  const double stairs_speed = 0.28 * options_.stairs_step_frequency;
  const double e = t - episode_start_;
  const double go = Go(e);
  const double blend = SmoothStep01(e / 2.0);
  const double nominal = Lerp(previous_gait_.speed, gait_.speed, blend);
  const double step_frequency = Lerp(previous_gait_.step_frequency, gait_.step_frequency, blend);
  const double h = StairsProximity(route_, s);
  const double end_factor = SmoothStep01((path_length_ - s) / 4.0);
  const double speed = go * Lerp(nominal, stairs_speed, h) * end_factor;
  const double step_length = Lerp(nominal / step_frequency, 0.28, h);

  HeadTrajectory::Sample& out = traj_.samples_[k];
  out.s = s;
  out.speed = speed;
  out.heading = route_.path.HeadingAt(s);
  const bool standing = episode_.activity == Activity::kStationary;
  out.activity = static_cast<int>(standing             ? Activity::kStationary
                                  : route_.FlightAt(s) ? Activity::kStairs
                                                       : Activity::kTransit);
  step_phase_[k] = phase;
  bob_weight_[k] = SmoothStep01(speed / 0.6);
  stairs_near_[k] = h;
  const double bob = Lerp(previous_gait_.bob, gait_.bob, blend);
  const double sway = Lerp(previous_gait_.sway, gait_.sway, blend);
  const Eigen::Vector2d xy = route_.path.PositionAt(s);
  const Eigen::Vector2d left(-std::sin(out.heading), std::cos(out.heading));
  const Eigen::Vector2d lateral = left * (0.5 * sway * std::sin(M_PI * phase) * bob_weight_[k]) +
                                  Eigen::Vector2d(sway_x.Eval(t), sway_y.Eval(t));
  const double z = route_.GroundHeightAt(s) + options_.eye_height_m + kNeckToCamInCam.y() -
                   0.5 * bob * std::cos(2.0 * M_PI * phase) * bob_weight_[k];
  out.neck_in_world = Eigen::Vector3d(xy.x() + lateral.x(), xy.y() + lateral.y(), z);
  return {speed, step_length};
}

void HeadMotionBuilder::WalkBody() {
  const Wander sway_x = MakeWander(&body_rng_, 0.008, 0.1, 0.3);
  const Wander sway_y = MakeWander(&body_rng_, 0.008, 0.1, 0.3);
  episode_ = PlanAt(0);
  gait_ = DrawGait();
  previous_gait_ = gait_;
  if (episode_.activity == Activity::kStairs) StartStairs(0.0);
  double s = 0.0, phase = 0.0;
  for (size_t k = 0; k < n_; ++k) {
    const double t = k * dt_;
    AdvanceEpisode(t, s);
    const BodyStep step = BodyAt(k, t, s, phase, sway_x, sway_y);
    s = std::min(s + step.speed * dt_, path_length_);
    phase += step.speed / step.step_length * dt_;
  }
  if (s >= path_length_ - 0.5) {
    EGO_LOG(kWarning) << "synth: the walker reached the end of the route";
  }
  Episode executed = episode_;
  executed.duration_s = duration_ - episode_start_;
  traj_.executed_.push_back(executed);
}

// ---- Fixation times inside their episodes, at least 1.5 s apart. ----

void HeadMotionBuilder::PlaceFixationWindows() {
  double episode_begin = 0.0;
  for (const Episode& e : traj_.executed_) {
    const double episode_end = std::min(episode_begin + e.duration_s, video_end_);
    for (int j = 0; j < e.fixations; ++j) {
      for (int attempt = 0; attempt < 20; ++attempt) {
        const double length =
            fixation_rng_.Uniform(options_.fixation_min_s, options_.fixation_max_s);
        const double lo = episode_begin + 0.8, hi = episode_end - length - 0.8;
        if (hi <= lo) break;
        const double start = fixation_rng_.Uniform(lo, hi);
        bool clear = true;
        for (const FixationWindow& w : windows_) {
          if (start < w.end_s + 1.5 && start + length > w.start_s - 1.5) clear = false;
        }
        if (clear) {
          windows_.push_back({start, start + length});
          break;
        }
      }
    }
    episode_begin += e.duration_s;
  }
  std::sort(windows_.begin(), windows_.end(),
            [](const FixationWindow& a, const FixationWindow& b) { return a.start_s < b.start_s; });
}

// ---- Glances during transit, away from fixations, flights and stops. ----

bool HeadMotionBuilder::FreeOfFixations(double a, double b) const {
  for (const FixationWindow& w : windows_) {
    if (a < w.end_s + 1.5 && b > w.start_s - 1.5) return false;
  }
  return true;
}

bool HeadMotionBuilder::TransitBetween(double a, double b) const {
  for (double t = std::max(a, 0.0); t <= b; t += 0.1) {
    const size_t k = std::min(static_cast<size_t>(t * options_.sample_rate_hz), n_ - 1);
    if (traj_.samples_[k].activity != static_cast<int>(Activity::kTransit) ||
        stairs_near_[k] > 0.0 || traj_.samples_[k].speed < 0.9) {
      return false;
    }
  }
  return true;
}

Glance HeadMotionBuilder::DrawGlance(double t) {
  Glance g;
  g.amplitude_deg = glance_rng_.Uniform(options_.glance_min_deg, options_.glance_max_deg);
  const double min_rate = (1.0 - kGlanceRamp) * options_.glance_max_rise_s;
  g.amplitude_deg = std::min(g.amplitude_deg, options_.glance_peak_max_deg_s * min_rate - 0.5);
  const double peak_lo = std::max(options_.glance_peak_min_deg_s, g.amplitude_deg / min_rate + 0.5);
  g.peak_speed_deg_s =
      glance_rng_.Uniform(peak_lo, std::max(peak_lo, options_.glance_peak_max_deg_s));
  g.rise_s = g.amplitude_deg / ((1.0 - kGlanceRamp) * g.peak_speed_deg_s);
  g.hold_s = glance_rng_.Uniform(0.15, 0.45);
  g.return_s = glance_rng_.Uniform(0.6, 1.0);
  g.amplitude_deg *= glance_rng_.Sign();
  g.start_s = t;
  return g;
}

void HeadMotionBuilder::PlaceGlances() {
  if (!(options_.glance_rate_hz > 0.0)) return;
  double t = 1.0 - std::log(1.0 - glance_rng_.Uniform()) / options_.glance_rate_hz;
  while (t < video_end_ - 2.0) {
    const Glance g = DrawGlance(t);
    const double end = t + g.rise_s + g.hold_s + g.return_s;
    if (FreeOfFixations(t, end) && TransitBetween(t - 0.5, end + 0.5)) traj_.glances_.push_back(g);
    t = end + 1.0 - std::log(1.0 - glance_rng_.Uniform()) / options_.glance_rate_hz;
  }
}

// ---- Pass B: head angles. ----

void HeadMotionBuilder::DrawSweep(int activity, double* span, double* frequency) {
  if (activity == static_cast<int>(Activity::kStationary)) {
    *span =
        sweep_rng_.Uniform(std::max(options_.sweep_span_min_deg, 0.6 * options_.sweep_span_max_deg),
                           options_.sweep_span_max_deg);
    *frequency = sweep_rng_.Uniform(
        options_.sweep_frequency_min,
        std::max(options_.sweep_frequency_min, 0.5 * options_.sweep_frequency_max));
  } else if (activity == static_cast<int>(Activity::kStairs)) {
    *span = sweep_rng_.Uniform(options_.sweep_span_min_deg,
                               Lerp(options_.sweep_span_min_deg, options_.sweep_span_max_deg, 0.3));
    *frequency = sweep_rng_.Uniform(options_.sweep_frequency_min, options_.sweep_frequency_max);
  } else {
    *span = sweep_rng_.Uniform(options_.sweep_span_min_deg, options_.sweep_span_max_deg);
    *frequency = sweep_rng_.Uniform(std::min(0.2, options_.sweep_frequency_max),
                                    options_.sweep_frequency_max);
  }
}

void HeadMotionBuilder::GlancesAt(double t, size_t* next_glance, double* glance_yaw,
                                  double* envelope) const {
  const std::vector<Glance>& glances = traj_.glances_;
  while (*next_glance < glances.size() &&
         glances[*next_glance].start_s + glances[*next_glance].rise_s +
                 glances[*next_glance].hold_s + glances[*next_glance].return_s + 0.3 <
             t) {
    ++*next_glance;
  }
  *glance_yaw = 0.0;
  *envelope = 0.0;
  for (size_t g = *next_glance; g < glances.size() && glances[g].start_s - 0.3 <= t; ++g) {
    *glance_yaw += GlanceYaw(glances[g], t);
    *envelope = std::max(*envelope, GlanceEnvelope(glances[g], t));
  }
}

void HeadMotionBuilder::TurnHead() {
  const Wander pitch_wander = MakeWander(&noise_rng_, options_.pitch_noise_deg * kDeg, 0.08, 0.7);
  const Wander roll_wander = MakeWander(&noise_rng_, options_.roll_noise_deg * kDeg, 0.08, 0.7);
  double span_a, freq_a, span_b, freq_b;
  DrawSweep(traj_.samples_[0].activity, &span_a, &freq_a);
  DrawSweep(traj_.samples_[0].activity, &span_b, &freq_b);
  double cycle = 0.0;
  size_t next_glance = 0;
  for (size_t k = 0; k < n_; ++k) {
    const double t = k * dt_;
    HeadTrajectory::Sample& out = traj_.samples_[k];
    const double c = SmoothStep01(cycle);
    const double span = Lerp(span_a, span_b, c) * kDeg;
    double glance_yaw, envelope;
    GlancesAt(t, &next_glance, &glance_yaw, &envelope);
    const double sweep = 0.5 * span * std::sin(2.0 * M_PI * cycle) * (1.0 - 0.85 * envelope);
    out.yaw = out.heading + sweep + glance_yaw;
    const double moving = std::clamp(out.speed / 1.0, 0.0, 1.0);
    out.pitch_down = (3.0 + 5.0 * moving + 14.0 * stairs_near_[k]) * kDeg + pitch_wander.Eval(t) +
                     0.6 * kDeg * std::cos(2.0 * M_PI * step_phase_[k]) * bob_weight_[k];
    out.roll = roll_wander.Eval(t) + 0.8 * kDeg * std::sin(M_PI * step_phase_[k]) * bob_weight_[k];
    cycle += Lerp(freq_a, freq_b, c) * dt_;
    if (cycle >= 1.0) {
      cycle -= 1.0;
      span_a = span_b;
      freq_a = freq_b;
      DrawSweep(out.activity, &span_b, &freq_b);
    }
  }
}

// ---- Fixation targets: a visible surface point ahead, seen throughout. ----

bool HeadMotionBuilder::VisibleThroughout(const Eigen::Vector3d& target, double t0,
                                          double end_s) const {
  for (int j = 0; j <= 10; ++j) {
    const double t = Lerp(t0 - 0.35, end_s, j / 10.0);
    const HeadTrajectory::Sample sample = traj_.Interpolate(t);
    const Eigen::Vector3d cam = traj_.FreeHeadPose(sample).translation();
    const Eigen::Vector3d to_target = target - cam;
    const double distance = to_target.norm();
    const double bearing = std::atan2(to_target.y(), to_target.x()) - sample.heading;
    const double off_axis = std::abs(std::remainder(bearing, 2.0 * M_PI));
    Hit blocker;
    const bool blocked =
        world_.scene.Intersect({cam, to_target / distance}, distance - 0.05, &blocker);
    if (!(distance > 1.2 && off_axis < 75.0 * kDeg && !blocked)) return false;
  }
  return true;
}

void HeadMotionBuilder::PlaceFixationTarget(const FixationWindow& w) {
  const double t0 = w.start_s;
  const HeadTrajectory::Sample at_start = traj_.Interpolate(t0);
  const Eigen::Vector3d eye = traj_.FreeHeadPose(at_start).translation();
  for (int attempt = 0; attempt < 40; ++attempt) {
    const double yaw = at_start.heading + fixation_rng_.Uniform(-40.0, 40.0) * kDeg;
    const double pitch = fixation_rng_.Uniform(3.0, 20.0) * kDeg;
    const Eigen::Vector3d dir(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch),
                              -std::sin(pitch));
    Hit hit;
    if (!world_.scene.Intersect({eye, dir}, 30.0, &hit) || hit.distance < 2.5 ||
        hit.distance > 15.0) {
      continue;
    }
    const Eigen::Vector3d target = eye + hit.distance * dir;
    if (!VisibleThroughout(target, t0, w.end_s)) continue;
    Fixation f;
    f.id = static_cast<int>(traj_.fixations_.size());
    f.start_s = w.start_s;
    f.end_s = w.end_s;
    f.start_frame = static_cast<int>(std::ceil(w.start_s * options_.fps - 1e-9));
    f.end_frame = std::min(options_.num_frames - 1,
                           static_cast<int>(std::floor(w.end_s * options_.fps + 1e-9)));
    f.target_in_world = target;
    traj_.fixations_.push_back(f);
    return;
  }
  EGO_LOG(kDebug) << "synth: no visible fixation target at t=" << t0 << " s; skipped";
}

void HeadMotionBuilder::LabelFrames() {
  traj_.labels_.resize(static_cast<size_t>(options_.num_frames));
  for (int i = 0; i < options_.num_frames; ++i) {
    FrameLabel& label = traj_.labels_[static_cast<size_t>(i)];
    const HeadTrajectory::Sample body = traj_.Interpolate(traj_.FrameTime(i));
    label.activity = body.speed < options_.standing_speed_m_s
                         ? Activity::kStationary
                         : static_cast<Activity>(body.activity);
    for (const Fixation& f : traj_.fixations_) {
      if (i >= f.start_frame && i <= f.end_frame) label.fixation_id = f.id;
    }
  }
}

StatusOr<HeadTrajectory> GenerateHeadMotion(const World& world, const std::vector<Episode>& plan,
                                            const HeadMotionOptions& options) {
  if (Status status = options.Validate(); !status.ok()) {
    return InvalidArgumentError("head motion: " + status.message());
  }
  EGO_RETURN_IF_ERROR(ValidatePlan(plan));
  if (!(world.route.path.length() > 1.0)) {
    return InvalidArgumentError("head motion: the world has no route");
  }
  return HeadMotionBuilder(world, plan, options).Build();
}

}  // namespace ego::synth
