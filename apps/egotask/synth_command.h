#pragma once

// egotask synth as a library: its options, their validation and the
// pipeline that renders the video and writes its ground truth. RunSynth
// (commands.h) is parse -> Validate -> ParseSynthSize -> Synthesize.

#include <cstdint>
#include <string>

#include "core/base/status.h"

namespace ego::cli {

struct SynthArgs {
  std::string scenario;
  uint64_t seed = 1;
  std::string output;
  int frames = 0;  // 0: the scenario's default
  double fps = 30.0;
  int width = 640;
  int height = 480;
  bool no_blur = false;
  bool no_distortion = false;
  bool no_noise = false;
  bool png = false;
  bool depth = false;
  bool force = false;
  int threads = 0;       // 0: all cores
  int texture_size = 0;  // 0: by image width

  // A known scenario and an output folder.
  Status Validate() const;
};

// "WIDTHxHEIGHT", both even and in [16, 8192].
Status ParseSynthSize(const std::string& text, int* width, int* height);

struct SynthTiming {
  double build_s = 0.0;
  double render_s = 0.0;
  double render_cpu_s = 0.0;  // CPU time of all render threads: robust to other load
  double total_s = 0.0;
};

// Renders args.scenario into args.output (video.mp4, groundtruth.txt,
// calib.json, labels.json, meta.json, with --png and --depth the frames):
// written into a temporary sibling folder and moved into place at the end,
// so an error or an interrupt leaves nothing behind. `verbose_progress`: a
// progress line on stderr.
Status Synthesize(const SynthArgs& args, bool verbose_progress, SynthTiming* timing);

}  // namespace ego::cli
