#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "core/base/status.h"

namespace ego {

// One decoded frame, at the working size the options asked for.
struct Frame {
  cv::Mat gray;              // CV_8UC1, always set.
  cv::Mat color;             // CV_8UC3 (BGR); empty unless FrameSourceOptions::color.
  double timestamp_s = 0.0;  // Presentation time in seconds, as the source gives it
                             // (video: pts * time_base, as ffprobe's pts_time; TUM/EuRoC:
                             // the file's timestamps; image folders: index / fps).
  int64_t index = 0;         // Index of the frame in the source, counting every frame
                             // decoded from the start of the stream (before stride/range).
};

struct FrameSourceOptions {
  double start_s = 0.0;  // Frames with timestamp_s < start_s are skipped [s].
  double end_s = std::numeric_limits<double>::infinity();  // Frames at or after end_s stop it [s].
  int stride = 1;              // Deliver every stride-th frame of those in range (>= 1).
  int max_width = 0;           // Downscale (keeping the aspect ratio) to at most this width [px];
                               // 0 keeps the native width.
  bool color = false;          // Also deliver Frame::color.
  bool apply_rotation = true;  // Rotate video frames upright by the display-matrix metadata.
  double fps = 30.0;           // Image folders only: frame rate that gives the timestamps [Hz].

  // InvalidArgument naming the first option out of range (by its CLI flag).
  Status Validate() const;
};

// What a source knows about itself before decoding everything.
struct FrameSourceInfo {
  std::string kind;  // "video", "image-folder", "tum", "euroc".
  std::string path;
  int width = 0;  // Size of delivered frames (after rotation and downscale) [px].
  int height = 0;
  int native_width = 0;  // Size as stored, after rotation, before downscale [px].
  int native_height = 0;
  double fps = 0.0;  // Nominal frame rate [Hz]; 0 when unknown.
  int64_t frame_count =
      -1;                   // Frames in the source (all of it, before range/stride); -1 if unknown.
  double duration_s = 0.0;  // 0 when unknown.
  int rotation_deg = 0;     // Display rotation applied to the frames (0, 90, 180, 270).
};

// Damage met while reading, reported at the end (and counted in summaries).
struct FrameSourceStats {
  int64_t frames_delivered = 0;
  int64_t corrupt_packets = 0;      // Packets the demuxer or decoder rejected and skipped.
  int64_t corrupt_frames = 0;       // Frames decoded with errors, or images that failed to load.
  bool truncated = false;           // The file ended before its index or header said it would.
  int64_t out_of_order_frames = 0;  // Frames skipped for a timestamp not after the previous one.
};

// One interface for every input: video files, image folders, TUM and EuRoC
// sequences. Frames come in presentation order; memory stays flat.
class FrameSource {
 public:
  virtual ~FrameSource() = default;

  // Reads the next frame in range. Returns true and fills `frame`, false at
  // the end of the stream, or an error when nothing more can be read (damage
  // that can be skipped is skipped and counted in stats() instead).
  virtual StatusOr<bool> Next(Frame* frame) = 0;

  virtual const FrameSourceInfo& info() const = 0;
  virtual const FrameSourceStats& stats() const = 0;
};

// Opens `path` by what it is: a video file (anything FFmpeg decodes); a
// folder with `rgb.txt` (TUM); a folder with `mav0/cam0` or `cam0` or a
// `data.csv` beside `data/` (EuRoC); any other folder of images (sorted by
// name). Returns one clear error for a missing, empty or unreadable input.
StatusOr<std::unique_ptr<FrameSource>> OpenFrameSource(const std::string& path,
                                                       const FrameSourceOptions& options);

}  // namespace ego
