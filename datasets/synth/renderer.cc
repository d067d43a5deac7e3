#include "datasets/synth/renderer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "core/base/check.h"
#include "datasets/synth/random.h"

namespace ego::synth {
namespace internal {

// A fixed set of workers that share the rows of one job with the calling
// thread. Rows are handed out in chunks by an atomic counter.
class RowPool {
 public:
  explicit RowPool(int num_threads) {
    for (int i = 1; i < num_threads; ++i) workers_.emplace_back([this] { WorkerLoop(); });
  }
  ~RowPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& worker : workers_) worker.join();
  }

  void Run(int num_rows, const std::function<void(int, int)>& job) {
    if (workers_.empty()) {
      job(0, num_rows);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = &job;
      num_rows_ = num_rows;
      next_row_.store(0);
      active_ = static_cast<int>(workers_.size());
      ++generation_;
    }
    wake_.notify_all();
    Work(job, num_rows);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return active_ == 0; });
    job_ = nullptr;
  }

 private:
  static constexpr int kChunk = 4;

  void Work(const std::function<void(int, int)>& job, int num_rows) {
    while (true) {
      const int begin = next_row_.fetch_add(kChunk);
      if (begin >= num_rows) return;
      job(begin, std::min(begin + kChunk, num_rows));
    }
  }

  void WorkerLoop() {
    uint64_t seen = 0;
    while (true) {
      const std::function<void(int, int)>* job = nullptr;
      int num_rows = 0;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
        job = job_;
        num_rows = num_rows_;
      }
      Work(*job, num_rows);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (--active_ == 0) done_.notify_one();
      }
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(int, int)>* job_ = nullptr;
  int num_rows_ = 0;
  std::atomic<int> next_row_{0};
  int active_ = 0;
  uint64_t generation_ = 0;
  bool stop_ = false;
};

}  // namespace internal

Status RenderOptions::Validate() const {
  if (num_threads < 1 || num_threads > 256)
    return InvalidArgumentError("num_threads must be in [1, 256]");
  if (supersampling < 1 || supersampling > 8)
    return InvalidArgumentError("supersampling must be in [1, 8]");
  if (!(max_distance_m > 0.0)) return InvalidArgumentError("max_distance_m must be positive");
  if (motion_blur && (blur_samples < 2 || blur_samples > 64))
    return InvalidArgumentError("blur_samples must be in [2, 64]");
  if (motion_blur && !(shutter_s > 0.0 && shutter_s < 1.0))
    return InvalidArgumentError("shutter_s must be in (0, 1) s");
  if (read_noise < 0.0 || shot_noise < 0.0)
    return InvalidArgumentError("noise levels must be non-negative");
  if (drift_amplitude < 0.0 || drift_amplitude > 0.5)
    return InvalidArgumentError("drift_amplitude must be in [0, 0.5]");
  if (!(drift_period_s > 0.0)) return InvalidArgumentError("drift_period_s must be positive");
  if (vignetting < 0.0 || vignetting > 0.9)
    return InvalidArgumentError("vignetting must be in [0, 0.9]");
  if (!(exposure > 0.0)) return InvalidArgumentError("exposure must be positive");
  return Status::Ok();
}

Renderer::Renderer(const Scene& scene, const SynthCamera& camera, const RenderOptions& options)
    : scene_(scene), camera_(camera), options_(options) {
  EGO_CHECK(options_.Validate().ok() && camera_.Validate().ok());
  pool_ = std::make_unique<internal::RowPool>(options_.num_threads);
  const int w = camera_.width, h = camera_.height, ss = options_.supersampling;
  samples_per_pixel_ = ss * ss;
  const size_t num_pixels = static_cast<size_t>(w) * static_cast<size_t>(h);
  rays_in_cam_.resize(num_pixels * static_cast<size_t>(samples_per_pixel_));
  centre_rays_in_cam_.resize(num_pixels);
  pixel_angle_.resize(num_pixels);
  vignette_.resize(num_pixels);
  valid_.assign(num_pixels, 1);
  const double corner_r2 = std::pow(std::max(camera_.cx, w - 1 - camera_.cx), 2) +
                           std::pow(std::max(camera_.cy, h - 1 - camera_.cy), 2);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      Eigen::Vector3d centre, right, down;
      const bool ok = camera_.Unproject(Eigen::Vector2d(x, y), &centre) &&
                      camera_.Unproject(Eigen::Vector2d(x + 1, y), &right) &&
                      camera_.Unproject(Eigen::Vector2d(x, y + 1), &down);
      if (!ok) {
        valid_[i] = 0;
        centre = Eigen::Vector3d::UnitZ();
        right = down = centre;
      }
      centre_rays_in_cam_[i] = centre.cast<float>();
      // Angle subtended by one pixel, shared by its ss x ss samples.
      const double angle = std::max(std::acos(std::min(1.0, centre.dot(right))),
                                    std::acos(std::min(1.0, centre.dot(down))));
      pixel_angle_[i] = static_cast<float>(angle / ss);
      for (int sy = 0; sy < ss; ++sy) {
        for (int sx = 0; sx < ss; ++sx) {
          const Eigen::Vector2d sub(x + (sx + 0.5) / ss - 0.5, y + (sy + 0.5) / ss - 0.5);
          Eigen::Vector3d ray = centre;
          if (ss > 1 && !camera_.Unproject(sub, &ray)) ray = centre;
          rays_in_cam_[i * samples_per_pixel_ + static_cast<size_t>(sy * ss + sx)] =
              ray.cast<float>();
        }
      }
      const double r2 = (x - camera_.cx) * (x - camera_.cx) + (y - camera_.cy) * (y - camera_.cy);
      vignette_[i] = static_cast<float>(1.0 - options_.vignetting * r2 / corner_r2);
    }
  }
  Rng rng(HashCombine(options_.seed, 0xD81F7ULL));
  drift_phase_[0] = rng.Uniform(0.0, 2.0 * M_PI);
  drift_phase_[1] = rng.Uniform(0.0, 2.0 * M_PI);
}

Renderer::~Renderer() = default;

namespace {

// What the shading of one ray sample needs, found by its intersection: a
// pass casts the rays of a few rows first and shades them after, so the
// texture lookups of neighbouring samples (cache misses, long arithmetic
// chains) overlap instead of waiting behind each ray's grid walk.
struct SampleHit {
  double distance = 0.0;  // 0: the sky
  double u_m = 0.0;       // surface coordinates, the material's offset added
  double v_m = 0.0;
  double footprint_m = 0.0;  // of the sample on the surface
  double shade = 0.0;        // lighting; the sky's radiance when material < 0
  int material = -1;
};

SampleHit CastSample(const Scene& scene, const Ray& ray, double pixel_angle, double max_distance) {
  SampleHit sample;
  Hit hit;
  if (!scene.Intersect(ray, max_distance, &hit)) {
    sample.shade = scene.sky.Radiance(ray.direction_in_world);
    return sample;
  }
  sample.distance = hit.distance;
  sample.material = hit.material;
  const Material& material = scene.material(hit.material);
  // The pixel's footprint grows with distance and obliquity. The isotropic
  // mip cannot follow the elongated footprint of grazing views; the exponent
  // (1/2 instead of 1) trades a little aliasing for keeping distant ground
  // from blurring to a flat grey.
  const double cos_incidence =
      std::max(0.02, std::abs(hit.normal_in_world.dot(ray.direction_in_world)));
  sample.footprint_m = hit.distance * pixel_angle / std::sqrt(cos_incidence);
  sample.u_m = hit.uv_m.x() + material.uv_offset_m.x();
  sample.v_m = hit.uv_m.y() + material.uv_offset_m.y();
  const Lighting& light = scene.lighting;
  sample.shade = light.ambient +
                 light.diffuse * std::max(0.0, hit.normal_in_world.dot(light.direction_to_light));
  return sample;
}

float ShadeSample(const Scene& scene, const SampleHit& sample) {
  if (sample.material < 0) return static_cast<float>(sample.shade);
  const Material& material = scene.material(sample.material);
  const float albedo =
      scene.texture(material.texture).Sample(sample.u_m, sample.v_m, sample.footprint_m);
  return static_cast<float>(albedo * material.gain * sample.shade);
}

}  // namespace

void Renderer::RenderPass(const SE3d& world_from_cam, float weight, cv::Mat1f* radiance_sum,
                          cv::Mat1f* depth) {
  const int w = camera_.width, h = camera_.height;
  const Eigen::Matrix3d rotation = world_from_cam.rotation().matrix();
  const Eigen::Vector3d origin = world_from_cam.translation();
  const bool centre_is_sample = options_.supersampling == 1;
  const size_t spp = static_cast<size_t>(samples_per_pixel_);
  pool_->Run(h, [&](int row_begin, int row_end) {
    std::vector<SampleHit> samples;
    for (int y = row_begin; y < row_end; ++y) {
      float* out = radiance_sum ? radiance_sum->ptr<float>(y) : nullptr;
      float* out_depth = depth ? depth->ptr<float>(y) : nullptr;
      const size_t row_first = static_cast<size_t>(y) * static_cast<size_t>(w);
      if (out) {
        // Cast every sample of the row, then shade them.
        samples.resize(static_cast<size_t>(w) * spp);
        for (int x = 0; x < w; ++x) {
          const size_t i = row_first + static_cast<size_t>(x);
          if (!valid_[i]) continue;
          for (size_t s = 0; s < spp; ++s) {
            const Eigen::Vector3d ray_in_cam = rays_in_cam_[i * spp + s].cast<double>();
            const Ray ray{origin, rotation * ray_in_cam};
            samples[static_cast<size_t>(x) * spp + s] =
                CastSample(scene_, ray, pixel_angle_[i], options_.max_distance_m);
          }
        }
        for (int x = 0; x < w; ++x) {
          if (!valid_[row_first + static_cast<size_t>(x)]) continue;
          float sum = 0.0f;
          for (size_t s = 0; s < spp; ++s)
            sum += ShadeSample(scene_, samples[static_cast<size_t>(x) * spp + s]);
          out[x] += weight * sum / static_cast<float>(samples_per_pixel_);
        }
      }
      if (!out_depth) continue;
      for (int x = 0; x < w; ++x) {
        const size_t i = row_first + static_cast<size_t>(x);
        if (!valid_[i]) {
          out_depth[x] = 0.0f;
          continue;
        }
        const Eigen::Vector3d ray_in_cam = centre_rays_in_cam_[i].cast<double>();
        double distance = 0.0;
        if (centre_is_sample && out) {
          distance = samples[static_cast<size_t>(x)].distance;
        } else {
          Hit hit;
          const Ray ray{origin, (rotation * ray_in_cam).normalized()};
          distance = scene_.Intersect(ray, options_.max_distance_m, &hit) ? hit.distance : 0.0;
        }
        out_depth[x] = static_cast<float>(distance * ray_in_cam.z());
      }
    }
  });
}

void Renderer::RenderRadiance(const SE3d& world_from_cam, cv::Mat1f* radiance, cv::Mat1f* depth) {
  radiance->create(camera_.height, camera_.width);
  radiance->setTo(0.0f);
  if (depth) depth->create(camera_.height, camera_.width);
  RenderPass(world_from_cam, 1.0f, radiance, depth);
}

double Renderer::ExposureGain(double time_s) const {
  if (!options_.exposure_drift) return 1.0;
  const double w = 2.0 * M_PI / options_.drift_period_s;
  // Two incommensurate sinusoids: slow, smooth, never exactly periodic.
  const double drift = 0.6 * std::sin(w * time_s + drift_phase_[0]) +
                       0.4 * std::sin(w / 1.618 * time_s + drift_phase_[1]);
  return 1.0 + options_.drift_amplitude * drift;
}

void Renderer::Finish(const cv::Mat1f& radiance, double time_s, int64_t frame_index,
                      cv::Mat1b* image) {
  const int w = camera_.width, h = camera_.height;
  image->create(h, w);
  const double scale = 255.0 * options_.exposure * ExposureGain(time_s);
  const uint64_t frame_seed = HashCombine(options_.seed, static_cast<uint64_t>(frame_index));
  pool_->Run(h, [&](int row_begin, int row_end) {
    for (int y = row_begin; y < row_end; ++y) {
      const float* in = radiance.ptr<float>(y);
      uint8_t* out = image->ptr<uint8_t>(y);
      for (int x = 0; x < w; ++x) {
        const size_t i = static_cast<size_t>(y) * w + x;
        double value = scale * vignette_[i] * in[x];
        if (options_.sensor_noise) {
          // Near-Gaussian from one hash: the sum of four 16-bit uniforms
          // (Irwin-Hall, unit variance after scaling), far cheaper than
          // Box-Muller and indistinguishable at 8-bit quantisation.
          const uint64_t hash = HashCombine(frame_seed, i);
          const double sum = static_cast<double>((hash & 0xFFFF) + ((hash >> 16) & 0xFFFF) +
                                                 ((hash >> 32) & 0xFFFF) + (hash >> 48));
          const double gaussian = (sum / 65535.0 - 2.0) * 1.7320508075688772;
          const double sigma = std::sqrt(options_.read_noise * options_.read_noise +
                                         options_.shot_noise * std::max(value, 0.0));
          value += sigma * gaussian;
        }
        out[x] = static_cast<uint8_t>(std::clamp(value + 0.5, 0.0, 255.0));
      }
    }
  });
}

RenderedFrame Renderer::RenderFrame(const PoseAtTime& world_from_cam_at, double time_s,
                                    int64_t frame_index) {
  RenderedFrame frame;
  cv::Mat1f radiance(camera_.height, camera_.width, 0.0f);
  frame.depth.create(camera_.height, camera_.width);
  if (!options_.motion_blur) {
    RenderPass(world_from_cam_at(time_s), 1.0f, &radiance, &frame.depth);
  } else {
    // Samples spread evenly over the shutter, centred on the frame time; with
    // an odd count the middle one is the frame's pose and also gives the depth.
    const int n = options_.blur_samples;
    const float weight = 1.0f / static_cast<float>(n);
    bool depth_done = false;
    for (int k = 0; k < n; ++k) {
      const double offset = options_.shutter_s * ((k + 0.5) / n - 0.5);
      const bool centre = 2 * k + 1 == n;
      RenderPass(world_from_cam_at(time_s + offset), weight, &radiance,
                 centre ? &frame.depth : nullptr);
      depth_done = depth_done || centre;
    }
    if (!depth_done) RenderPass(world_from_cam_at(time_s), 0.0f, nullptr, &frame.depth);
  }
  Finish(radiance, time_s, frame_index, &frame.image);
  return frame;
}

RenderedFrame Renderer::RenderFrame(const SE3d& world_from_cam, double time_s,
                                    int64_t frame_index) {
  return RenderFrame([&](double) { return world_from_cam; }, time_s, frame_index);
}

}  // namespace ego::synth
